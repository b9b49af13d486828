#include "support/ray_sets.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <tuple>

namespace q3 {

std::vector<SurfacePoint> sampleSurfacePoints(const TraceGeometry& g, size_t count, uint32_t seed, float offset) {
    std::vector<double> cdf;
    std::vector<uint32_t> tris;
    double total = 0;
    for (uint32_t i = 0; i < g.triangles.size(); ++i) {
        const TraceTriangle& t = g.triangles[i];
        if (g.materials[t.material].kind != TraceMaterialKind::Opaque) continue;
        total += 0.5 * double(glm::length(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0])));
        cdf.push_back(total);
        tris.push_back(i);
    }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<SurfacePoint> pts;
    if (tris.empty()) return pts;
    pts.reserve(count);
    while (pts.size() < count) {
        size_t k = size_t(std::lower_bound(cdf.begin(), cdf.end(), U(rng) * total) - cdf.begin());
        const TraceTriangle& t = g.triangles[tris[std::min(k, tris.size() - 1)]];
        float a = float(U(rng)), b = float(U(rng));
        if (a + b > 1) {
            a = 1 - a;
            b = 1 - b;
        }
        glm::vec3 n = glm::normalize(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]));
        glm::vec3 p = t.v[0] + (t.v[1] - t.v[0]) * a + (t.v[2] - t.v[0]) * b;
        pts.push_back({p + n * offset, n});
    }
    return pts;
}

glm::vec3 cosineHemisphere(const glm::vec3& n, float u1, float u2) {
    float r = std::sqrt(u1), phi = 6.28318530718f * u2;
    glm::vec3 t = std::fabs(n.z) < 0.9f ? glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)))
                                        : glm::normalize(glm::cross(n, glm::vec3(1, 0, 0)));
    glm::vec3 b = glm::cross(n, t);
    return glm::normalize(t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * std::sqrt(std::max(0.f, 1 - u1)));
}

std::vector<Ray> coherentShadowRays(const TraceGeometry& g, size_t count, uint32_t seed) {
    std::vector<SurfacePoint> pts = sampleSurfacePoints(g, count, seed);
    std::vector<SurfacePoint> lights = sampleSurfacePoints(g, 64, seed + 1, 48.0f);
    std::vector<Ray> rays;
    if (lights.empty()) return rays;
    std::sort(pts.begin(), pts.end(), [](const SurfacePoint& a, const SurfacePoint& b) {
        auto key = [](const glm::vec3& p) {
            return std::make_tuple(int(std::floor(p.z / 256)), int(std::floor(p.y / 256)), int(std::floor(p.x / 256)), p.x,
                                   p.y);
        };
        return key(a.p) < key(b.p);
    });
    for (size_t i = 0; i < pts.size(); ++i) {
        const SurfacePoint& l = lights[(i / 4096) % lights.size()];
        glm::vec3 d = l.p - pts[i].p;
        float len = glm::length(d);
        Ray r;
        r.origin = pts[i].p;
        r.dir = len > 0 ? d / len : glm::vec3(0, 0, 1);
        r.tmax = len;
        rays.push_back(r);
    }
    return rays;
}

std::vector<Ray> incoherentRays(const TraceGeometry& g, size_t count, uint32_t seed, float length) {
    std::vector<SurfacePoint> pts = sampleSurfacePoints(g, count, seed);
    std::mt19937 rng(seed * 7 + 3);
    std::uniform_real_distribution<float> U(0, 1);
    std::vector<Ray> rays;
    rays.reserve(pts.size());
    for (const SurfacePoint& s : pts) {
        Ray r;
        r.origin = s.p;
        float u1 = U(rng), u2 = U(rng);
        r.dir = cosineHemisphere(s.n, u1, u2);
        r.tmax = length;
        rays.push_back(r);
    }
    return rays;
}

}  // namespace q3
