// The Raven formats' style slots (RBSP, FBSP) after a relight. First every
// slot but static light's is written unused, as q3map2 writes a surface,
// vertex or grid point no styled light reaches:
// lightmap slots 1..3 style 255 and lightmap number -3, a vertex-lit
// surface's lightmap styles its vertex styles, vertex colours of unused
// vertex slots black (in encodeVertexColors), grid slots 1..3 style 255
// with no directed light and the ambient an unlit slot gets. Then the
// styled light fills the slots it reaches (writeStyledSurfaces,
// writeStyledGrid), the Raven formats' native light styles, which the
// engine animates itself (no custom shaders, no external pages).
#pragma once

#include <array>
#include <cstdint>

#include "bsp/bsp_types.h"
#include "color_convert.h"
#include "light_grid.h"
#include "light_store.h"
#include "raw_lightmap.h"
#include "stored_lightmaps.h"
#include "surface_settings.h"

namespace q3 {

// The surfaces' slots (nothing for IBSP).
void writeStaticSurfaceStyles(Bsp& bsp);

// The grid's slots from lightGrid, just written; `unusedAmbient`: the bytes
// of max(world ambient, minimum grid light).
void writeStaticGridStyles(Bsp& bsp, const std::array<uint8_t, 3>& unusedAmbient);

struct RavenStyleInputs {
    const std::vector<SurfaceSettings>& settings;
    const LightmapLayout& layout;
    const StoredLightmaps& stored;
    const std::vector<StyleLight>& styles;
    const ColorConversion& cc;
    bool deluxe = false;     // a page's number is twice its index
    float vertexScale = 1;   // -vertexscale
    bool noVertex = false;   // -novertex: vertex-lit surfaces keep their colours
};

// A lightmapped surface's slots 1..3: its styled lightmaps' styles, pages,
// texel origins and per-vertex coordinates, and its vertex styles and
// colours the same (read from those lightmaps); a vertex-lit surface's: the
// lowest styles that light one of its vertexes, at most three, its
// lightmap styles the same.
void writeStyledSurfaces(Bsp& bsp, const RavenStyleInputs& in);

// Grid slots 1..3 of each cell: the lowest styles whose grid light there is
// not zero in bytes, at most three (their ambient and directed light; the
// direction stays the static light's).
void writeStyledGrid(Bsp& bsp, const std::vector<StyleLight>& styles, const std::vector<std::vector<GridSample>>& grids,
                     float gridScale, float gridAmbientScale, const ColorConversion& cc);

}  // namespace q3
