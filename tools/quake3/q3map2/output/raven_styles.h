// The Raven formats' style slots (RBSP, FBSP) after a relight. This stage
// bakes static light (style 0) only, so every other slot is written unused,
// as q3map2 writes a surface, vertex or grid point no styled light reaches:
// lightmap slots 1..3 style 255 and lightmap number -3, a vertex-lit
// surface's lightmap styles its vertex styles, vertex colours of unused
// vertex slots black (in encodeVertexColors), grid slots 1..3 style 255
// with no directed light and the ambient an unlit slot gets.
#pragma once

#include <array>
#include <cstdint>

#include "bsp/bsp_types.h"

namespace q3 {

// The surfaces' slots (nothing for IBSP).
void writeStaticSurfaceStyles(Bsp& bsp);

// The grid's slots from lightGrid, just written; `unusedAmbient`: the bytes
// of max(world ambient, minimum grid light).
void writeStaticGridStyles(Bsp& bsp, const std::array<uint8_t, 3>& unusedAmbient);

}  // namespace q3
