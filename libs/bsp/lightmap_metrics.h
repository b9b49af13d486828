// How closely two BSPs of the same map agree in their lightmaps: each BSP's
// own lump 14 is sampled bilinearly at every lightmapped drawvert's
// lightmap st, the Rec. 709 luminance of the bytes compared over vertices
// where either value exceeds 2.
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

}  // namespace q3
