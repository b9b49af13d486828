// The light stage: q3map2 -light.
#pragma once

#include <filesystem>

#include "command_line.h"
#include "common/log.h"
#include "incremental_run.h"
#include "light_inputs.h"
#include "light_options.h"
#include "light_run.h"
#include "threads/thread_pool.h"

namespace q3 {

// Lights the map in memory. With `incremental` (-incremental), pieces of
// work its previous cache holds under the same key are taken from it, and
// every piece made goes into its next cache.
LightRun runLight(const LightInputs& in, const LightOptions& opt, ThreadPool& pool, Log& log,
                  IncrementalRun* incremental = nullptr);

// The command: options, inputs, the run, the files (light_main.cpp).
int lightMain(const CommandLine& cl, Log& log);

// After a relight: a note for each bot .aas beside the BSP that no longer
// matches it (q3map2 -fixaas brings it up to date).
void noteStaleAas(const std::filesystem::path& bsp, Log& log);

}  // namespace q3
