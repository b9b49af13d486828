// Luxel mapping: where each luxel of a raw lightmap samples its surface
// (the point on the triangle that maps it, pushed off the surface and
// nudged out of solid as q3map2 places it), and sub-samples inside a luxel
// for supersampling.
#pragma once

#include "bsp/bsp_tree.h"
#include "raw_lightmap.h"

namespace q3 {

// Places every luxel's sample point on its surface (offset along the
// normal and nudged out of solid).
void mapLuxels(RawLightmap& raw, const Bsp& bsp, const BspTree& tree);

// A sample at luxel coordinates (fx, fy), for supersampling; false when the
// position cannot be mapped onto the surface.
// `extraVisNudge`: -extravisnudge, for the luxels' own samples only.
bool subSample(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, int luxel, float fx, float fy,
               SurfaceSample& out, bool extraVisNudge = false);

}  // namespace q3
