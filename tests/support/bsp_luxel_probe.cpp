#include "support/bsp_luxel_probe.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "bsp/surface_triangles.h"

namespace q3test {

namespace {

glm::vec3 vec(const q3::Vec3f& v) { return {v.x, v.y, v.z}; }

}  // namespace

glm::vec3 samplePageBytes(const uint8_t* px, int P, float s, float t) {
    const float x = s * float(P) - 0.5f, y = t * float(P) - 0.5f;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = x - float(x0), fy = y - float(y0);
    glm::vec3 out(0);
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
            const int xi = std::clamp(x0 + dx, 0, P - 1), yi = std::clamp(y0 + dy, 0, P - 1);
            const float w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
            const uint8_t* p = px + (size_t(yi) * size_t(P) + size_t(xi)) * 3;
            out += w * glm::vec3(p[0], p[1], p[2]);
        }
    return out;
}

namespace {

glm::vec3 samplePage(const q3::Bsp& bsp, int page, float s, float t) {
    return samplePageBytes(bsp.lightmaps.data() + size_t(page) * bsp.lightmapPageBytes(), bsp.lightmapPageSize, s, t);
}

}  // namespace

std::optional<BspLuxelProbe> probeLightmap(const q3::Bsp& bsp, const glm::vec3& point, const glm::vec3& normal,
                                        float maxDistance) {
    std::optional<BspLuxelProbe> best;
    const glm::vec3 n = glm::normalize(normal);
    for (size_t si = 0; si < bsp.surfaces.size(); ++si) {
        const q3::BspSurface& s = bsp.surfaces[si];
        if (s.lightmapNum < 0 || size_t(s.lightmapNum) >= bsp.lightmapPageCount()) continue;
        if (s.surfaceType != q3::SurfacePlanar && s.surfaceType != q3::SurfaceTriangles) continue;
        q3::forEachIndexedTriangle(bsp, s, [&](const q3::SurfaceTriangle& t) {
            const glm::vec3 a = vec(t.v[0]->xyz), b = vec(t.v[1]->xyz), c = vec(t.v[2]->xyz);
            glm::vec3 tn = glm::cross(b - a, c - a);
            const float len = glm::length(tn);
            if (len < 1e-6f) return;
            tn /= len;
            // Quake 3 winds triangles clockwise: face the way the vertices' normal does.
            if (glm::dot(tn, vec(t.v[0]->normal)) < 0) tn = -tn;
            if (glm::dot(tn, n) < 0.9f) return;
            const float d = glm::dot(point - a, tn);
            if (std::fabs(d) > maxDistance || (best && std::fabs(d) >= best->distance)) return;
            const glm::vec3 p = point - d * tn;
            // Barycentric coordinates of p.
            const float area = glm::dot(glm::cross(b - a, c - a), tn);
            const float wa = glm::dot(glm::cross(c - b, p - b), tn) / area;
            const float wb = glm::dot(glm::cross(a - c, p - c), tn) / area;
            const float wc = 1 - wa - wb;
            const float eps = -1e-4f;
            if (wa < eps || wb < eps || wc < eps) return;
            const float st[2] = {wa * t.v[0]->lightmap[0] + wb * t.v[1]->lightmap[0] + wc * t.v[2]->lightmap[0],
                                 wa * t.v[0]->lightmap[1] + wb * t.v[1]->lightmap[1] + wc * t.v[2]->lightmap[1]};
            BspLuxelProbe probe;
            probe.rgb = samplePage(bsp, s.lightmapNum, st[0], st[1]);
            probe.value = (probe.rgb.x + probe.rgb.y + probe.rgb.z) / 3.0f;
            probe.surface = int(si);
            probe.distance = std::fabs(d);
            probe.st[0] = st[0];
            probe.st[1] = st[1];
            best = probe;
        });
    }
    return best;
}

}  // namespace q3test
