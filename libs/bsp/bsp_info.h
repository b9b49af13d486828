// A readable summary of a BSP's contents (q3map2 -info).
#pragma once

#include <string>

#include "bsp/bsp_types.h"

namespace q3 {

struct BspStats {
    size_t planarSurfaces = 0, patchSurfaces = 0, triangleSurfaces = 0, flareSurfaces = 0, badSurfaces = 0;
    size_t lightmappedSurfaces = 0, vertexLitSurfaces = 0, unlitSurfaces = 0;
    int maxLightmapNum = -1;   // largest page index a surface uses
    size_t lightmapPages = 0;  // pages stored in lump 14
    bool externalLightmaps = false;  // surfaces use pages lump 14 does not hold
    size_t gridPoints = 0;
    int32_t visClusters = 0;
    int32_t visBytesPerCluster = 0;
};

BspStats computeBspStats(const Bsp& bsp);
// Lump table and counts, as printed by -info.
std::string describeBsp(const Bsp& bsp, const std::string& name);

}  // namespace q3
