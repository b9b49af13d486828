#include "bsp/bsp_raven.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace q3 {

namespace {

struct DiskDrawVert {
    Vec3f xyz;
    float st[2];
    float lightmap[kStyleSlots][2];
    Vec3f normal;
    uint8_t color[kStyleSlots][4];
};

struct DiskSurface {
    int32_t shaderNum, fogNum, surfaceType, firstVert, numVerts, firstIndex, numIndexes;
    uint8_t lightmapStyles[kStyleSlots];
    uint8_t vertexStyles[kStyleSlots];
    int32_t lightmapNum[kStyleSlots];
    int32_t lightmapX[kStyleSlots];
    int32_t lightmapY[kStyleSlots];
    int32_t lightmapWidth, lightmapHeight;
    Vec3f lightmapOrigin;
    Vec3f lightmapVecs[3];
    int32_t patchWidth, patchHeight;
};

struct DiskBrushSide {
    int32_t planeNum, shaderNum, surfaceNum;
};

static_assert(sizeof(DiskDrawVert) == kRavenDrawVertBytes);
static_assert(sizeof(DiskSurface) == kRavenSurfaceBytes);
static_assert(sizeof(DiskBrushSide) == kRavenBrushSideBytes);

template <typename Disk>
std::vector<Disk> records(const uint8_t* data, size_t count) {
    std::vector<Disk> v(count);
    if (count) std::memcpy(v.data(), data, count * sizeof(Disk));
    return v;
}

template <typename Disk>
std::vector<uint8_t> bytes(const std::vector<Disk>& v) {
    std::vector<uint8_t> out(v.size() * sizeof(Disk));
    if (!out.empty()) std::memcpy(out.data(), v.data(), out.size());
    return out;
}

bool near(uint8_t a, uint8_t b, bool wraps) {
    const int d = std::abs(int(a) - int(b));
    return d <= kRavenGridShareTolerance || (wraps && d >= 256 - kRavenGridShareTolerance - 1);
}

bool twins(const RavenGridPoint& a, const RavenGridPoint& b) {
    if (std::memcmp(a.styles, b.styles, sizeof(a.styles)) != 0) return false;
    for (int i = 0; i < 2; ++i)
        if (!near(a.latLong[i], b.latLong[i], true)) return false;
    for (int s = 0; s < kStyleSlots; ++s)
        for (int c = 0; c < 3; ++c)
            if (!near(a.ambient[s][c], b.ambient[s][c], false) || !near(a.directed[s][c], b.directed[s][c], false))
                return false;
    return true;
}

}  // namespace

size_t ravenRecordSize(int lump) {
    switch (lump) {
    case LumpDrawVerts: return kRavenDrawVertBytes;
    case LumpSurfaces: return kRavenSurfaceBytes;
    case LumpBrushSides: return kRavenBrushSideBytes;
    case LumpLightGrid: return kRavenGridPointBytes;
    case kLumpExtra: return 2;
    default: return 0;
    }
}

void readRavenDrawVerts(const uint8_t* data, size_t count, Bsp& bsp) {
    const std::vector<DiskDrawVert> d = records<DiskDrawVert>(data, count);
    bsp.drawVerts.resize(count);
    bsp.raven.verts.resize(count);
    for (size_t i = 0; i < count; ++i) {
        BspDrawVert& v = bsp.drawVerts[i];
        RavenVertex& r = bsp.raven.verts[i];
        v.xyz = d[i].xyz;
        std::memcpy(v.st, d[i].st, sizeof(v.st));
        std::memcpy(v.lightmap, d[i].lightmap[0], sizeof(v.lightmap));
        v.normal = d[i].normal;
        std::memcpy(v.color, d[i].color[0], sizeof(v.color));
        std::memcpy(r.lightmap, d[i].lightmap[1], sizeof(r.lightmap));
        std::memcpy(r.color, d[i].color[1], sizeof(r.color));
    }
}

std::vector<uint8_t> ravenDrawVertBytes(const Bsp& bsp) {
    std::vector<DiskDrawVert> d(bsp.drawVerts.size());
    for (size_t i = 0; i < d.size(); ++i) {
        const BspDrawVert& v = bsp.drawVerts[i];
        const RavenVertex& r = bsp.raven.verts[i];
        d[i].xyz = v.xyz;
        std::memcpy(d[i].st, v.st, sizeof(v.st));
        std::memcpy(d[i].lightmap[0], v.lightmap, sizeof(v.lightmap));
        d[i].normal = v.normal;
        std::memcpy(d[i].color[0], v.color, sizeof(v.color));
        std::memcpy(d[i].lightmap[1], r.lightmap, sizeof(r.lightmap));
        std::memcpy(d[i].color[1], r.color, sizeof(r.color));
    }
    return bytes(d);
}

void readRavenSurfaces(const uint8_t* data, size_t count, Bsp& bsp) {
    const std::vector<DiskSurface> d = records<DiskSurface>(data, count);
    bsp.surfaces.resize(count);
    bsp.raven.surfaces.resize(count);
    for (size_t i = 0; i < count; ++i) {
        const DiskSurface& x = d[i];
        bsp.surfaces[i] = BspSurface{x.shaderNum,     x.fogNum,        x.surfaceType,    x.firstVert,
                                     x.numVerts,      x.firstIndex,    x.numIndexes,     x.lightmapNum[0],
                                     x.lightmapX[0],  x.lightmapY[0],  x.lightmapWidth,  x.lightmapHeight,
                                     x.lightmapOrigin, {x.lightmapVecs[0], x.lightmapVecs[1], x.lightmapVecs[2]},
                                     x.patchWidth,    x.patchHeight};
        RavenSurface& r = bsp.raven.surfaces[i];
        std::memcpy(r.lightmapStyles, x.lightmapStyles, sizeof(r.lightmapStyles));
        std::memcpy(r.vertexStyles, x.vertexStyles, sizeof(r.vertexStyles));
        for (int k = 1; k < kStyleSlots; ++k) {
            r.lightmapNum[k - 1] = x.lightmapNum[k];
            r.lightmapX[k - 1] = x.lightmapX[k];
            r.lightmapY[k - 1] = x.lightmapY[k];
        }
    }
}

std::vector<uint8_t> ravenSurfaceBytes(const Bsp& bsp) {
    std::vector<DiskSurface> d(bsp.surfaces.size());
    for (size_t i = 0; i < d.size(); ++i) {
        const BspSurface& s = bsp.surfaces[i];
        const RavenSurface& r = bsp.raven.surfaces[i];
        DiskSurface& x = d[i];
        x.shaderNum = s.shaderNum, x.fogNum = s.fogNum, x.surfaceType = s.surfaceType;
        x.firstVert = s.firstVert, x.numVerts = s.numVerts, x.firstIndex = s.firstIndex, x.numIndexes = s.numIndexes;
        std::memcpy(x.lightmapStyles, r.lightmapStyles, sizeof(x.lightmapStyles));
        std::memcpy(x.vertexStyles, r.vertexStyles, sizeof(x.vertexStyles));
        x.lightmapNum[0] = s.lightmapNum, x.lightmapX[0] = s.lightmapX, x.lightmapY[0] = s.lightmapY;
        for (int k = 1; k < kStyleSlots; ++k) {
            x.lightmapNum[k] = r.lightmapNum[k - 1];
            x.lightmapX[k] = r.lightmapX[k - 1];
            x.lightmapY[k] = r.lightmapY[k - 1];
        }
        x.lightmapWidth = s.lightmapWidth, x.lightmapHeight = s.lightmapHeight;
        x.lightmapOrigin = s.lightmapOrigin;
        for (int k = 0; k < 3; ++k) x.lightmapVecs[k] = s.lightmapVecs[k];
        x.patchWidth = s.patchWidth, x.patchHeight = s.patchHeight;
    }
    return bytes(d);
}

void readRavenBrushSides(const uint8_t* data, size_t count, Bsp& bsp) {
    const std::vector<DiskBrushSide> d = records<DiskBrushSide>(data, count);
    bsp.brushSides.resize(count);
    bsp.raven.brushSideSurfaces.resize(count);
    for (size_t i = 0; i < count; ++i) {
        bsp.brushSides[i] = {d[i].planeNum, d[i].shaderNum};
        bsp.raven.brushSideSurfaces[i] = d[i].surfaceNum;
    }
}

std::vector<uint8_t> ravenBrushSideBytes(const Bsp& bsp) {
    std::vector<DiskBrushSide> d(bsp.brushSides.size());
    for (size_t i = 0; i < d.size(); ++i)
        d[i] = {bsp.brushSides[i].planeNum, bsp.brushSides[i].shaderNum, bsp.raven.brushSideSurfaces[i]};
    return bytes(d);
}

void readRavenGrid(const std::vector<uint8_t>& points, const std::vector<uint8_t>& indices, Bsp& bsp,
                   size_t& badIndices) {
    const std::vector<RavenGridPoint> shared =
        records<RavenGridPoint>(points.data(), points.size() / sizeof(RavenGridPoint));
    const size_t cells = indices.size() / 2;
    bsp.raven.grid.assign(cells, staticRavenGridPoint(BspGridPoint{}));
    bsp.lightGrid.assign(cells * sizeof(BspGridPoint), 0);
    badIndices = 0;
    for (size_t i = 0; i < cells; ++i) {
        uint16_t at;
        std::memcpy(&at, indices.data() + i * 2, 2);
        if (at >= shared.size()) {
            ++badIndices;
            continue;
        }
        const RavenGridPoint& p = shared[at];
        bsp.raven.grid[i] = p;
        BspGridPoint g;
        std::memcpy(g.ambient, p.ambient[0], 3);
        std::memcpy(g.directed, p.directed[0], 3);
        std::memcpy(g.latLong, p.latLong, 2);
        std::memcpy(bsp.lightGrid.data() + i * sizeof(BspGridPoint), &g, sizeof(g));
    }
}

void shareRavenGrid(const std::vector<RavenGridPoint>& cells, std::vector<uint8_t>& points,
                    std::vector<uint8_t>& indices) {
    std::vector<RavenGridPoint> shared;
    indices.assign(cells.size() * 2, 0);
    for (size_t i = 0; i < cells.size(); ++i) {
        size_t at = 0;
        while (at < shared.size() && !twins(shared[at], cells[i])) ++at;
        if (at == shared.size() && shared.size() < kRavenMaxGridPoints) shared.push_back(cells[i]);
        const uint16_t v = uint16_t(std::min(at, kRavenMaxGridPoints));
        std::memcpy(indices.data() + i * 2, &v, 2);
    }
    points = bytes(shared);
}

RavenSurface staticRavenSurface() {
    RavenSurface r{};
    for (int k = 0; k < kStyleSlots; ++k) r.lightmapStyles[k] = r.vertexStyles[k] = k ? kStyleNone : kStyleNormal;
    for (int k = 0; k < kStyleSlots - 1; ++k) r.lightmapNum[k] = kLightmapByVertex;
    return r;
}

RavenGridPoint staticRavenGridPoint(const BspGridPoint& slot0) {
    RavenGridPoint p{};
    std::memcpy(p.ambient[0], slot0.ambient, 3);
    std::memcpy(p.directed[0], slot0.directed, 3);
    std::memcpy(p.latLong, slot0.latLong, 2);
    for (int k = 0; k < kStyleSlots; ++k) p.styles[k] = k ? kStyleNone : kStyleNormal;
    return p;
}

void addStaticRavenData(Bsp& bsp) {
    bsp.raven.surfaces.assign(bsp.surfaces.size(), staticRavenSurface());
    bsp.raven.verts.assign(bsp.drawVerts.size(), RavenVertex{});
    bsp.raven.brushSideSurfaces.assign(bsp.brushSides.size(), -1);
    bsp.raven.grid.clear();
    for (size_t i = 0; i + sizeof(BspGridPoint) <= bsp.lightGrid.size(); i += sizeof(BspGridPoint)) {
        BspGridPoint g;
        std::memcpy(&g, bsp.lightGrid.data() + i, sizeof(g));
        bsp.raven.grid.push_back(staticRavenGridPoint(g));
    }
}

}  // namespace q3
