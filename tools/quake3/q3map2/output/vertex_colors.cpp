#include "vertex_colors.h"

#include <algorithm>

namespace q3 {

void encodeVertexColors(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                        const VertexStore& vertexes, const VertexColorSettings& opt, const ColorConversion& cc) {
    for (size_t si = 0; si < bsp.surfaces.size(); ++si) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (!vertexLightWanted(ss)) continue;
        if (ss.lighting == SurfaceLighting::Lightmap && layout.surfaceRaw[si] < 0) continue;
        if (ss.lighting == SurfaceLighting::Vertex && opt.noVertex) {
            if (opt.constantVertexLight) {
                uint8_t v = uint8_t(std::clamp(*opt.constantVertexLight * 255.0f, 0.0f, 255.0f));
                for (int k = 0; k < s.numVerts; ++k)
                    for (int c = 0; c < 3; ++c) bsp.drawVerts[size_t(s.firstVert + k)].color[c] = v;
            }
            continue;
        }
        float scale = (ss.shader ? ss.shader->vertexScale : 1.0f) * opt.vertexScale;
        for (int k = 0; k < s.numVerts; ++k) {
            auto b = colorToBytes(vertexes.light[size_t(s.firstVert + k)], scale, cc);
            BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert + k)];
            dv.color[0] = b[0];
            dv.color[1] = b[1];
            dv.color[2] = b[2];
            // The Raven formats' slots no styled light reaches are black.
            if (si < bsp.raven.surfaces.size() && size_t(s.firstVert + k) < bsp.raven.verts.size())
                for (int slot = 1; slot < kStyleSlots; ++slot)
                    if (bsp.raven.surfaces[si].vertexStyles[slot] == kStyleNone)
                        for (int c = 0; c < 3; ++c) bsp.raven.verts[size_t(s.firstVert + k)].color[slot - 1][c] = 0;
        }
    }
}

}  // namespace q3
