#include "trace/trace_scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "image/image.h"

namespace q3 {

float rayEpsilon(const glm::vec3& p) {
    float m = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    return std::max(0.01f, m * 1.0e-5f);
}

TraceScene::TraceScene(std::shared_ptr<const TraceGeometry> g) : geometry_(std::move(g)) {
    for (uint32_t i = 0; i < geometry_->triangles.size(); ++i) {
        const TraceTriangle& t = geometry_->triangles[i];
        if (geometry_->materials[t.material].kind == TraceMaterialKind::Opaque) opaqueTriangles_.push_back(i);
        else specialTriangles_.push_back(i);
    }
    specialCount_ = specialTriangles_.size();
}

bool ignoresHit(const Ray& ray, const TraceGeometry& g, uint32_t tri, float t) {
    if (ray.ignoreSurface == UINT32_MAX || g.triangles[tri].surface != ray.ignoreSurface) return false;
    return t < ray.ignoreRadius || t > ray.tmax - ray.ignoreRadius;
}

Hit TraceScene::closestHitAll(const Ray& ray) const {
    Hit a = closestHit(ray, TraceSet::Opaque);
    if (!hasSpecial()) return a;
    Ray r = ray;
    if (a.hit) r.tmax = a.t;
    Hit b = closestHit(r, TraceSet::Special);
    return b.hit ? b : a;
}

void TraceScene::occludedBatch(std::span<const Ray> rays, std::span<uint8_t> out) const {
    for (size_t i = 0; i < rays.size(); ++i) out[i] = occluded(rays[i]) ? 1 : 0;
}

void TraceScene::closestHitBatch(std::span<const Ray> rays, TraceSet set, std::span<Hit> out) const {
    for (size_t i = 0; i < rays.size(); ++i) out[i] = closestHit(rays[i], set);
}

float TraceScene::walkSpecial(const Ray& ray, Transmission& out, bool stopAtSky, int skyShader) const {
    return walkSpecialFrom(ray, closestHit(ray, TraceSet::Special), out, stopAtSky, skyShader);
}

float TraceScene::walkSpecialFrom(const Ray& ray, Hit h, Transmission& out, bool stopAtSky, int skyShader) const {
    const TraceGeometry& g = *geometry_;
    Ray r = ray;
    for (int step = 0; step < 64; ++step) {
        if (step > 0) h = closestHit(r, TraceSet::Special);
        if (!h.hit) return -1;
        const TraceTriangle& tri = g.triangles[h.triangle];
        const TraceMaterial& m = g.materials[tri.material];
        if (m.kind == TraceMaterialKind::Sky) {
            if (stopAtSky && (skyShader < 0 || m.skyShader == skyShader)) {
                out.reachedSky = true;
                out.skyShader = m.skyShader;
                return h.t;
            }
            if (!stopAtSky) {
                out.color = glm::vec3(0);  // a point light's ray leaving the world
                return -1;
            }
            // Another shader's sky: the ray goes on through it.
            glm::vec3 p = r.origin + r.dir * h.t;
            r.tmin = h.t + rayEpsilon(p);
            if (r.tmin >= r.tmax) return -1;
            continue;
        }
        if (m.image) {
            float w = 1 - h.u - h.v;
            glm::vec2 st = tri.st[0] * w + tri.st[1] * h.u + tri.st[2] * h.v;
            const uint8_t* texel = m.image->texelAt(st.x, st.y);
            if (texel) {
                if (m.kind == TraceMaterialKind::LightFilter)
                    out.color *= glm::vec3(texel[0], texel[1], texel[2]) / 255.0f;
                if (m.kind == TraceMaterialKind::AlphaShadow || m.alphaShadow)
                    out.color *= 1.0f - float(texel[3]) / 255.0f;
                if (m.kind == TraceMaterialKind::AlphaTest && alphaPasses(m.alphaTest, float(texel[3]) / 255.0f)) out.color = glm::vec3(0);
            }
        }
        if (out.blocked()) return -1;
        glm::vec3 p = r.origin + r.dir * h.t;
        r.tmin = h.t + rayEpsilon(p);
        if (r.tmin >= r.tmax) return -1;
    }
    return -1;
}

void TraceScene::walkSpecialBatch(std::span<const Ray> rays, std::span<Transmission> out, bool stopAtSky,
                                  int skyShader, std::span<float> tSky) const {
    std::vector<Hit> first(rays.size());
    closestHitBatch(rays, TraceSet::Special, first);
    for (size_t i = 0; i < rays.size(); ++i) tSky[i] = walkSpecialFrom(rays[i], first[i], out[i], stopAtSky, skyShader);
}

Transmission TraceScene::transmission(const Ray& ray) const {
    Transmission t;
    if (occluded(ray)) {
        t.color = glm::vec3(0);
        return t;
    }
    if (hasSpecial()) walkSpecial(ray, t, false, -1);
    return t;
}

Transmission TraceScene::toSky(const Ray& ray, int skyShader) const {
    Transmission t;
    float tSky = hasSpecial() ? walkSpecial(ray, t, true, skyShader) : -1;
    if (tSky < 0) {
        t.color = glm::vec3(0);
        t.reachedSky = false;
        return t;
    }
    Ray r = ray;
    r.tmax = tSky;
    if (occluded(r)) {
        t.color = glm::vec3(0);
        t.reachedSky = false;
    }
    return t;
}

void TraceScene::transmissionBatch(std::span<const Ray> rays, std::span<Transmission> out) const {
    std::vector<uint8_t> occ(rays.size());
    occludedBatch(rays, occ);
    std::vector<Ray> open;
    std::vector<size_t> which;
    for (size_t i = 0; i < rays.size(); ++i) {
        out[i] = Transmission{};
        if (occ[i]) out[i].color = glm::vec3(0);
        else if (hasSpecial()) {
            open.push_back(rays[i]);
            which.push_back(i);
        }
    }
    if (open.empty()) return;
    std::vector<Transmission> t(open.size());
    std::vector<float> unused(open.size());
    walkSpecialBatch(open, t, false, -1, unused);
    for (size_t k = 0; k < which.size(); ++k) out[which[k]] = t[k];
}

void TraceScene::toSkyBatch(std::span<const Ray> rays, int skyShader, std::span<Transmission> out) const {
    // Sky first (the special set is small), then one opaque batch up to it.
    std::vector<float> tSky(rays.size(), -1.0f);
    for (size_t i = 0; i < rays.size(); ++i) out[i] = Transmission{};
    if (hasSpecial()) walkSpecialBatch(rays, out, true, skyShader, tSky);
    std::vector<Ray> clipped;
    std::vector<size_t> which;
    for (size_t i = 0; i < rays.size(); ++i) {
        if (tSky[i] < 0) {
            out[i].color = glm::vec3(0);
            out[i].reachedSky = false;
            continue;
        }
        Ray r = rays[i];
        r.tmax = tSky[i];
        clipped.push_back(r);
        which.push_back(i);
    }
    std::vector<uint8_t> occ(clipped.size());
    occludedBatch(clipped, occ);
    for (size_t k = 0; k < which.size(); ++k)
        if (occ[k]) {
            out[which[k]].color = glm::vec3(0);
            out[which[k]].reachedSky = false;
        }
}

std::unique_ptr<TraceScene> makeNativeScene(std::shared_ptr<const TraceGeometry> g);
std::unique_ptr<TraceScene> makeEmbreeScene(std::shared_ptr<const TraceGeometry> g);

std::unique_ptr<TraceScene> buildTraceScene(std::shared_ptr<const TraceGeometry> geometry, TraceBackendKind kind) {
    if (kind == TraceBackendKind::Embree) {
        if (!embreeAvailable()) throw std::runtime_error("this build has no Embree backend; use -trace native");
        return makeEmbreeScene(std::move(geometry));
    }
    return makeNativeScene(std::move(geometry));
}

}  // namespace q3
