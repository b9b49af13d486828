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

namespace {

// Slots 1..3 of a surface this run lights, before its styles fill them.
void clearStyledSlots(Bsp& bsp, size_t si) {
    const BspSurface& s = bsp.surfaces[si];
    RavenSurface& rs = bsp.raven.surfaces[si];
    for (int k = 1; k < kStyleSlots; ++k) rs.vertexStyles[k] = rs.lightmapStyles[k] = kStyleNone;
    for (int v = 0; v < s.numVerts; ++v)
        for (int k = 0; k < kStyleSlots - 1; ++k)
            for (int c = 0; c < 3; ++c) bsp.raven.verts[size_t(s.firstVert + v)].color[k][c] = 0;
}

// A lightmapped surface's styled slots from its raw lightmap's placements.
void lightmappedSlots(Bsp& bsp, size_t si, const RawLightmap& raw, const std::vector<const StyledPlacement*>& placed,
                      const std::vector<size_t>& layerOf, const RavenStyleInputs& in, float scale) {
    const BspSurface& s = bsp.surfaces[si];
    RavenSurface& rs = bsp.raven.surfaces[si];
    const float P = float(in.stored.pageSize);
    for (size_t k = 0; k < placed.size() && k + 1 < size_t(kStyleSlots); ++k) {
        const StyledPlacement& p = *placed[k];
        const int slot = int(k) + 1;
        rs.lightmapStyles[slot] = rs.vertexStyles[slot] = uint8_t(p.style);
        rs.lightmapNum[slot - 1] = in.deluxe ? 2 * p.page : p.page;
        rs.lightmapX[slot - 1] = p.x;
        rs.lightmapY[slot - 1] = p.y;
        const VertexStore& vs = in.styles[layerOf[k]].vertexes;
        for (int v = 0; v < s.numVerts; ++v) {
            const size_t dv = size_t(s.firstVert + v);
            const glm::vec2 l = raw.vertexLuxel(bsp, uint32_t(si), v);
            RavenVertex& rv = bsp.raven.verts[dv];
            rv.lightmap[slot - 1][0] = (float(p.x) + l.x + 0.5f) / P;
            rv.lightmap[slot - 1][1] = (float(p.y) + l.y + 0.5f) / P;
            if (dv < vs.light.size()) {
                const auto b = colorToBytes(vs.light[dv], scale, in.cc);
                for (int c = 0; c < 3; ++c) rv.color[slot - 1][c] = b[size_t(c)];
            }
        }
    }
}

// A vertex-lit surface's styled slots: the styles that light a vertex of it.
void vertexSlots(Bsp& bsp, size_t si, const RavenStyleInputs& in, float scale) {
    const BspSurface& s = bsp.surfaces[si];
    RavenSurface& rs = bsp.raven.surfaces[si];
    int slot = 1;
    for (const StyleLight& sl : in.styles) {
        if (slot >= kStyleSlots) break;
        bool lit = false;
        for (int v = 0; v < s.numVerts && !lit; ++v) {
            const size_t dv = size_t(s.firstVert + v);
            lit = dv < sl.vertexes.light.size() && colorToBytes(sl.vertexes.light[dv], scale, in.cc) != std::array<uint8_t, 3>{0, 0, 0};
        }
        if (!lit) continue;
        rs.vertexStyles[slot] = rs.lightmapStyles[slot] = uint8_t(sl.style);
        for (int v = 0; v < s.numVerts; ++v) {
            const size_t dv = size_t(s.firstVert + v);
            const auto b = colorToBytes(sl.vertexes.light[dv], scale, in.cc);
            for (int c = 0; c < 3; ++c) bsp.raven.verts[dv].color[slot - 1][c] = b[size_t(c)];
        }
        ++slot;
    }
}

}  // namespace

void writeStyledSurfaces(Bsp& bsp, const RavenStyleInputs& in) {
    if (!isRaven(bsp.format) || in.styles.empty()) return;
    bsp.raven.surfaces.resize(bsp.surfaces.size(), staticRavenSurface());
    bsp.raven.verts.resize(bsp.drawVerts.size(), RavenVertex{});
    std::vector<std::vector<const StyledPlacement*>> byRaw(in.layout.raws.size());
    for (const StyledPlacement& p : in.stored.styled) byRaw[p.raw].push_back(&p);
    for (size_t si = 0; si < bsp.surfaces.size() && si < in.settings.size(); ++si) {
        const SurfaceSettings& ss = in.settings[si];
        if (!vertexLightWanted(ss)) continue;
        const float scale = (ss.shader ? ss.shader->vertexScale : 1.0f) * in.vertexScale;
        const int r = si < in.layout.surfaceRaw.size() ? in.layout.surfaceRaw[si] : -1;
        if (ss.lighting == SurfaceLighting::Lightmap && r >= 0 && bsp.surfaces[si].lightmapNum >= 0) {
            clearStyledSlots(bsp, si);
            std::vector<size_t> layerOf;
            for (const StyledPlacement* p : byRaw[size_t(r)])
                for (size_t k = 0; k < in.styles.size(); ++k)
                    if (in.styles[k].style == p->style) layerOf.push_back(k);
            lightmappedSlots(bsp, si, in.layout.raws[size_t(r)], byRaw[size_t(r)], layerOf, in, scale);
        } else if (ss.lighting == SurfaceLighting::Vertex && !in.noVertex) {
            clearStyledSlots(bsp, si);
            vertexSlots(bsp, si, in, scale);
        }
    }
}

void writeStyledGrid(Bsp& bsp, const std::vector<StyleLight>& styles, const std::vector<std::vector<GridSample>>& grids,
                     float gridScale, float gridAmbientScale, const ColorConversion& cc) {
    if (!isRaven(bsp.format)) return;
    for (size_t i = 0; i < bsp.raven.grid.size(); ++i) {
        RavenGridPoint& p = bsp.raven.grid[i];
        int slot = 1;
        for (size_t k = 0; k < styles.size() && k < grids.size() && slot < kStyleSlots; ++k) {
            if (i >= grids[k].size() || !grids[k][i].valid) continue;
            auto a = colorToBytes(grids[k][i].ambient, gridScale * gridAmbientScale, cc);
            const auto d = colorToBytes(grids[k][i].directed, gridScale, cc);
            const std::array<uint8_t, 3> black{0, 0, 0};
            if (a == black && d == black) continue;
            if (a == black) a = {1, 1, 1};  // as q3map2 writes every slot with directed light
            p.styles[slot] = uint8_t(styles[k].style);
            std::memcpy(p.ambient[slot], a.data(), 3);
            std::memcpy(p.directed[slot], d.data(), 3);
            ++slot;
        }
    }
}

}  // namespace q3
