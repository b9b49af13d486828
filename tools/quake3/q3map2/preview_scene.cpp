#include "preview_scene.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "bsp/patch_mesh.h"

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

void addTriangle(PreviewScene& s, TraceGeometry& g, uint32_t surface, const BspDrawVert& a, const BspDrawVert& b,
                 const BspDrawVert& c) {
    PreviewTriangle t;
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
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

}  // namespace

PreviewScene buildPreviewScene(const Bsp& bsp, const std::vector<bool>& drawn, TraceBackendKind backend) {
    PreviewScene s;
    auto g = std::make_shared<TraceGeometry>();
    if (bsp.models.empty()) {
        s.trace = buildTraceScene(g, backend);
        return s;
    }
    const BspModel& world = bsp.models[0];
    for (int32_t i = world.firstSurface; i < world.firstSurface + world.numSurfaces; ++i) {
        const BspSurface& surf = bsp.surfaces[size_t(i)];
        if (!drawn[size_t(i)]) continue;
        const BspDrawVert* v = &bsp.drawVerts[size_t(surf.firstVert)];
        if (surf.surfaceType == SurfacePatch) {
            if (surf.patchWidth < 3 || surf.patchHeight < 3) continue;
            PatchMesh pm = tessellatePatch(v, surf.patchWidth, surf.patchHeight, 4.0f);
            for (size_t k = 0; k + 2 < pm.indexes.size(); k += 3)
                addTriangle(s, *g, uint32_t(i), pm.verts[pm.indexes[k]], pm.verts[pm.indexes[k + 1]],
                            pm.verts[pm.indexes[k + 2]]);
        } else if (surf.surfaceType == SurfacePlanar || surf.surfaceType == SurfaceTriangles) {
            for (int k = 0; k + 2 < surf.numIndexes; k += 3) {
                const int32_t* idx = &bsp.drawIndexes[size_t(surf.firstIndex + k)];
                addTriangle(s, *g, uint32_t(i), v[idx[0]], v[idx[1]], v[idx[2]]);
            }
        }
    }
    s.trace = buildTraceScene(g, backend);
    return s;
}

}  // namespace q3
