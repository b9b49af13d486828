// -approx N: q3map2's approximation of lightmaps by vertex light. A raw
// lightmap whose light the surfaces' vertex colours already give is
// dropped, its surfaces drawn by vertex light: every vertex's luxel, and the
// luxel under the middle of each triangle edge longer than a luxel (split
// again while the halves are), must be within N byte steps of the vertex
// colour there (interpolated along the edge) in every channel, after the
// colour conversion. Surfaces whose shader has q3map_noVertexLight and
// surfaces no larger than two samples on every axis do not decide either
// way; a raw lightmap holding a patch mapped along its curves is kept (this
// stage does not test a patch's mesh).
#pragma once

#include <cstdint>
#include <vector>

#include "bsp/bsp_types.h"
#include "color_convert.h"
#include "light_store.h"
#include "raw_lightmap.h"
#include "surface_settings.h"

namespace q3 {

// One flag per raw lightmap: drawn by vertex light instead.
std::vector<uint8_t> approximatedLightmaps(const Bsp& bsp, const std::vector<SurfaceSettings>& settings,
                                           const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                                           const VertexStore& vertexes, int tolerance, const ColorConversion& cc);

}  // namespace q3
