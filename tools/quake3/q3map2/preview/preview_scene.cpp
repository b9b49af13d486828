#include "preview_scene.h"

#include "bsp/surface_triangles.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "bsp/patch_mesh.h"

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

struct Corner {
    const BspDrawVert* v;
    glm::vec3 light;
};

void addTriangle(PreviewScene& s, TraceGeometry& g, uint32_t surface, Corner ca, Corner cb, Corner cc) {
    PreviewTriangle t;
    const BspDrawVert &a = *ca.v, &b = *cb.v, &c = *cc.v;
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
    t.light[0] = ca.light;
    t.light[1] = cb.light;
    t.light[2] = cc.light;
    t.surface = surface;
    glm::vec3 p0 = gv(a.xyz), p1 = gv(b.xyz), p2 = gv(c.xyz);
    float worldArea = glm::length(glm::cross(p1 - p0, p2 - p0));
    if (!(worldArea > 1e-6f)) return;
    glm::vec2 s0(a.st[0], a.st[1]), s1(b.st[0], b.st[1]), s2(c.st[0], c.st[1]);
    glm::vec2 e1 = s1 - s0, e2 = s2 - s0;
    float stArea = std::fabs(e1.x * e2.y - e1.y * e2.x);
    t.stPerUnit = std::sqrt(stArea / worldArea);
    TraceTriangle tt;
    tt.v[0] = p0;
    tt.v[1] = p1;
    tt.v[2] = p2;
    tt.st[0] = s0;
    tt.st[1] = s1;
    tt.st[2] = s2;
    tt.surface = uint32_t(s.triangles.size());
    g.triangles.push_back(tt);
    s.triangles.push_back(t);
}

// A patch's vertex light interpolated as its other attributes are: the
// colours ride through the tessellation in the texture coordinates of a copy
// of the control points (the subdivision depends on positions alone, so both
// meshes have the same vertices in the same order).
std::vector<glm::vec3> tessellatedLight(const BspDrawVert* control, const glm::vec3* light, int width, int height,
                                        size_t expect) {
    std::vector<BspDrawVert> carrier(control, control + size_t(width) * size_t(height));
    for (size_t k = 0; k < carrier.size(); ++k) {
        carrier[k].st[0] = light[k].x;
        carrier[k].st[1] = light[k].y;
        carrier[k].lightmap[0] = light[k].z;
    }
    PatchMesh m = tessellatePatch(carrier.data(), width, height, 4.0f);
    std::vector<glm::vec3> out(expect, glm::vec3(0));
    for (size_t k = 0; k < std::min(expect, m.verts.size()); ++k)
        out[k] = glm::vec3(m.verts[k].st[0], m.verts[k].st[1], m.verts[k].lightmap[0]);
    return out;
}

}  // namespace

PreviewScene buildPreviewScene(const Bsp& bsp, const std::vector<bool>& drawn, const std::vector<glm::vec3>& vertexLight,
                               TraceBackendKind backend) {
    PreviewScene s;
    auto g = std::make_shared<TraceGeometry>();
    if (bsp.models.empty()) {
        s.trace = buildTraceScene(g, backend);
        return s;
    }
    // Every model's surfaces, as the engine draws the world and the brush
    // entities (placed at their origins by the caller).
    std::vector<bool> listed(bsp.surfaces.size(), false);
    for (const BspModel& md : bsp.models)
        for (int32_t i = md.firstSurface; i < md.firstSurface + md.numSurfaces; ++i)
            if (i >= 0 && size_t(i) < listed.size()) listed[size_t(i)] = true;
    for (int32_t i = 0; i < int32_t(bsp.surfaces.size()); ++i) {
        if (!listed[size_t(i)]) continue;
        const BspSurface& surf = bsp.surfaces[size_t(i)];
        if (!drawn[size_t(i)]) continue;
        const BspDrawVert* v = &bsp.drawVerts[size_t(surf.firstVert)];
        const glm::vec3* light = &vertexLight[size_t(surf.firstVert)];
        if (surf.surfaceType == SurfacePatch) {
            if (surf.patchWidth < 3 || surf.patchHeight < 3) continue;
            PatchMesh pm = tessellatePatch(v, surf.patchWidth, surf.patchHeight, 4.0f);
            std::vector<glm::vec3> pl = tessellatedLight(v, light, surf.patchWidth, surf.patchHeight, pm.verts.size());
            auto corner = [&](int k) { return Corner{&pm.verts[size_t(k)], pl[size_t(k)]}; };
            forEachMeshTriangle(pm, [&](const SurfaceTriangle& t) {
                addTriangle(s, *g, uint32_t(i), corner(t.index[0]), corner(t.index[1]), corner(t.index[2]));
            });
        } else if (surf.surfaceType == SurfacePlanar || surf.surfaceType == SurfaceTriangles) {
            auto corner = [&](int32_t k) { return Corner{&v[k], light[k]}; };
            forEachIndexedTriangle(bsp, surf, [&](const SurfaceTriangle& t) {
                addTriangle(s, *g, uint32_t(i), corner(t.index[0]), corner(t.index[1]), corner(t.index[2]));
            });
        }
    }
    s.trace = buildTraceScene(g, backend);
    return s;
}

}  // namespace q3
