// Vertex light. The direct pass lights the vertices of vertex-lit surfaces
// (each where it lies, with q3map2's lattice retries; -areavertex over its triangles); lightmapped
// surfaces' vertices take their lightmap's light in the finishing pass
// (light_finish.h), for renderers that fall back to vertex light. The
// encoder turns the finished light into the drawverts' colour bytes.
#pragma once

#include "color_convert.h"
#include "light_store.h"
#include "lightmaps_ydnar.h"
#include "threads/thread_pool.h"

namespace q3 {

struct VertexLightStats {
    size_t litVertexes = 0;
};

// Whether a surface's vertex colours are written at all: not for surfaces
// without light, nor for shaders with q3map_noVertexLight.
bool vertexLightWanted(const SurfaceSettings& ss);

// Direct light at the vertices of vertex-lit surfaces, into vertexes.direct.
void lightVertexesDirect(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const Illuminator& illum,
                         const BspTree& tree, const LightOptions& opt, ThreadPool& pool, VertexStore& vertexes,
                         VertexLightStats* stats);

// Writes the drawverts' RGB bytes from vertexes.light (scaled by the
// shader's q3map_vertexScale and -vertexscale); with -novertex, vertex-lit
// surfaces keep their colours or get the given constant.
void encodeVertexColors(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                        const VertexStore& vertexes, const LightOptions& opt, const ColorConversion& cc);

}  // namespace q3
