// The project's own BVH: binned SAH build, 32-byte nodes, Moller-Trumbore
// triangle test, iterative traversal with near-child-first ordering and an
// early exit for any-hit queries. The fallback where Embree is absent, and
// the yardstick for the Embree path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "trace/trace_types.h"

namespace q3 {

class NativeBvh {
public:
    // Builds over triangles[ids[i]].
    NativeBvh(const TraceGeometry& g, std::span<const uint32_t> ids);

    bool occluded(const Ray& ray, const TraceGeometry& g) const;
    Hit closestHit(const Ray& ray, const TraceGeometry& g) const;

    size_t nodeCount() const { return nodes_.size(); }
    size_t memoryBytes() const;
    int depth() const { return depth_; }

private:
    struct Node {
        float bmin[3];
        uint32_t leftOrFirst;  // interior: left child (right = left + 1); leaf: first triangle
        float bmax[3];
        uint32_t count;        // 0 for interior nodes
    };
    struct Tri {
        glm::vec3 v0, e1, e2;
        uint32_t id;  // index into TraceGeometry::triangles
    };
    template <bool AnyHit>
    bool traverse(const Ray& ray, const TraceGeometry& g, Hit* hit) const;

    std::vector<Node> nodes_;
    std::vector<Tri> tris_;
    int depth_ = 0;
};

}  // namespace q3
