// The direct pass on one raw lightmap: the light of every light source that
// reaches its luxels, into the store's `direct` (and `dir` with -deluxe):
// plain samples, supersampling (-super), q3map2's adaptive refinement
// (-samples) and the per-light filter (-filter, _filterradius). Ambient,
// floodlight, dirt, minimum light and seams come later (light_finish.h).
#pragma once

#include "light_store.h"
#include "lightmaps_ydnar.h"

namespace q3 {

struct LuxelLightingContext {
    const Bsp& bsp;
    const BspTree& tree;
    const Illuminator& illum;
    const LightOptions& opt;
};

void lightLuxelsDirect(const RawLightmap& raw, LuxelStore& store, const LuxelLightingContext& ctx);

}  // namespace q3
