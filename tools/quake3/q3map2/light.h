// The light stage: q3map2 -light.
#pragma once

#include <vector>

#include "command_line.h"
#include "common/log.h"
#include "common/progress.h"
#include "light_grid.h"
#include "light_inputs.h"
#include "light_sources.h"
#include "lightmaps_ydnar.h"
#include "threads/thread_pool.h"

namespace q3 {

// Everything one run computes: the relit BSP and the float data behind it
// (the HDR store per raw lightmap, grid and vertex light), for writers and
// tests.
struct LightRun {
    Bsp bsp;
    std::vector<Entity> entities;
    std::vector<SurfaceSettings> settings;
    LightmapLayout layout;
    std::vector<LuxelStore> stores;
    StoredLightmaps stored;
    std::vector<GridSample> grid;
    VertexStore vertexes;
    RunSummary summary;
    bool external_ = false;
    bool external() const { return external_; }
};

std::vector<Light> createEntityLights(const std::vector<Entity>& entities, const LightOptions& opt, Log& log);

// Lights the map in memory.
LightRun runLight(const LightInputs& in, const LightOptions& opt, ThreadPool& pool, Log& log);

// Writes the BSP (and external lightmaps) through one atomic file set.
void writeLightOutputs(const LightRun& run, const LightInputs& in, const LightOptions& opt);

// The -hdr sidecars (file name inside maps/<map>/ and contents).
std::vector<std::pair<std::string, std::vector<uint8_t>>> hdrSidecars(const LightRun& run, const LightOptions& opt);

int lightMain(const CommandLine& cl, Log& log);

// After a relight: a note for each bot .aas beside the BSP that no longer
// matches it (q3map2 -fixaas brings it up to date).
void noteStaleAas(const std::filesystem::path& bsp, Log& log);

}  // namespace q3
