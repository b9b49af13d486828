// Polygons of brush sides, from the brush's planes.
#pragma once

#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

using Winding = std::vector<Vec3f>;

// The face of side `sideIndex` of `brush`: a large square on the side's
// plane clipped by every other side (the brush interior is behind each
// plane). Empty when the side has no area (bevel planes, degenerate sides).
Winding brushSideWinding(const Bsp& bsp, const BspBrush& brush, int sideIndex);

}  // namespace q3
