// The BSP tree of the world: space is cut by the planes of structural
// opaque brushes until every leaf is either inside a brush (opaque, no
// cluster) or empty. Brushes and surfaces are then filtered into the leafs
// they touch.
#pragma once

#include <vector>

#include "bsp_build.h"

namespace q3 {

struct TreeLeaf {
    bool opaque = false;
    glm::dvec3 mins{0}, maxs{0};
    std::vector<int> brushes;   // BuildMap::brushes indexes, ascending
    std::vector<int> surfaces;  // BuildMap::surfaces indexes, ascending
};

struct TreeNode {
    int planeNum = 0;
    int children[2] = {0, 0};  // >= 0 node, < 0 -(leaf + 1); [0] front, [1] back
    glm::dvec3 mins{0}, maxs{0};
};

struct BuiltTree {
    std::vector<TreeNode> nodes;  // node 0 is the root
    std::vector<TreeLeaf> leafs;
    size_t emptyLeafs = 0, opaqueLeafs = 0;
    int depth = 0;
};

// `bounds` encloses everything in the world.
BuiltTree buildTree(BuildMap& bm, const glm::dvec3& mins, const glm::dvec3& maxs);

}  // namespace q3
