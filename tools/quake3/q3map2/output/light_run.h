// Everything one light run computes: the relit BSP and the float data
// behind it (the store per raw lightmap, grid and vertex light), what the
// writers and tests read.
#pragma once

#include <string>
#include <vector>

#include "common/progress.h"
#include "light_grid.h"
#include "raw_lightmap.h"
#include "stored_lightmaps.h"
#include "surface_settings.h"

namespace q3 {

struct LightRun {
    Bsp bsp;
    std::vector<Entity> entities;
    std::vector<SurfaceSettings> settings;
    LightmapLayout layout;
    std::vector<LuxelStore> stores;
    StoredLightmaps stored;
    std::vector<GridSample> grid;
    VertexStore vertexes;
    // Every other light style's light, by ascending style (light_styles.h
    // decides which of them each lightmap keeps).
    std::vector<StyleLight> styles;
    // Each style's light grid, in the same order (no ambient or minimum
    // light), for the Raven formats' grid styles and -hdr's cube sidecars;
    // empty unless one of them is written.
    std::vector<std::vector<GridSample>> styleGrids;
    RunSummary summary;
    bool external_ = false;
    bool external() const { return external_; }
    // Custom shaders the run made (-extlmhacksize), the text of their script
    // file; empty when none.
    std::string customShaderScript;
};

}  // namespace q3
