// A hierarchy of area lights for many-light shading (lightcuts-style).
//
// Every area light that lights grid points with its form factor is a leaf;
// each inner node stands for all the lights below it with one of them as its
// representative. A node carries what is needed to bound, without tracing,
// the light all its lights can give a point: the box holding their windings,
// the cone holding their normals, the sums of their intensities, the largest
// single intensity (for the falloff cut-off) and the union of their reach
// (envelope and PVS bounds). Lights are stored in tree order, so a node's
// lights are one contiguous range; a caller marks the lights a point may see
// and counts them over a range in constant time.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "light_sources.h"

namespace q3 {

struct LightTreeNode {
    glm::vec3 mins{0}, maxs{0};  // every winding of the node's lights
    glm::vec3 axis{0, 0, 1};     // normal cone: axis, cosine and sine of its half-angle
    float cosHalf = 1, sinHalf = 0;
    bool twoSided = false;       // some light emits from both faces
    bool allFast = true;         // every light drops contributions under its tolerance
    // Sum over lights of add * area * colour: a point's light from the node
    // is this times the representative's form factor over its own area.
    glm::vec3 intensity{0};
    float intensityGray = 0;     // its luminance
    float addGray = 0;           // sum of add * luminance(colour) (a form factor never passes 1)
    float maxFastRatio = 0;      // largest add * area / (pi * tolerance) over the lights
    float envelope = 0;          // largest envelope
    glm::vec3 pvsMins{0}, pvsMaxs{0};
    uint32_t first = 0, count = 0;  // range in LightTree::order()
    uint32_t child[2] = {0, 0};     // inner nodes only
    uint32_t rep = 0;               // index into the light list
    bool leaf() const { return count == 1; }
};

class LightTree {
public:
    // Which lights the tree holds: area lights that light the grid with
    // their form factor (not -faster). Everything else stays exhaustive.
    static bool holds(const Light& l, bool faster) {
        return l.type == LightType::Area && !faster && l.grid && l.area > 0 && !l.winding.empty();
    }

    LightTree() = default;
    LightTree(const std::vector<Light>& lights, bool faster);

    bool empty() const { return nodes_.empty(); }
    const LightTreeNode& node(uint32_t i) const { return nodes_[i]; }
    uint32_t root() const { return 0; }
    size_t size() const { return nodes_.size(); }
    // Light indices in tree order, and each light's place in it (~0u: not held).
    const std::vector<uint32_t>& order() const { return order_; }
    const std::vector<uint32_t>& position() const { return position_; }

    // Upper bound of the luminance any of the node's lights gives a point in
    // space at p (a differential area facing the light, pushed up to 16 units
    // off the emitter's plane as the light model does), before shadows.
    // `exactZero` is set when no light of the node can give p anything under
    // the light model's own rules (behind one-sided emitters, beyond every
    // envelope or PVS box, or every light under its falloff cut-off).
    float pointBound(const LightTreeNode& n, const glm::vec3& p, bool& exactZero) const;
    // The same for a surface sample at p with `normal` (one-sided unless
    // `twoSided`): no PVS box (surfaces take the light's cluster), the
    // centres behind the surface give nothing, and the receiver's cosine
    // bounds the form factor further.
    float surfaceBound(const LightTreeNode& n, const glm::vec3& p, const glm::vec3& normal, bool twoSided,
                       bool& exactZero) const;

private:
    float emitterBound(const LightTreeNode& n, const glm::vec3& p, bool& exactZero) const;
    std::vector<LightTreeNode> nodes_;
    std::vector<uint32_t> order_, position_;
};

}  // namespace q3
