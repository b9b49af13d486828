#include "sample_cone.h"

#include "tangent_frames.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace q3 {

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
