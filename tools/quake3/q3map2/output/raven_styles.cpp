#include "raven_styles.h"

#include <cstring>

#include "bsp/bsp_raven.h"

namespace q3 {

void writeStaticSurfaceStyles(Bsp& bsp) {
    if (!isRaven(bsp.format)) return;
    RavenData& r = bsp.raven;
    r.surfaces.resize(bsp.surfaces.size(), staticRavenSurface());
    for (size_t i = 0; i < bsp.surfaces.size(); ++i) {
        RavenSurface& rs = r.surfaces[i];
        if (bsp.surfaces[i].lightmapNum >= 0)
            for (int k = 0; k < kStyleSlots; ++k) rs.lightmapStyles[k] = k ? kStyleNone : kStyleNormal;
        else
            std::memcpy(rs.lightmapStyles, rs.vertexStyles, sizeof(rs.lightmapStyles));
        for (int k = 0; k < kStyleSlots - 1; ++k) rs.lightmapNum[k] = kLightmapByVertex;
    }
}

void writeStaticGridStyles(Bsp& bsp, const std::array<uint8_t, 3>& unusedAmbient) {
    if (!isRaven(bsp.format)) return;
    RavenData& r = bsp.raven;
    const size_t cells = bsp.lightGrid.size() / sizeof(BspGridPoint);
    r.grid.assign(cells, RavenGridPoint{});
    for (size_t i = 0; i < cells; ++i) {
        BspGridPoint g;
        std::memcpy(&g, bsp.lightGrid.data() + i * sizeof(g), sizeof(g));
        RavenGridPoint& p = r.grid[i];
        p = staticRavenGridPoint(g);
        for (int k = 1; k < kStyleSlots; ++k) std::memcpy(p.ambient[k], unusedAmbient.data(), 3);
    }
}

}  // namespace q3
