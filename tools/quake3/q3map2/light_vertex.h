// Vertex colours: computed at the vertices of vertex-lit surfaces, and
// taken from the lightmap for lightmapped ones (as q3map2 does, for
// renderers that fall back to vertex light).
#pragma once

#include "color_convert.h"
#include "lightmaps_ydnar.h"
#include "threads/thread_pool.h"

namespace q3 {

struct VertexLightStats {
    size_t litVertexes = 0, lightmappedVertexes = 0;
};

// Float vertex light per drawvert (0..255 scale), for HDR sidecars; the
// BSP's vertex colours are written from it.
std::vector<glm::vec3> illuminateVertexes(Bsp& bsp, const std::vector<SurfaceSettings>& settings,
                                          const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                                          const Illuminator& illum, const BspTree& tree, const glm::vec3& ambient,
                                          const glm::vec3& minVertexLight, const LightOptions& opt,
                                          const ColorConversion& cc, ThreadPool& pool, VertexLightStats* stats);

}  // namespace q3
