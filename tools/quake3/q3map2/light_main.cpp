// The light stage's command: q3map2 -light [options] map: options, inputs,
// the run, the files, and what is reported.
#include "common/memory_limit.h"
#include "light.h"

#include <optional>
#include <fstream>
#include <iterator>

#include "bsp/bsp_file.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "fixaas.h"
#include "light_files.h"
#include "command_line.h"
#include "light_options.h"

namespace q3 {

int lightMain(const CommandLine& cl, Log& log) {
    if (cl.files.size() != 1) {
        log.error(cl.files.empty() ? "-light needs a map (name.bsp or name.map)"
                                   : "-light takes one map; several were given");
        return 2;
    }
    LightParseResult parsed = parseLightOptions(cl.stageArgs, lightDefaults(*cl.common.profile), log);
    for (const std::string& e : parsed.errors) log.error(e);
    if (!parsed.errors.empty()) return 2;
    const LightOptions& opt = parsed.options;

    auto t0 = std::chrono::steady_clock::now();
    LightInputs in;
    try {
        in = loadLightInputs(cl.files.front(), cl.common, log);
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    BspCheck check = checkBsp(in.bsp, in.paths.bsp.string(), 3);
    if (check.warningCount)
        log.warning(format("%s: %zu tolerated quirks, first: %s", in.paths.bsp.string().c_str(), check.warningCount,
                           check.warnings.front().c_str()));
    double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Every output must be writable before the lighting starts, not after.
    try {
        checkWritable(in.paths.bsp, cl.common.force);
        std::filesystem::path sidecars = in.paths.bsp.parent_path() / in.paths.name;
        if (opt.hdr) checkWritable(sidecars / "lightmaps.rgbe");
        if (opt.external || opt.lightmapSize != opt.nativeLightmapSize)
            checkWritable((opt.lightmapDir.empty() ? sidecars : std::filesystem::path(opt.lightmapDir)) / "lm_0000.tga");
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }

    ThreadPool pool(unsigned(std::max(0, cl.common.threads)));
    log.info(format("%s: %zu surfaces, %zu shaders, %u threads", in.paths.bsp.string().c_str(), in.bsp.surfaces.size(),
                    in.bsp.shaders.size(), pool.size()));
    std::optional<IncrementalRun> incremental;
    if (opt.incremental)
        incremental = openIncrementalRun(in, cl.stageArgs, cl.common.profile->name, opt.cacheDir, log);
    LightRun run;
    try {
        run = runLight(in, opt, pool, log, incremental ? &*incremental : nullptr);
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    // The compile record, as q3map2 keeps it: "; -light <options>" added.
    if (!run.entities.empty()) {
        recordCommandLine(run.entities[0], "-light", cl.stageArgs);
        run.bsp.setEntityText(unparseEntities(run.entities));
    }
    auto t1 = std::chrono::steady_clock::now();
    try {
        writeLightOutputs(run, in, OutputFileSettings::from(opt), log);
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    if (incremental) closeIncrementalRun(*incremental, log);
    run.summary.addStage("load", loadSeconds);
    run.summary.addStage("write", std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    log.info(format("wrote %s: %zu lightmap pages (%.1f%% of texels used; %zu uniform collapsed, %zu shared)%s",
                    in.paths.bsp.string().c_str(), run.stored.pages.size(), 100.0 * run.stored.packingRatio(),
                    run.stored.collapsedUniform, run.stored.shared, run.external() ? ", external" : ""));
    if (opt.hdr) {
        const std::filesystem::path dir = in.paths.bsp.parent_path() / in.paths.name;
        log.info(format("HDR sidecars in %s%s", dir.string().c_str(),
                        opt.ioq3Hdr ? "; ioquake3 opengl2 (r_hdr 1) reads its lm_NNNN.hdr, lightgrid.raw and vertlight.raw "
                                      "there only as loose files (not from a pk3)"
                                    : ""));
    }
    log.info(run.summary.text());
    noteStaleAas(in.paths.bsp, log);
    return 0;
}

void noteStaleAas(const std::filesystem::path& bsp, Log& log) {
    std::vector<std::filesystem::path> aas = aasFilesFor(bsp);
    if (aas.empty()) return;
    std::ifstream f(bsp, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
    for (const std::filesystem::path& a : aas) {
        std::ifstream g(a, std::ios::binary);
        std::vector<uint8_t> head((std::istreambuf_iterator<char>(g)), {});
        if (!aasMatches(head, bytes))
            log.info(format("note: %s was made for the BSP before this relight, and bots refuse it (\"aas file is out "
                            "of date\"): run q3map2 -fixaas %s",
                            a.string().c_str(), bsp.string().c_str()));
    }
}

}  // namespace q3
