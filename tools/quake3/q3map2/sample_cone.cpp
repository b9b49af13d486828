#include "sample_cone.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace q3 {

std::vector<glm::vec3> coneDirections(int azimuths, int elevations, float coneDegrees) {
    std::vector<glm::vec3> v;
    const float pi = 3.14159265358979323846f;
    float angleStep = 2 * pi / float(azimuths), elevationStep = coneDegrees * pi / 180.0f / float(elevations);
    for (int i = 0; i < azimuths; ++i)
        for (int j = 0; j < elevations; ++j) {
            float a = float(i) * angleStep, e = elevationStep * (0.5f + float(j));
            v.push_back({std::sin(e) * std::cos(a), std::sin(e) * std::sin(a), std::cos(e)});
        }
    return v;
}

std::span<const Hit> SampleCone::trace(const TraceScene& scene, const SurfaceSample& s, std::span<const glm::vec3> local,
                                       bool withNormal, float length) {
    const glm::vec3 n = s.normal;
    glm::vec3 rt, up;
    tangentFrame(n, rt, up);
    rays_.assign(local.size() + (withNormal ? 1 : 0), Ray{});
    for (size_t k = 0; k < local.size(); ++k) rays_[k].dir = glm::normalize(rt * local[k].x + up * local[k].y + n * local[k].z);
    if (withNormal) rays_.back().dir = n;
    for (Ray& r : rays_) {
        r.origin = s.origin;
        r.tmax = length;
    }
    hits_.resize(rays_.size());
    scene.closestHitBatch(rays_, TraceSet::Opaque, hits_);
    return hits_;
}

}  // namespace q3
