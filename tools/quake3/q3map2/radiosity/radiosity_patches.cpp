#include "radiosity_patches.h"

#include "bsp/surface_triangles.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) {
    return {v.x, v.y, v.z};
}

uint64_t planeKey(const glm::vec3& n, float d, int dOffset = 0) {
    auto q = [](float v) { return uint64_t(uint32_t(int32_t(std::lround(v * 100.0f)) + (1 << 20))) & 0x1fffff; };
    uint64_t k = q(n.x) | q(n.y) << 21 | q(n.z) << 42;
    return k * 0x9e3779b97f4a7c15ull ^ uint64_t(uint32_t(int32_t(std::lround(d)) + dOffset));
}

// World area of one luxel of a raw lightmap at luxel i.
float luxelArea(const RawLightmap& raw, size_t i) {
    const SurfaceSample& s = raw.samples[i];
    if (!raw.patch) {
        float c = std::fabs(s.normal[raw.axis]);
        float ss = float(raw.sampleSize);
        return ss * ss / std::max(c, 0.2f);
    }
    // A patch's luxels follow its rows and columns: the area spanned by the
    // neighbouring luxels' surface points.
    const int w = raw.width, h = raw.height;
    int x = int(i % size_t(w)), y = int(i / size_t(w));
    auto at = [&](int xx, int yy) {
        const SurfaceSample& n = raw.samples[size_t(yy) * size_t(w) + size_t(xx)];
        return n.origin - n.normal * raw.sampleOffset;
    };
    int x0 = std::max(0, x - 1), x1 = std::min(w - 1, x + 1), y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
    glm::vec3 du = x1 > x0 ? (at(x1, y) - at(x0, y)) / float(x1 - x0) : glm::vec3(0);
    glm::vec3 dv = y1 > y0 ? (at(x, y1) - at(x, y0)) / float(y1 - y0) : glm::vec3(0);
    return glm::length(glm::cross(du, dv));
}

}  // namespace

glm::vec3 shaderReflectivity(const ShaderInfo& si, ImageCache& images, const PatchSettings& ps) {
    glm::vec3 c(0.5f);  // no image: a mid grey, as an untextured surface
    for (const std::string& name : si.colorImageCandidates())
        if (auto img = images.get(name)) {
            const auto& a = ps.srgbTextures ? img->averageLinearColor : img->averageColor;
            c = {a[0], a[1], a[2]};
            break;
        }
    float grey = (c.x + c.y + c.z) / 3.0f;
    c = glm::vec3(grey) + (c - glm::vec3(grey)) * ps.colorRatio;
    c *= ps.reflectivityScale * si.bounceScale.value_or(1.0f);
    return glm::clamp(c, glm::vec3(0), glm::vec3(0.99f));
}

namespace {

// Each shader's reflectivity, found once.
class Reflectivities {
public:
    Reflectivities(ImageCache& images, const PatchSettings& ps) : images_(images), ps_(ps) {}
    glm::vec3 of(const ShaderInfo* si) {
        if (!si) return glm::vec3(0.5f * ps_.reflectivityScale);
        auto it = rho_.find(si);
        if (it != rho_.end()) return it->second;
        glm::vec3 r = shaderReflectivity(*si, images_, ps_);
        rho_.emplace(si, r);
        return r;
    }

private:
    ImageCache& images_;
    const PatchSettings& ps_;
    std::unordered_map<const ShaderInfo*, glm::vec3> rho_;
};

// A planar lightmap's plane, normal and distance (zero for patch-mapped ones).
glm::vec4 rawPlaneOf(const Bsp& b, const std::vector<SurfaceSettings>& settings, const RawLightmap& raw) {
    if (raw.patch || raw.surfaces.empty()) return glm::vec4(0);
    const SurfaceSettings& ss = settings[raw.surfaces.front()];
    const float d = glm::dot(ss.planeNormal, gv(b.drawVerts[size_t(b.surfaces[raw.surfaces.front()].firstVert)].xyz));
    return glm::vec4(ss.planeNormal, d);
}

// The quad of cell (cx, cy) of n x n luxels on a planar lightmap's plane,
// wound to face the patch's normal.
void cellQuad(const RawLightmap& raw, const glm::vec4& plane, int n, int cx, int cy, Patch& p) {
    const glm::vec3 planeN(plane);
    const float planeD = plane.w;
    auto onPlane = [&](float lx, float ly) {
        glm::vec3 w(0);
        w[raw.sAxis] = float((double(lx) + raw.baseS) * raw.sampleSize);
        w[raw.tAxis] = float((double(ly) + raw.baseT) * raw.sampleSize);
        w[raw.axis] = (planeD - planeN[raw.sAxis] * w[raw.sAxis] - planeN[raw.tAxis] * w[raw.tAxis]) / planeN[raw.axis];
        return w;
    };
    const float x0 = float(cx * n) - 0.5f, x1 = float(std::min(raw.width, (cx + 1) * n)) - 0.5f;
    const float y0 = float(cy * n) - 0.5f, y1 = float(std::min(raw.height, (cy + 1) * n)) - 0.5f;
    p.corners[0] = onPlane(x0, y0);
    p.corners[1] = onPlane(x1, y0);
    p.corners[2] = onPlane(x1, y1);
    p.corners[3] = onPlane(x0, y1);
    if (glm::dot(glm::cross(p.corners[1] - p.corners[0], p.corners[2] - p.corners[0]), p.normal) < 0)
        std::swap(p.corners[1], p.corners[3]);
    p.hasQuad = true;
}

// Raw lightmap r's patches: its mapped luxels summed into cells of n x n,
// each cell with light one patch.
void rawPatches(const Bsp& b, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                const LuxelStore& st, size_t r, const PatchSettings& ps, Reflectivities& reflect, PatchSet& set) {
    const RawLightmap& raw = layout.raws[r];
    const int n = std::max(1, raw.shader && raw.shader->bouncePatchSize ? *raw.shader->bouncePatchSize : ps.patchSize);
    PatchSet::RawCells& cells = set.raws[r];
    cells.size = n;
    cells.cellsX = (raw.width + n - 1) / n;
    cells.cellsY = (raw.height + n - 1) / n;
    cells.patchOfCell.assign(size_t(cells.cellsX) * size_t(cells.cellsY), -1);
    if (raw.collisionOnly || (raw.shader && raw.shader->has(ParmSky))) return;
    // Surfaces of different shaders may share a lightmap: each luxel
    // reflects as its own surface's shader does.
    auto reflectivityOf = [&](size_t luxel) {
        const int ti = raw.luxelTri[luxel];
        const ShaderInfo* shader = raw.shader;
        if (ti >= 0 && size_t(ti) < raw.tris.size()) shader = settings[raw.tris[size_t(ti)].surface].shader;
        return reflect.of(shader);
    };
    const glm::vec4 plane = rawPlaneOf(b, settings, raw);
    if (!raw.patch && !raw.surfaces.empty()) {
        set.rawPlane.resize(layout.raws.size(), glm::vec4(0));
        set.rawPlane[r] = plane;
        set.rawsOnPlane[planeKey(glm::vec3(plane), plane.w)].push_back(uint32_t(r));
    }
    std::vector<Patch> cellPatch(cells.patchOfCell.size());
    for (size_t i = 0; i < raw.luxelCount(); ++i) {
        const SurfaceSample& s = raw.samples[i];
        if (raw.luxelTri[i] < 0 || s.cluster < 0) continue;
        int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
        Patch& p = cellPatch[size_t(y / n) * size_t(cells.cellsX) + size_t(x / n)];
        float a = luxelArea(raw, i);
        p.area += a;
        p.origin += (s.origin - s.normal * raw.sampleOffset) * a;
        p.normal += s.normal * a;
        p.direct += st.direct[i] * a;
        p.reflectivity += reflectivityOf(i) * a;
    }
    for (size_t c = 0; c < cellPatch.size(); ++c) {
        Patch& p = cellPatch[c];
        if (p.area <= 0 || glm::length(p.normal) <= 0) continue;
        p.origin /= p.area;
        p.direct /= p.area;
        p.normal = glm::normalize(p.normal);
        p.size = std::sqrt(p.area);
        p.reflectivity /= p.area;
        if (!raw.patch && std::fabs(plane[raw.axis]) > 0.2f)
            cellQuad(raw, plane, n, int(c % size_t(cells.cellsX)), int(c / size_t(cells.cellsX)), p);
        cells.patchOfCell[c] = int32_t(set.patches.size());
        set.patches.push_back(p);
    }
}

// A vertex-lit surface's patches: one per triangle, with the mean of its
// corners' direct light.
void trianglePatches(const Bsp& b, const BspSurface& s, const VertexStore& vertexes, const glm::vec3& reflectivity,
                     PatchSet& set) {
    forEachIndexedTriangle(b, s, [&](const SurfaceTriangle& t) {
        Patch p;
        glm::vec3 v[3], d(0);
        for (int c = 0; c < 3; ++c) {
            size_t vi = size_t(s.firstVert + t.index[c]);
            v[c] = gv(b.drawVerts[vi].xyz);
            d += vertexes.direct.empty() ? glm::vec3(0) : vertexes.direct[vi];
        }
        glm::vec3 cr = glm::cross(v[1] - v[0], v[2] - v[0]);
        p.area = 0.5f * glm::length(cr);
        p.origin = (v[0] + v[1] + v[2]) / 3.0f;
        glm::vec3 vn = gv(t.v[0]->normal);
        p.normal = p.area > 0 ? glm::normalize(cr) : vn;
        if (glm::dot(p.normal, vn) < 0) p.normal = -p.normal;
        p.size = std::sqrt(p.area);
        p.direct = d / 3.0f;
        p.reflectivity = p.area > 0 ? reflectivity : glm::vec3(0);
        set.patches.push_back(p);
    });
}

// Trace triangles of patches and of vertex-lit surfaces: the patch nearest
// their centre among their surface's.
void traceTrianglePatches(const Bsp& b, const LightmapLayout& layout, const TraceGeometry& geometry, PatchSet& set) {
    set.trianglePatch.assign(geometry.triangles.size(), -1);
    for (size_t t = 0; t < geometry.triangles.size(); ++t) {
        const TraceTriangle& tri = geometry.triangles[t];
        if (tri.surface >= b.surfaces.size()) continue;
        glm::vec3 centre = (tri.v[0] + tri.v[1] + tri.v[2]) / 3.0f;
        int32_t best = -1;
        float bestD = 1e30f;
        auto consider = [&](int32_t p) {
            float d = glm::length(set.patches[size_t(p)].origin - centre);
            if (d < bestD) bestD = d, best = p;
        };
        const int r = layout.surfaceRaw[tri.surface];
        if (r >= 0 && layout.raws[size_t(r)].patch) {
            for (int32_t p : set.raws[size_t(r)].patchOfCell)
                if (p >= 0) consider(p);
        } else if (int32_t first = set.firstTrianglePatch[tri.surface]; first >= 0) {
            const BspSurface& s = b.surfaces[tri.surface];
            for (int32_t k = 0; k < s.numIndexes / 3; ++k) consider(first + k);
        }
        set.trianglePatch[t] = best;
    }
}

}  // namespace

PatchSet buildPatches(const LightInputs& in, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                      const std::vector<LuxelStore>& stores, const VertexStore& vertexes, const TraceGeometry& geometry,
                      const PatchSettings& ps) {
    const Bsp& b = in.bsp;
    PatchSet set;
    Reflectivities reflect(*in.images, ps);
    set.raws.resize(layout.raws.size());
    for (size_t r = 0; r < layout.raws.size(); ++r) rawPatches(b, settings, layout, stores[r], r, ps, reflect, set);
    set.firstTrianglePatch.assign(b.surfaces.size(), -1);
    for (size_t si = 0; si < b.surfaces.size(); ++si) {
        const BspSurface& s = b.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (ss.lighting != SurfaceLighting::Vertex || s.numIndexes < 3) continue;
        if (ss.shader && (ss.shader->has(ParmSky) || ss.shader->has(ParmNoDraw))) continue;
        const glm::vec3 reflectivity = reflect.of(ss.shader);
        set.firstTrianglePatch[si] = int32_t(set.patches.size());
        trianglePatches(b, s, vertexes, reflectivity, set);
    }
    traceTrianglePatches(b, layout, geometry, set);
    return set;
}

namespace {

// The patch of the cell of raw lightmap r that `point` projects into, or of a
// neighbouring cell when that one has no mapped luxel (a surface's edge).
int32_t patchInRaw(const PatchSet& set, const LightmapLayout& layout, size_t r, const glm::vec3& point) {
    const RawLightmap& raw = layout.raws[r];
    const PatchSet::RawCells& cells = set.raws[r];
    float fx = float(double(point[raw.sAxis]) / raw.sampleSize - raw.baseS);
    float fy = float(double(point[raw.tAxis]) / raw.sampleSize - raw.baseT);
    int x = std::clamp(int(std::lround(fx)), 0, raw.width - 1), y = std::clamp(int(std::lround(fy)), 0, raw.height - 1);
    int cx = x / cells.size, cy = y / cells.size;
    int32_t p = cells.patchOfCell[size_t(cy) * size_t(cells.cellsX) + size_t(cx)];
    if (p >= 0) return p;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= cells.cellsX || ny >= cells.cellsY) continue;
            int32_t q = cells.patchOfCell[size_t(ny) * size_t(cells.cellsX) + size_t(nx)];
            if (q >= 0) return q;
        }
    return -1;
}

}  // namespace

int32_t patchAt(const PatchSet& set, const LightmapLayout& layout, const Bsp& bsp, const TraceGeometry& geometry,
                uint32_t triangle, const glm::vec3& point) {
    if (triangle >= geometry.triangles.size()) return -1;
    if (set.trianglePatch[triangle] >= 0) return set.trianglePatch[triangle];
    const TraceTriangle& tri = geometry.triangles[triangle];
    if (tri.surface < bsp.surfaces.size()) {
        int r = layout.surfaceRaw[tri.surface];
        return r < 0 ? -1 : patchInRaw(set, layout, size_t(r), point);
    }
    // A brush face: the drawn surface lying on it, if any, is what is seen;
    // one no drawn surface lies on (caulk, the inside of a wall) absorbs.
    glm::vec3 n = glm::cross(tri.v[1] - tri.v[0], tri.v[2] - tri.v[0]);
    if (glm::length(n) <= 0) return -1;
    n = glm::normalize(n);
    float d = glm::dot(n, tri.v[0]);
    for (int off : {0, -1, 1}) {
        auto it = set.rawsOnPlane.find(planeKey(n, d, off));
        if (it == set.rawsOnPlane.end()) continue;
        for (uint32_t pr : it->second) {
            const glm::vec4& pl = set.rawPlane[pr];
            if (glm::dot(glm::vec3(pl), n) < 0.999f || std::fabs(glm::dot(glm::vec3(pl), point) - pl.w) > 1.0f)
                continue;
            const RawLightmap& lr = layout.raws[pr];
            float fx = float(double(point[lr.sAxis]) / lr.sampleSize - lr.baseS);
            float fy = float(double(point[lr.tAxis]) / lr.sampleSize - lr.baseT);
            if (fx < -1 || fy < -1 || fx > float(lr.width) || fy > float(lr.height)) continue;
            int32_t p = patchInRaw(set, layout, pr, point);
            if (p >= 0) return p;
        }
    }
    return -1;
}

}  // namespace q3
