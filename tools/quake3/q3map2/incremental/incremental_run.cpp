#include "incremental_run.h"

#include "common/safe_file.h"
#include "common/strings.h"
#include "work_keys.h"

namespace q3 {

std::filesystem::path lightCacheFile(const LightInputs& in, const std::string& cacheDir) {
    const std::filesystem::path dir =
        cacheDir.empty() ? in.paths.bsp.parent_path() / in.paths.name / "lightcache" : std::filesystem::path(cacheDir);
    return dir / (in.paths.name + ".q3lc");
}

IncrementalRun openIncrementalRun(const LightInputs& in, const std::vector<std::string>& stageArgs,
                                  const std::string& game, const std::string& cacheDir, Log& log) {
    IncrementalRun run;
    run.file = lightCacheFile(in, cacheDir);
    run.inputs = inputsKey(in, resultArguments(stageArgs), game);
    const uint64_t build = buildIdentity();
    run.next = LightCache(build, run.inputs);
    std::string why;
    run.previous = LightCache::read(run.file, build, run.inputs, why);
    if (!run.previous)
        log.info(format("incremental: %s not used (%s): lighting everything", run.file.string().c_str(), why.c_str()));
    else
        log.info(format("incremental: %s has %zu pieces of earlier work", run.file.string().c_str(),
                        run.previous->size()));
    return run;
}

void closeIncrementalRun(const IncrementalRun& run, Log& log) {
    try {
        std::filesystem::create_directories(run.file.parent_path());
        writeFileAtomic(run.file, run.next.bytes());
    } catch (const std::exception& e) {
        log.warning(format("incremental: the cache %s was not written (%s); the next run lights everything",
                           run.file.string().c_str(), e.what()));
    }
    log.info(format("incremental: %zu raw lightmaps' direct light reused, %zu lit; %zu light grid blocks reused, %zu "
                    "lit; %zu raw lightmap bounce passes reused, %zu lit; %zu raw lightmaps' dirt and floodlight reused",
                    run.reused, run.computed, run.gridReused, run.gridLit, run.bounceReused, run.bounceLit,
                    run.termsReused));
}

}  // namespace q3
