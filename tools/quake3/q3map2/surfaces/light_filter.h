// q3map2's per-light lightmap filter (-filter, the light key _filterradius,
// the shader key q3map_lightmapFilterRadius): each light's own light on a
// raw lightmap is blurred before it is added to the luxels, over a radius
// in luxels. A light that is filtered gets no -samples refinement.
#pragma once

#include <span>

#include "light_options.h"
#include "light_sources.h"
#include "illuminator.h"
#include "raw_lightmap.h"

namespace q3 {

// The filter radius in luxels of light l on raw: the larger of the
// lightmap's and the light's radius in world units over the sample size,
// rounded down, and at least 1 when either radius is set or `filterAll`
// (-filter) is on; 0 means no filter.
int luxelFilterRadius(const RawLightmap& raw, const Light& l, bool filterAll);

// Replaces each mapped luxel's colour by the weighted mean of the mapped
// luxels within `radius` luxels on both axes (a square). A neighbour on the
// square's border row or column weighs one half (a corner one quarter),
// the rest one. Directions are left as they are.
void filterLight(const RawLightmap& raw, int radius, std::span<SampleLight> light);

}  // namespace q3
