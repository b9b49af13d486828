// Reproducible ray sets over a scene's geometry, shared by the trace
// benchmark and the backend agreement test.
#pragma once

#include <cstdint>
#include <vector>

#include "trace/trace_types.h"

namespace q3 {

struct SurfacePoint {
    glm::vec3 p, n;
};

// Area-weighted random points on opaque triangles, `offset` units along
// the triangle normal.
std::vector<SurfacePoint> sampleSurfacePoints(const TraceGeometry& g, size_t count, uint32_t seed, float offset = 1.0f);

// Luxel-to-light rays: points sorted into 256-unit cells (neighbouring luxels
// together), each run of 4096 aimed at one of 64 light positions.
std::vector<Ray> coherentShadowRays(const TraceGeometry& g, size_t count, uint32_t seed);
// Cosine-distributed hemisphere rays from surface points, `length` long.
std::vector<Ray> incoherentRays(const TraceGeometry& g, size_t count, uint32_t seed, float length = 4096);

// A cosine-weighted direction about unit normal n, from two uniforms in [0,1).
glm::vec3 cosineHemisphere(const glm::vec3& n, float u1, float u2);

}  // namespace q3
