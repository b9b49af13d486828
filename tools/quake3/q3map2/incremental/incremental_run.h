// One incremental relight (-incremental): the cache the last run left (if
// it is for this build and these inputs), the pieces this run makes for the
// next, and how many were taken rather than computed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/log.h"
#include "light_cache.h"
#include "light_inputs.h"

namespace q3 {

struct IncrementalRun {
    std::filesystem::path file;
    uint64_t inputs = 0;
    std::optional<LightCache> previous;
    LightCache next{0, 0};
    size_t reused = 0, computed = 0;        // raw lightmaps' direct light
    size_t gridReused = 0, gridLit = 0;     // light grid blocks
    size_t bounceReused = 0, bounceLit = 0; // raw lightmaps' bounce passes
    size_t termsReused = 0;                 // raw lightmaps' dirt and floodlight
};

// Where the cache lives: <cacheDir>/<map>.q3lc with -cachedir, else
// maps/<map>/lightcache/<map>.q3lc beside the BSP.
std::filesystem::path lightCacheFile(const LightInputs& in, const std::string& cacheDir);

// Opens the run: reads the cache at `file`, noting in `log` why it is not
// used when it is not (then everything is lit).
IncrementalRun openIncrementalRun(const LightInputs& in, const std::vector<std::string>& stageArgs,
                                  const std::string& game, const std::string& cacheDir, Log& log);

// Writes the pieces this run made (atomically; the previous cache stays
// whole if it cannot be written, which is only warned about) and reports
// what was reused.
void closeIncrementalRun(const IncrementalRun& run, Log& log);

}  // namespace q3
