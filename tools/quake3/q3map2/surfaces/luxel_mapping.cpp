#include "luxel_mapping.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "tangent_frames.h"

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

}  // namespace

namespace {

// Barycentric coordinates of p in the 2D triangle, and how far outside it
// p lies (0 when inside), in luxels.
bool barycentric(const LightmapTriangle& t, const glm::vec2& p, float& l0, float& l1, float& l2, float& outside) {
    glm::vec2 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0], d = p - t.p[0];
    float det = e1.x * e2.y - e1.y * e2.x;
    if (std::fabs(det) < 1e-8f) return false;
    l1 = (d.x * e2.y - d.y * e2.x) / det;
    l2 = (e1.x * d.y - e1.y * d.x) / det;
    l0 = 1 - l1 - l2;
    outside = 0;
    const glm::vec2* P = t.p;
    float ls[3] = {l0, l1, l2};
    for (int k = 0; k < 3; ++k) {
        if (ls[k] >= 0) continue;
        // Distance to the edge opposite vertex k: the barycentric coordinate
        // times the height of the triangle over that edge.
        glm::vec2 a = P[(k + 1) % 3], b = P[(k + 2) % 3];
        float len = glm::length(b - a);
        if (len < 1e-6f) continue;
        float height = std::fabs(det) / len;
        outside = std::max(outside, -ls[k] * height);
    }
    return true;
}

void fromTriangle(const LightmapTriangle& t, float l0, float l1, float l2, glm::vec3& pos, glm::vec3& normal) {
    pos = t.w[0] * l0 + t.w[1] * l1 + t.w[2] * l2;
    float c0 = std::max(0.0f, l0), c1 = std::max(0.0f, l1), c2 = std::max(0.0f, l2), s = c0 + c1 + c2;
    if (s <= 0) s = c0 = 1;
    glm::vec3 n = (t.n[0] * c0 + t.n[1] * c1 + t.n[2] * c2) / s;
    float l = glm::length(n);
    normal = l > 1e-6f ? n / l : glm::vec3(0, 0, 1);
}

// Moves a sample out of solid, as q3map2 does: as placed, then (unless
// `nudge` is off: q3map2's -dark leaves a luxel in solid dark) nudged half
// of `luxelSize` each way along sDir and tDir, then at `lastResort` (if
// given).
// With `extra` (-extravisnudge, q3map2's) the cluster and the nudges are
// taken a unit further along `extra`, the sample kept where it was placed
// when that first test finds a cluster.
int placeSample(const BspTree& tree, glm::vec3& origin, const glm::vec3* lastResort, const glm::vec3& sDir,
                const glm::vec3& tDir, float luxelSize, bool nudge, const glm::vec3& extra = glm::vec3(0)) {
    const glm::vec3 at = origin + extra;
    float p[3] = {at.x, at.y, at.z};
    int c = tree.clusterForPoint(p, 0.125f);
    if (c >= 0 || !nudge) return c;
    static const float nudges[8][2] = {{-0.5f, 0}, {0.5f, 0}, {0, 0.5f}, {0, -0.5f},
                                       {-0.5f, 0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, -0.5f}};
    for (const auto& n : nudges) {
        glm::vec3 o = at + (sDir * n[0] + tDir * n[1]) * luxelSize;
        float q[3] = {o.x, o.y, o.z};
        c = tree.clusterForPoint(q, 0.125f);
        if (c >= 0) {
            origin = o;
            return c;
        }
    }
    if (!lastResort) return c;
    float q[3] = {lastResort->x, lastResort->y, lastResort->z};
    c = tree.clusterForPoint(q, 0.125f);
    if (c >= 0) origin = *lastResort;
    return c;
}

glm::vec3 axisDir(int axis) {
    glm::vec3 d(0);
    d[axis] = 1;
    return d;
}

// The point of a patch's light mesh at lightmap coordinates (fx, fy), on
// the mesh triangle that holds it (the quad's two, as q3map2 splits it): its
// position and normal interpolated from the triangle's corners.
bool onPatchMesh(const PatchMesh& m, float fx, float fy, glm::vec3& pos, glm::vec3& normal) {
    if (m.width < 2 || m.height < 2 || m.indexes.size() < size_t(m.width - 1) * size_t(m.height - 1) * 6) return false;
    auto column = [&](int x) { return m.verts[size_t(x)].lightmap[0]; };
    auto row = [&](int y) { return m.verts[size_t(y) * size_t(m.width)].lightmap[1]; };
    int x = 0, y = 0;
    while (x + 2 < m.width && column(x + 1) <= fx) ++x;
    while (y + 2 < m.height && row(y + 1) <= fy) ++y;
    const uint32_t* quad = &m.indexes[(size_t(y) * size_t(m.width - 1) + size_t(x)) * 6];
    float best = -1e30f;
    for (int t = 0; t < 2; ++t) {
        const BspDrawVert* c[3] = {&m.verts[quad[3 * t]], &m.verts[quad[3 * t + 1]], &m.verts[quad[3 * t + 2]]};
        const glm::vec2 a(c[0]->lightmap[0], c[0]->lightmap[1]), b(c[1]->lightmap[0], c[1]->lightmap[1]),
            d(c[2]->lightmap[0], c[2]->lightmap[1]);
        const float det = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
        if (std::fabs(det) < 1e-12f) continue;
        const float l1 = ((fx - a.x) * (d.y - a.y) - (d.x - a.x) * (fy - a.y)) / det;
        const float l2 = ((b.x - a.x) * (fy - a.y) - (fx - a.x) * (b.y - a.y)) / det;
        const float l0 = 1 - l1 - l2;
        // The triangle it lies in, else the one it is least outside.
        const float inside = std::min({l0, l1, l2});
        if (inside <= best) continue;
        best = inside;
        pos = gv(c[0]->xyz) * l0 + gv(c[1]->xyz) * l1 + gv(c[2]->xyz) * l2;
        normal = gv(c[0]->normal) * l0 + gv(c[1]->normal) * l1 + gv(c[2]->normal) * l2;
        const float len = glm::length(normal);
        normal = len > 1e-6f ? normal / len : glm::vec3(0);
    }
    return best > -1e29f;
}

}  // namespace

namespace {

// How a sample leaves the surface and solid: the push off it, and the last
// resort out of solid (the point pushed along the normal unless given;
// none with `noLastResort`).
struct Placement {
    float offset;
    const glm::vec3* lastResort = nullptr;
    bool noLastResort = false;
};

bool placeLuxelSample(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, int luxel, float fx, float fy,
                      SurfaceSample& out, bool extraVisNudge, const Placement& how) {
    glm::vec3 pos, normal, sDir, tDir, facing = raw.planeNormal;
    if (raw.patch) {
        if (!onPatchMesh(raw.patchMesh, fx, fy, pos, normal)) {
            const BspSurface& s = bsp.surfaces[raw.surfaces.front()];
            float u = raw.width > 1 ? fx / float(raw.width - 1) : 0, v = raw.height > 1 ? fy / float(raw.height - 1) : 0;
            BspDrawVert dv = evaluatePatch(&bsp.drawVerts[size_t(s.firstVert)], s.patchWidth, s.patchHeight, u, v);
            pos = gv(dv.xyz);
            normal = gv(dv.normal);
        }
        if (glm::length(normal) < 0.5f) normal = glm::vec3(0, 0, 1);
        patchTangents(normal, sDir, tDir);
    } else {
        int ti = raw.luxelTri[size_t(luxel)];
        if (ti < 0) return false;
        const LightmapTriangle& t = raw.tris[size_t(ti)];
        float l0, l1, l2, outside;
        if (!barycentric(t, {fx, fy}, l0, l1, l2, outside)) return false;
        fromTriangle(t, l0, l1, l2, pos, normal);
        if (!raw.pointNormals.empty()) {
            const glm::vec3 sum = raw.pointNormals[size_t(luxel)];
            if (glm::length(sum) > 1e-6f) normal = glm::normalize(sum);
        }
        if (raw.planeless) {
            planeVectors(t.plane, sDir, tDir);
            facing = t.plane;
        } else {
            // q3map2 nudges along the lightmap's axes carried onto the plane
            // (each axis tilted along the projection axis), so a nudged
            // sample stays on the surface.
            const glm::vec3 up = facing[raw.axis] != 0 ? axisDir(raw.axis) / facing[raw.axis] : glm::vec3(0);
            sDir = axisDir(raw.sAxis) - up * facing[raw.sAxis];
            tDir = axisDir(raw.tAxis) - up * facing[raw.tAxis];
        }
    }
    out.normal = normal;
    // q3map2 pushes a planar surface's sample off the plane along the
    // projection axis (towards the side the plane faces), a patch's along
    // its normal; the last resort out of solid is the point pushed along
    // the shading normal.
    glm::vec3 push = normal;
    if (!raw.patch) {
        push = axisDir(raw.axis);
        if (facing[raw.axis] < 0) push = -push;
    }
    out.origin = pos + push * how.offset;
    // The nudges out of solid are half a luxel on a planar surface, half a
    // unit on a patch or a plane-less surface (q3map2 steps along unit
    // tangents there).
    // -extravisnudge's unit step: along the plane for a planar lightmap,
    // else along the triangle's plane or the normal.
    const glm::vec3 extra = !extraVisNudge ? glm::vec3(0) : raw.patch ? normal : facing;
    const glm::vec3 pushed = pos + normal * how.offset;
    const glm::vec3* lastResort = how.noLastResort ? nullptr : how.lastResort ? how.lastResort : &pushed;
    out.cluster = placeSample(tree, out.origin, lastResort, sDir, tDir,
                              raw.patch || raw.planeless ? 1.0f : float(raw.sampleSize), raw.nudgeOutOfSolid, extra);
    return true;
}

}  // namespace

bool subSample(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, int luxel, float fx, float fy,
               SurfaceSample& out, bool extraVisNudge) {
    return placeLuxelSample(raw, bsp, tree, luxel, fx, fy, out, extraVisNudge, Placement{raw.sampleOffset});
}

namespace {

// The bounds and the distinct clusters of the lit samples.
void sampleBounds(RawLightmap& raw) {
    raw.mins = glm::vec3(1e30f);
    raw.maxs = glm::vec3(-1e30f);
    raw.clusters.clear();
    for (const SurfaceSample& s : raw.samples) {
        if (s.cluster < 0) continue;
        raw.mins = glm::min(raw.mins, s.origin);
        raw.maxs = glm::max(raw.maxs, s.origin);
        raw.clusters.push_back(s.cluster);
    }
    std::sort(raw.clusters.begin(), raw.clusters.end());
    raw.clusters.erase(std::unique(raw.clusters.begin(), raw.clusters.end()), raw.clusters.end());
}

// q3map2's mapping of a lightmap's surfaces. Each surface in turn: its
// triangles' corners, then their axial edges and then the triangles
// themselves split at the longest edge until no edge is longer than a luxel,
// each split point mapping the luxel it falls in if none did yet. A luxel is
// sampled where the grid puts it on the plane (a plane-less lightmap's: on
// the plane of the triangle that maps it); out of solid by the nudges or,
// as a last resort, at the point that fell in it; else it is in solid.
// On a planar lightmap a luxel in solid waits for a later surface, and then
// each luxel left unmapped next to a mapped one is sampled the same way, with
// q3map2's default push off the surface and no last resort. On a plane-less
// one any later point may map a luxel in solid again, there is no ring, and
// a luxel's normal is the sum of those of the points that fell in it once
// it was mapped.
class WalkMapper {
public:
    WalkMapper(RawLightmap& raw, const Bsp& bsp, const BspTree& tree)
        : raw_(raw), bsp_(bsp), tree_(tree), state_(raw.luxelCount(), Unmapped) {
        if (raw_.planeless) raw_.pointNormals.assign(raw_.luxelCount(), glm::vec3(0));
    }

    void run() {
        // q3map2 maps nothing onto a plane its projection axis lies in (a
        // lightmap axis given by a .srf may be one); a plane-less lightmap's
        // triangles are each checked alike where they are made.
        if (!raw_.planeless && raw_.planeNormal[raw_.axis] == 0) return;
        for (size_t k = 0; k < raw_.surfaces.size(); ++k) {
            if (k > 0)
                for (size_t i = 0; i < state_.size(); ++i)
                    if (state_[i] == InSolid) {
                        state_[i] = Unmapped;
                        raw_.luxelTri[i] = -1;
                        raw_.samples[i] = SurfaceSample{};
                    }
            for (int splitWhole = 0; splitWhole < 2; ++splitWhole)
                for (size_t ti = 0; ti < raw_.tris.size(); ++ti) {
                    if (raw_.tris[ti].surface != raw_.surfaces[k]) continue;
                    mapTriangle(int(ti), splitWhole != 0);
                }
        }
        if (!raw_.planeless) {
            mapRing();
            return;
        }
        // (where the normals cancel, the first point's stays)
        for (size_t i = 0; i < state_.size(); ++i) {
            const float len = glm::length(raw_.pointNormals[i]);
            if (state_[i] == Mapped && len > 1e-6f) raw_.samples[i].normal = raw_.pointNormals[i] / len;
        }
    }

private:
    enum State : uint8_t { Unmapped, Mapped, InSolid, RingMapped };
    struct Point {
        glm::vec2 luxel;
        glm::vec3 pos, normal;
    };

    void mapTriangle(int ti, bool splitWhole) {
        const LightmapTriangle& t = raw_.tris[size_t(ti)];
        Point c[3];
        for (int k = 0; k < 3; ++k) c[k] = Point{t.p[k], t.w[k], t.n[k]};
        for (const Point& p : c) mapPoint(p, ti);
        if (splitWhole) {
            split(c[0], c[1], c[2], ti);
            return;
        }
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 a = c[k].luxel, b = c[(k + 1) % 3].luxel;
            if (std::fabs(a.x - b.x) <= 0.01f || std::fabs(a.y - b.y) <= 0.01f)
                split(c[k], c[(k + 1) % 3], c[(k + 1) % 3], ti);
        }
    }

    void split(const Point& a, const Point& b, const Point& c, int ti) {
        const Point* v[3] = {&a, &b, &c};
        int longest = -1;
        float most = 0;
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 d = v[k]->luxel - v[(k + 1) % 3]->luxel;
            const float len2 = glm::dot(d, d);
            if (len2 > most) {
                most = len2;
                longest = k;
            }
        }
        if (longest < 0 || most <= 1.0f) return;
        const Point& p = *v[longest];
        const Point& q = *v[(longest + 1) % 3];
        // q3map2's midpoint: the normals' sum made unit (the first one's
        // where they cancel).
        const glm::vec3 sum = p.normal + q.normal;
        const float len = glm::length(sum);
        const Point mid{(p.luxel + q.luxel) * 0.5f, (p.pos + q.pos) * 0.5f, len > 0 ? sum / len : p.normal};
        mapPoint(mid, ti);
        const Point* first[3] = {v[0], v[1], v[2]};
        first[longest] = &mid;
        split(*first[0], *first[1], *first[2], ti);
        const Point* second[3] = {v[0], v[1], v[2]};
        second[(longest + 1) % 3] = &mid;
        split(*second[0], *second[1], *second[2], ti);
    }

    void mapPoint(const Point& p, int ti) {
        // The luxel whose cell holds the point (luxel centres are whole
        // coordinates), clamped to the lightmap.
        const int x = std::clamp(int(std::floor(p.luxel.x + 0.5f)), 0, raw_.width - 1);
        const int y = std::clamp(int(std::floor(p.luxel.y + 0.5f)), 0, raw_.height - 1);
        const size_t i = size_t(y) * size_t(raw_.width) + size_t(x);
        const float len = glm::length(p.normal);
        const glm::vec3 normal = len > 1e-6f ? p.normal / len : raw_.planeNormal;
        if (state_[i] == Mapped) {
            if (raw_.planeless) raw_.pointNormals[i] += normal;
            return;
        }
        if (state_[i] != Unmapped && !raw_.planeless) return;
        raw_.luxelTri[i] = ti;
        if (raw_.planeless) raw_.pointNormals[i] = normal;
        const glm::vec3 lastResort = p.pos + normal * raw_.sampleOffset;
        state_[i] = place(i, x, y, Placement{raw_.sampleOffset, &lastResort}) ? Mapped : InSolid;
        if (state_[i] == InSolid && raw_.planeless) raw_.pointNormals[i] = glm::vec3(0);
    }

    void mapRing() {
        const int w = raw_.width, h = raw_.height;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * size_t(w) + size_t(x);
                if (state_[i] != Unmapped) continue;
                int from = -1;
                for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1) && from < 0; ++ny)
                    for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1) && from < 0; ++nx) {
                        const size_t j = size_t(ny) * size_t(w) + size_t(nx);
                        if (state_[j] == Mapped) from = raw_.luxelTri[j];
                    }
                if (from < 0) continue;
                raw_.luxelTri[i] = from;
                Placement how{kDefaultSampleOffset};
                how.noLastResort = true;
                state_[i] = place(i, x, y, how) ? RingMapped : InSolid;
            }
    }

    bool place(size_t i, int x, int y, const Placement& how) {
        SurfaceSample s;
        if (!placeLuxelSample(raw_, bsp_, tree_, int(i), float(x), float(y), s, raw_.extraVisNudge, how)) {
            s = SurfaceSample{};
        }
        raw_.samples[i] = s;
        return s.cluster >= 0;
    }

    // q3map2's push off the surface where no shader gives one.
    static constexpr float kDefaultSampleOffset = 1.0f;

    RawLightmap& raw_;
    const Bsp& bsp_;
    const BspTree& tree_;
    std::vector<State> state_;
};

}  // namespace

void mapLuxels(RawLightmap& raw, const Bsp& bsp, const BspTree& tree) {
    const size_t n = raw.luxelCount();
    raw.samples.assign(n, SurfaceSample{});
    raw.luxelTri.assign(n, -1);
    raw.pointNormals.clear();
    if (!raw.patch) {
        WalkMapper(raw, bsp, tree).run();
        sampleBounds(raw);
        return;
    }
    for (int y = 0; y < raw.height; ++y)
        for (int x = 0; x < raw.width; ++x) {
            size_t i = size_t(y) * size_t(raw.width) + size_t(x);
            SurfaceSample s;
            if (!subSample(raw, bsp, tree, int(i), float(x), float(y), s, raw.extraVisNudge)) continue;
            raw.samples[i] = s;
            raw.luxelTri[i] = 0;
        }
    sampleBounds(raw);
}

}  // namespace q3
