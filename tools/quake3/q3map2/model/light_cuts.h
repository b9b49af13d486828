// Light cuts for points in space (light grid cells) and surface samples
// (luxels, vertexes): instead of tracing every area light, a point takes a cut through the light tree
// (light_tree.h), each node of the cut lit by its representative light
// with one shadow ray and scaled to the node's whole intensity. A node is
// split while the bound of what its lights can give the point is more than
// a fraction (-lighttreeerror) of the point's whole light: first against the
// light before shadows, with no rays, then against the shadowed light, node
// rays traced in batches. A point may start from its neighbour's cut. Leaves
// are lit exactly as the light model lights them, so an error bound of 0
// gives the exhaustive answer.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "light_tree.h"
#include "trace/trace_types.h"

namespace q3 {

// The tree's lights a PVS cluster can see, marked in tree order with
// running counts, so a node's range is tested in one step.
struct CutCandidates {
    int cluster = -1;
    std::vector<uint32_t> prefix;  // prefix[k]: visible lights among the first k of the tree's order
    bool any(const LightTreeNode& n) const { return prefix[n.first + n.count] > prefix[n.first]; }
    bool has(uint32_t position) const { return prefix[position + 1] > prefix[position]; }
};

// One node of a cut: its bound, the representative's form factor and
// shadow ray, the estimate before shadows and, once traced, what the ray
// let through.
struct CutEntry {
    uint32_t node = 0;
    float bound = 0;         // inner nodes only
    float factor = 0;        // the representative's form factor (0: it gives nothing here)
    glm::vec3 color{0};      // the node's light before shadows
    glm::vec3 dir{0, 0, 1};  // unit vector towards the representative
    float cosine = 1;        // the receiver cosine `color` holds (surfaces; RNM divides it out)
    Ray ray;                 // the shadow ray
    glm::vec3 trans{1};      // what the shadow ray let through, once traced
    bool traced = false;
    bool leaf = false;       // a single light (or a split node that gave nothing): never split
    bool gives() const { return factor > 0 && (trans.x > 0 || trans.y > 0 || trans.z > 0); }
};

struct CutScratch {
    std::vector<CutEntry> entries, next;
    std::vector<uint32_t> heap;
    std::vector<Ray> rays;
    std::vector<Transmission> trans;
    std::vector<uint8_t> occluded;
    std::vector<uint32_t> which;
    std::vector<uint32_t> fresh;
    // The nodes the last cut ended with (all of the tree's lights), where
    // the next point's may start.
    std::vector<uint32_t> frontier, start;
};

}  // namespace q3
