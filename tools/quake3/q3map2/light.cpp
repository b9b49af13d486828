#include "light.h"

#include "bsp/bsp_file.h"
#include "common/progress.h"
#include "common/strings.h"
#include "light_inputs.h"
#include "light_options.h"

namespace q3 {

int lightMain(const CommandLine& cl, Log& log) {
    if (cl.files.size() != 1) {
        log.error(cl.files.empty() ? "-light needs a map (name.bsp or name.map)"
                                   : "-light takes one map; several were given");
        return 2;
    }
    LightParseResult parsed = parseLightOptions(cl.stageArgs, log);
    for (const std::string& e : parsed.errors) log.error(e);
    if (!parsed.errors.empty()) return 2;

    RunSummary summary;
    LightInputs in;
    try {
        StageTimer t(summary, "load");
        in = loadLightInputs(cl.files.front(), cl.common, log);
    } catch (const BspError& e) {
        log.error(e.what());
        return 1;
    } catch (const std::runtime_error& e) {
        log.error(e.what());
        return 1;
    }
    log.info(format("%s: %zu surfaces, %zu shaders, %zu light entities from %s", in.paths.bsp.string().c_str(),
                    in.bsp.surfaces.size(), in.bsp.shaders.size(), in.lights.lightCount,
                    in.lights.lightSource.c_str()));
    log.error("the light computation is not built yet in this version; the BSP was validated and left unchanged");
    return 3;
}

}  // namespace q3
