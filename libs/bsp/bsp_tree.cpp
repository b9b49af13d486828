#include "bsp/bsp_tree.h"

#include <algorithm>
#include <cstring>

namespace q3 {

namespace {

struct PackedPlane {
    float nx, ny, nz, dist;
};

// A plane of the lump, or all zero for a bad index.
PackedPlane planeOf(const Bsp& bsp, int planeNum) {
    PackedPlane out{0, 0, 0, 0};
    if (planeNum >= 0 && size_t(planeNum) < bsp.planes.size()) {
        const BspPlane& pl = bsp.planes[size_t(planeNum)];
        out.nx = pl.normal.x;
        out.ny = pl.normal.y;
        out.nz = pl.normal.z;
        out.dist = pl.dist;
    }
    return out;
}

}  // namespace

BspTree::BspTree(const Bsp& bsp) : bsp_(bsp) {
    if (bsp.visibility.size() > 8) {
        std::memcpy(&numClusters_, bsp.visibility.data(), 4);
        std::memcpy(&bytesPerCluster_, bsp.visibility.data() + 4, 4);
        visibility_ = bsp.visibility.data() + 8;
    }
    nodes_.reserve(bsp.nodes.size());
    for (const BspNode& n : bsp.nodes) {
        PackedPlane pl = planeOf(bsp, n.planeNum);
        nodes_.push_back({pl.nx, pl.ny, pl.nz, pl.dist, {n.children[0], n.children[1]}});
    }
    leafBrushStart_.assign(bsp.leafs.size() + 1, 0);
}

void BspTree::setOpaqueBrushes(const std::vector<bool>& opaque) {
    brushStart_.assign(1, 0);
    planes_.clear();
    for (size_t b = 0; b < bsp_.brushes.size(); ++b) {
        const BspBrush& br = bsp_.brushes[b];
        if (b < opaque.size() && opaque[b])
            for (int s = 0; s < br.numSides; ++s) {
                size_t side = size_t(br.firstSide + s);
                PackedPlane pl = side < bsp_.brushSides.size() ? planeOf(bsp_, bsp_.brushSides[side].planeNum)
                                                               : PackedPlane{0, 0, 0, 0};
                planes_.push_back({pl.nx, pl.ny, pl.nz, pl.dist});
            }
        brushStart_.push_back(uint32_t(planes_.size()));
    }
    leafBrushes_.clear();
    leafBrushStart_.assign(bsp_.leafs.size() + 1, 0);
    for (size_t l = 0; l < bsp_.leafs.size(); ++l) {
        const BspLeaf& leaf = bsp_.leafs[l];
        for (int i = 0; i < leaf.numLeafBrushes; ++i) {
            int b = bsp_.leafBrushes[size_t(leaf.firstLeafBrush + i)];
            // Only opaque brushes with sides can contain a point.
            if (b < 0 || size_t(b) >= opaque.size() || !opaque[size_t(b)] || brushStart_[size_t(b) + 1] == brushStart_[size_t(b)])
                continue;
            leafBrushes_.push_back(uint32_t(b));
        }
        leafBrushStart_[l + 1] = uint32_t(leafBrushes_.size());
    }
}

int BspTree::leafForPoint(const float p[3]) const {
    if (nodes_.empty()) return bsp_.leafs.empty() ? -1 : 0;
    int node = 0;
    // Points exactly on a plane go to the front, as the engine does; the
    // iteration bound protects against cyclic trees in damaged files.
    for (size_t guard = 0; node >= 0 && guard < nodes_.size() + 1; ++guard) {
        const Node& n = nodes_[size_t(node)];
        float d = n.nx * p[0] + n.ny * p[1] + n.nz * p[2] - n.dist;
        node = d >= 0 ? n.children[0] : n.children[1];
    }
    if (node >= 0) return -1;
    return -node - 1;
}

int BspTree::openLeafForPoint(const float p[3]) const {
    if (nodes_.empty()) return bsp_.leafs.empty() ? -1 : 0;
    constexpr float kOnPlane = 0.1f;
    // The back sides still to try, as a stack (a point near more planes
    // than it holds tries only the nearest ones); `budget` bounds the walk
    // in damaged files whose nodes form cycles.
    size_t budget = 4 * nodes_.size() + 4;
    int pending[64];
    size_t pendingCount = 0;
    int node = 0;
    for (;;) {
        while (node >= 0 && budget-- > 0) {
            const Node& n = nodes_[size_t(node)];
            const float d = n.nx * p[0] + n.ny * p[1] + n.nz * p[2] - n.dist;
            if (d > kOnPlane) {
                node = n.children[0];
            } else if (d < -kOnPlane) {
                node = n.children[1];
            } else {
                if (pendingCount < 64) pending[pendingCount++] = n.children[1];
                node = n.children[0];
            }
        }
        if (node >= 0) return -1;
        const int leaf = -node - 1;
        if (size_t(leaf) >= bsp_.leafs.size()) return -1;
        if (bsp_.leafs[size_t(leaf)].cluster != -1 || pendingCount == 0) return leaf;
        node = pending[--pendingCount];
    }
}

int BspTree::clusterForPoint(const float p[3], float epsilon) const {
    int leaf = openLeafForPoint(p);
    if (leaf < 0) return -1;
    const BspLeaf& l = bsp_.leafs[size_t(leaf)];
    if (l.cluster < 0) return -1;
    for (uint32_t i = leafBrushStart_[size_t(leaf)]; i < leafBrushStart_[size_t(leaf) + 1]; ++i) {
        const uint32_t b = leafBrushes_[i];
        bool inside = true;
        for (uint32_t k = brushStart_[b]; k < brushStart_[b + 1] && inside; ++k) {
            const Plane& pl = planes_[k];
            if (pl.nx * p[0] + pl.ny * p[1] + pl.nz * p[2] - pl.dist > epsilon) inside = false;
        }
        if (inside) return -1;
    }
    return l.cluster;
}

std::vector<std::vector<int>> surfaceClusters(const Bsp& bsp) {
    std::vector<std::vector<int>> out(bsp.surfaces.size());
    for (const BspLeaf& l : bsp.leafs) {
        if (l.cluster < 0) continue;
        for (int k = 0; k < l.numLeafSurfaces; ++k) {
            const size_t at = size_t(l.firstLeafSurface) + size_t(k);
            if (l.firstLeafSurface < 0 || at >= bsp.leafSurfaces.size()) break;
            const int32_t si = bsp.leafSurfaces[at];
            if (si < 0 || size_t(si) >= out.size()) continue;
            std::vector<int>& list = out[size_t(si)];
            if (std::find(list.begin(), list.end(), l.cluster) == list.end()) list.push_back(l.cluster);
        }
    }
    return out;
}

int BspTree::seenFrom(int cluster, const std::vector<int>& among) const {
    if (cluster < 0 || among.empty()) return cluster;
    for (int c : among)
        if (c == cluster || clusterVisible(cluster, c)) return cluster;
    return -1;
}

const uint8_t* BspTree::visibilityRow(int a) const {
    if (numClusters_ <= 0 || a < 0 || a >= numClusters_) return nullptr;
    return visibility_ + size_t(a) * size_t(bytesPerCluster_);
}


}  // namespace q3
