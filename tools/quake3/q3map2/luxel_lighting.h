// Lighting one raw lightmap into its float store: supersampling (-super),
// adaptive supersampling (-samples), ambient and minlight, dirt, -filter,
// and filling unmapped luxels from their neighbours.
#pragma once

#include "light_store.h"
#include "lightmaps_ydnar.h"

namespace q3 {

struct LuxelLightingContext {
    const Bsp& bsp;
    const BspTree& tree;
    const TraceScene& scene;
    const Illuminator& illum;
    const LightOptions& opt;
    glm::vec3 ambient{0};
    glm::vec3 minLight{0};
    const struct Floodlight* floodlight = nullptr;
};

void illuminateRawLightmap(const RawLightmap& raw, size_t rawIndex, LuxelStore& store, const LuxelLightingContext& ctx);

}  // namespace q3
