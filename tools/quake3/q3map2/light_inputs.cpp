#include "light_inputs.h"

#include "bsp/bsp_file.h"
#include "common/strings.h"
#include "shader_usage.h"

namespace q3 {

LightInputs loadLightInputs(const std::filesystem::path& mapArg, const CommonOptions& common, Log& log) {
    LightInputs in;
    in.paths = mapPathsFor(mapArg);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(in.paths.bsp, ec))
        throw std::runtime_error(format("%s: no such BSP file%s", in.paths.bsp.string().c_str(),
                                        iequals(mapArg.extension().string(), ".map")
                                            ? " (compile the .map with -bsp first)"
                                            : ""));
    in.bsp = readBspFile(in.paths.bsp);
    in.entities = parseEntities(in.bsp.entityText(), in.paths.bsp.string() + " (entities)", log);
    in.lights = resolveLightEntities(in.entities, in.paths.map, log);
    if (auto srf = readSrfFile(in.paths.srf, log)) {
        in.extras = std::move(*srf);
        in.haveSrf = true;
    } else {
        log.warning(format("%s not found: surface sample sizes and lightmap axes are derived from shaders, "
                           "entity keys and planes",
                           in.paths.srf.string().c_str()));
    }
    in.vfs = std::make_unique<Vfs>(Vfs::mount(makeVfsConfig(common.game, in.paths.bsp, log), log));
    in.shaders = ShaderLibrary::load(*in.vfs, log);
    in.images = std::make_unique<ImageCache>(*in.vfs);
    ShaderUsage usage = analyzeShaderUsage(in.bsp, in.shaders, *in.vfs);
    for (const ShaderUse& su : usage.shaders) {
        // A shader only brush sides use (q3map2's "noshader", textures/NULL)
        // is never lit or drawn, so its missing image is no news.
        if (!su.hasScript && su.imagePath.empty()) {
            std::string msg = format("shader %s (%d surfaces): no script and no image found; lit as plain grey",
                                     su.name.c_str(), su.surfaceCount);
            if (su.surfaceCount > 0) log.warning(msg);
            else log.verbose(msg);
        }
        in.surfaceShaders.push_back(in.shaders.resolve(su.name));
    }
    return in;
}

}  // namespace q3
