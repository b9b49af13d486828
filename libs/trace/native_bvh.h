// The project's own BVH: a binned-SAH binary build collapsed into a 4-wide
// tree, so one SSE test covers four child boxes and one covers a leaf's four
// triangles (Moller-Trumbore). Iterative traversal, near-child-first for
// closest-hit queries, early exit for any-hit ones. The fallback where Embree
// is absent, and the yardstick for the Embree path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "trace/trace_types.h"

namespace q3 {

class NativeBvh {
public:
    // Builds over triangles[ids[i]].
    NativeBvh(const TraceGeometry& g, std::span<const uint32_t> ids);

    bool occluded(const Ray& ray, const TraceGeometry& g) const;
    Hit closestHit(const Ray& ray, const TraceGeometry& g) const;

    size_t nodeCount() const { return nodes_.size(); }
    size_t leafCount() const { return leaves_.size(); }
    size_t memoryBytes() const;

    struct alignas(16) Node4 {
        float bmin[3][4];  // per axis, per child
        float bmax[3][4];
        int32_t child[4];  // >= 0 node; < 0 leaf -(1 + index); kEmpty for an unused slot
    };
    struct alignas(16) Leaf4 {
        float v0[3][4], e1[3][4], e2[3][4];  // per axis, per triangle
        uint32_t id[4];                      // UINT32_MAX for padding
    };
    static constexpr int32_t kEmpty = INT32_MIN;

private:
    template <bool AnyHit>
    bool traverse(const Ray& ray, const TraceGeometry& g, Hit* hit) const;

    std::vector<Node4> nodes_;
    std::vector<Leaf4> leaves_;
    int32_t root_ = kEmpty;
};

}  // namespace q3
