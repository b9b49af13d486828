// Ray cones about a sample's normal (dirt, floodlight): the directions, and
// tracing one sample's cone as a single batch.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "surface_samples.h"
#include "trace/trace_scene.h"

namespace q3 {

// Reusable buffers for tracing cones, one per worker.
class SampleCone {
public:
    // Closest opaque hits of rays from the sample's origin, `length` long,
    // along each tangent-space direction of `local` (z along the normal),
    // followed by one along the normal itself when `withNormal`.
    std::span<const Hit> trace(const TraceScene& scene, const SurfaceSample& s, std::span<const glm::vec3> local,
                               bool withNormal, float length);
    // The rays of the last trace.
    std::span<const Ray> rays() const { return rays_; }

private:
    std::vector<Ray> rays_;
    std::vector<Hit> hits_;
};

}  // namespace q3
