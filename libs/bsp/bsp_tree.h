// Point queries against a BSP's tree: which leaf and cluster a point is in,
// whether two clusters see each other (PVS), and whether a point lies in
// an opaque brush.
#pragma once

#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

// Each surface's clusters: those of the leaves that list it, in leaf order,
// without repeats.
std::vector<std::vector<int>> surfaceClusters(const Bsp& bsp);

class BspTree {
public:
    explicit BspTree(const Bsp& bsp);

    int leafForPoint(const float p[3]) const;
    // The leaf q3map2's light stage puts a point in: within 0.1 unit of a
    // node's plane the front side's leaf if it lies in a cluster, else the
    // back side's, so a point on a wall's face counts as in the room.
    int openLeafForPoint(const float p[3]) const;
    // -1 when the point is outside the world (its openLeafForPoint is a
    // solid leaf) or inside an opaque brush of that leaf (within `epsilon`
    // of its faces counts as inside).
    int clusterForPoint(const float p[3], float epsilon = 0.125f) const;
    bool clusterVisible(int a, int b) const {
        if (a < 0 || b < 0) return false;
        if (a == b || numClusters_ <= 0) return true;
        if (a >= numClusters_ || b >= numClusters_) return true;
        const uint8_t* row = visibility_ + size_t(a) * size_t(bytesPerCluster_);
        return (row[b >> 3] & (1 << (b & 7))) != 0;
    }
    // Cluster a's row of the PVS (bit b set: b is visible), or nullptr when
    // a sees everything (no vis data, or a cluster past the table).
    const uint8_t* visibilityRow(int a) const;
    int clusterCount() const { return numClusters_; }

    // Marks which brushes block light (solid contents, no translucent side).
    void setOpaqueBrushes(const std::vector<bool>& opaque);

    // `cluster` when it is one of `among` or sees one of them (or `among` is
    // empty), else -1: q3map2 takes a sample point only where the surface
    // it lights could be seen from.
    int seenFrom(int cluster, const std::vector<int>& among) const;

private:
    // The tree and the opaque brushes packed for point queries (the same
    // planes and arithmetic as the lumps, without the index hops).
    struct Node {
        float nx, ny, nz, dist;
        int32_t children[2];
    };
    struct Plane {
        float nx, ny, nz, dist;
    };
    const Bsp& bsp_;
    std::vector<Node> nodes_;
    // Per leaf, its opaque brushes: leafBrushStart_[leaf] .. [leaf + 1] in
    // leafBrushes_, each an index into brushStart_ (planes brushStart_[b] ..
    // brushStart_[b + 1] of planes_).
    std::vector<uint32_t> leafBrushStart_, leafBrushes_, brushStart_;
    std::vector<Plane> planes_;
    int numClusters_ = 0, bytesPerCluster_ = 0;
    const uint8_t* visibility_ = nullptr;  // the first cluster's row of the PVS
};

}  // namespace q3
