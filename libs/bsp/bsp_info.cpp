#include "bsp/bsp_info.h"

#include <cstring>

#include "common/strings.h"

namespace q3 {

BspStats computeBspStats(const Bsp& bsp) {
    BspStats st;
    for (const BspSurface& s : bsp.surfaces) {
        switch (s.surfaceType) {
        case SurfacePlanar: ++st.planarSurfaces; break;
        case SurfacePatch: ++st.patchSurfaces; break;
        case SurfaceTriangles: ++st.triangleSurfaces; break;
        case SurfaceFlare: ++st.flareSurfaces; break;
        default: ++st.badSurfaces; break;
        }
        if (s.lightmapNum >= 0) {
            ++st.lightmappedSurfaces;
            st.maxLightmapNum = std::max(st.maxLightmapNum, s.lightmapNum);
        } else if (s.lightmapNum == kLightmapByVertex) {
            ++st.vertexLitSurfaces;
        } else {
            ++st.unlitSurfaces;
        }
    }
    st.lightmapPages = bsp.lightmapPageCount();
    st.externalLightmaps = st.maxLightmapNum >= int(st.lightmapPages);
    st.gridPoints = bsp.lightGrid.size() / sizeof(BspGridPoint);
    if (bsp.visibility.size() >= 8) {
        std::memcpy(&st.visClusters, bsp.visibility.data(), 4);
        std::memcpy(&st.visBytesPerCluster, bsp.visibility.data() + 4, 4);
    }
    return st;
}

std::string describeBsp(const Bsp& bsp, const std::string& name) {
    const BspLayout& L = bsp.layout;
    BspStats st = computeBspStats(bsp);
    std::string s = format("%s: %s version %d\n", name.c_str(), bspFormatName(bsp.format), bsp.version);
    s += "  lump            offset     length    records\n";
    const size_t counts[kBspLumpCount] = {
        bsp.entities.size(),     bsp.shaders.size(),    bsp.planes.size(),     bsp.nodes.size(),
        bsp.leafs.size(),        bsp.leafSurfaces.size(), bsp.leafBrushes.size(), bsp.models.size(),
        bsp.brushes.size(),      bsp.brushSides.size(), bsp.drawVerts.size(),  bsp.drawIndexes.size(),
        bsp.fogs.size(),         bsp.surfaces.size(),   bsp.lightmapPageCount(), st.gridPoints,
        bsp.visibility.size()};
    for (int i = 0; i < kBspLumpCount; ++i)
        s += format("  %-14s %8d %10d %10zu\n", lumpName(i), L.valid ? L.offset[size_t(i)] : 0,
                    L.valid ? L.length[size_t(i)] : 0, counts[i]);
    s += format("surfaces: %zu planar, %zu patch, %zu triangle soup, %zu flare\n", st.planarSurfaces,
                st.patchSurfaces, st.triangleSurfaces, st.flareSurfaces);
    s += format("lighting: %zu lightmapped, %zu vertex lit, %zu without light\n", st.lightmappedSurfaces,
                st.vertexLitSurfaces, st.unlitSurfaces);
    s += format("lightmaps: %zu internal 128x128 page%s", st.lightmapPages, st.lightmapPages == 1 ? "" : "s");
    if (st.externalLightmaps)
        s += format(", surfaces reference pages up to %d (external lightmaps)", st.maxLightmapNum);
    s += "\n";
    s += format("light grid: %zu points\n", st.gridPoints);
    if (bsp.visibility.size() > 8)
        s += format("visibility: %d clusters, %d bytes per cluster\n", st.visClusters, st.visBytesPerCluster);
    else
        s += "visibility: none (everything visible)\n";
    return s;
}

}  // namespace q3
