// How closely two BSPs of the same map agree in their lightmaps: each BSP's
// own lump 14 is sampled bilinearly at every lightmapped drawvert's
// lightmap st, the Rec. 709 luminance of the bytes compared over vertices
// where either value exceeds 2. Surfaces the engine never draws (their
// shader lump entry in the reference flagged nodraw: the collision-only
// copies of patches that q3map2's -patchmeta keeps) are left out.
#pragma once

#include <cstddef>
#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

struct LightmapAgreement {
    size_t vertices = 0;
    double pearson = 0;
    double within25 = 0;     // fraction with |relit - ref| <= 25% of ref
    double medianRatio = 0;  // median of relit / ref
    double meanRef = 0, meanRelit = 0;
    std::vector<double> ref, relit;  // the samples, for further analysis
    std::vector<uint32_t> surface, vertex;  // where each sample came from
};

// Throws std::runtime_error when the BSPs do not share surfaces and vertices.
LightmapAgreement compareLightmaps(const Bsp& reference, const Bsp& relit);

// Summary figures of one BSP's baked light, for regression baselines: lump
// 14 texel means (bytes), its saturated (max channel >= 254) and black (max
// channel <= 2) fractions, the mean Rec. 709 luminance of drawvert colours,
// and the light grid's mean ambient and directed luminance.
struct LightingStats {
    size_t pages = 0;
    double meanR = 0, meanG = 0, meanB = 0;
    double saturated = 0, black = 0;
    double vertexLuminance = 0;
    double gridAmbient = 0, gridDirected = 0;
};
LightingStats lightingStats(const Bsp& bsp);

}  // namespace q3
