#include "bsp/bsp_tree.h"

#include <cstring>

namespace q3 {

BspTree::BspTree(const Bsp& bsp) : bsp_(bsp) {
    if (bsp.visibility.size() > 8) {
        std::memcpy(&numClusters_, bsp.visibility.data(), 4);
        std::memcpy(&bytesPerCluster_, bsp.visibility.data() + 4, 4);
    }
}

int BspTree::leafForPoint(const float p[3]) const {
    if (bsp_.nodes.empty()) return bsp_.leafs.empty() ? -1 : 0;
    int node = 0;
    // Points exactly on a plane go to the front, as the engine does; the
    // iteration bound protects against cyclic trees in damaged files.
    for (size_t guard = 0; node >= 0 && guard < bsp_.nodes.size() + 1; ++guard) {
        const BspNode& n = bsp_.nodes[size_t(node)];
        const BspPlane& pl = bsp_.planes[size_t(n.planeNum)];
        float d = pl.normal.x * p[0] + pl.normal.y * p[1] + pl.normal.z * p[2] - pl.dist;
        node = d >= 0 ? n.children[0] : n.children[1];
    }
    if (node >= 0) return -1;
    return -node - 1;
}

int BspTree::clusterForPoint(const float p[3], float epsilon) const {
    int leaf = leafForPoint(p);
    if (leaf < 0) return -1;
    const BspLeaf& l = bsp_.leafs[size_t(leaf)];
    if (l.cluster < 0) return -1;
    if (!opaque_.empty()) {
        for (int i = 0; i < l.numLeafBrushes; ++i) {
            int b = bsp_.leafBrushes[size_t(l.firstLeafBrush + i)];
            if (size_t(b) >= opaque_.size() || !opaque_[size_t(b)]) continue;
            const BspBrush& br = bsp_.brushes[size_t(b)];
            bool inside = br.numSides > 0;
            for (int s = 0; s < br.numSides && inside; ++s) {
                const BspPlane& pl = bsp_.planes[size_t(bsp_.brushSides[size_t(br.firstSide + s)].planeNum)];
                if (pl.normal.x * p[0] + pl.normal.y * p[1] + pl.normal.z * p[2] - pl.dist > epsilon) inside = false;
            }
            if (inside) return -1;
        }
    }
    return l.cluster;
}

bool BspTree::clusterVisible(int a, int b) const {
    if (a < 0 || b < 0) return false;
    if (a == b || numClusters_ <= 0) return true;
    if (a >= numClusters_ || b >= numClusters_) return true;
    const uint8_t* row = bsp_.visibility.data() + 8 + size_t(a) * size_t(bytesPerCluster_);
    return (row[b >> 3] & (1 << (b & 7))) != 0;
}

}  // namespace q3
