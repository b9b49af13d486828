#include "bump_sources.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "bsp/patch_mesh.h"
#include "bsp/surface_triangles.h"
#include "common/strings.h"
#include "image/image.h"

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

}  // namespace

bool TextureAxes::mirrored(const glm::vec3& n) const { return glm::dot(n, glm::cross(s, t)) < 0; }

TextureAxes textureAxes(const Bsp& bsp, const BspSurface& surf) {
    // For each triangle, the world gradient of s and t (the directions in the
    // triangle's plane along which they grow, per unit); summed weighted by
    // area, then normalised.
    glm::vec3 gs(0), gt(0);
    auto add = [&](const BspDrawVert& a, const BspDrawVert& b, const BspDrawVert& c) {
        glm::vec3 e1 = gv(b.xyz) - gv(a.xyz), e2 = gv(c.xyz) - gv(a.xyz);
        float s1 = b.st[0] - a.st[0], s2 = c.st[0] - a.st[0];
        float t1 = b.st[1] - a.st[1], t2 = c.st[1] - a.st[1];
        float det = s1 * t2 - s2 * t1;
        if (!(std::fabs(det) > 1e-12f)) return;
        // e1 = S s1 + T t1, e2 = S s2 + T t2, solved for the tangent vectors.
        glm::vec3 S = (e1 * t2 - e2 * t1) / det, T = (e2 * s1 - e1 * s2) / det;
        float area = glm::length(glm::cross(e1, e2));
        float ls = glm::length(S), lt = glm::length(T);
        if (ls > 0) gs += S / ls * area;
        if (lt > 0) gt += T / lt * area;
    };
    const BspDrawVert* v = bsp.drawVerts.data() + surf.firstVert;
    auto mesh = [&] {
        return surf.patchWidth >= 3 && surf.patchHeight >= 3
                   ? tessellatePatch(v, surf.patchWidth, surf.patchHeight, 16.0f, 4)
                   : PatchMesh{};
    };
    forEachTriangle(bsp, surf, mesh, [&](const SurfaceTriangle& t) { add(*t.v[0], *t.v[1], *t.v[2]); });
    TextureAxes out;
    float ls = glm::length(gs), lt = glm::length(gt);
    if (ls > 0 && lt > 0) {
        out.s = gs / ls;
        out.t = gt / lt;
        out.valid = true;
    }
    return out;
}

BumpSource bumpSource(const ShaderInfo& si, const Vfs& vfs) {
    BumpSource b;
    if (!si.ssbumpImage.empty()) {
        b.image = si.ssbumpImage;
        b.ssbump = true;
    } else if (std::string n = si.normalMapPath(); !n.empty()) {
        b.image = n;
    } else {
        // The texture's companion: the image the shader draws (its first
        // stage's, or the shader name for an implicit shader), with a suffix.
        std::string base = si.name;
        for (const ShaderStage& st : si.stages)
            if (!st.normalMap && !st.lightmapStage && !st.map.empty() && st.map[0] != '$' && st.map[0] != '*') {
                base = normalizeGamePath(st.map);
                break;
            }
        if (auto dot = base.find_last_of('.'); dot != std::string::npos && base.find('/', dot) == std::string::npos)
            base.resize(dot);
        for (const char* suffix : {"_n", "_norm", "_nm"})
            if (auto found = findImagePath(vfs, base + suffix)) {
                b.image = *found;
                break;
            }
    }
    b.bumped = si.rnm.value_or(!b.image.empty());
    return b;
}

}  // namespace q3
