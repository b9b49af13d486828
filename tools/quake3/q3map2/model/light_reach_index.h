// Which lights may reach a box, without a pass over every light.
//
// Each light that lights surfaces (or, for the grid's index, grid points)
// and has a finite envelope reaches no
// further than the cube of half-side `envelope` around its origin; those
// cubes are held in a bounding-volume hierarchy, so a query visits the
// lights near the box (a few dozen on maps with tens of thousands of
// surface lights) instead of all of them. Suns and lights without an
// envelope are listed apart and returned by every query.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "light_sources.h"

namespace q3 {

class LightReachIndex {
public:
    LightReachIndex() = default;
    // Which lights it holds: those with `surfaces`, or with `grid` for the
    // light grid's index.
    enum class Receivers { Surfaces, Grid };
    explicit LightReachIndex(const std::vector<Light>& lights, Receivers receivers = Receivers::Surfaces);

    // Every light held whose reach cube overlaps [mins, maxs],
    // with the unbounded ones, in ascending index order (a superset of the
    // lights whose envelope reaches the box: the caller applies the exact
    // tests).
    void query(const glm::vec3& mins, const glm::vec3& maxs, std::vector<uint32_t>& out) const;

private:
    struct Node {
        glm::vec3 mins{0}, maxs{0};  // the reach cubes of the node's lights
        uint32_t first = 0, count = 0;  // leaves: range in order_
        uint32_t right = 0;             // inner nodes: the second child (the first follows the node)
    };
    uint32_t build(uint32_t first, uint32_t count);

    std::vector<Node> nodes_;
    std::vector<uint32_t> order_;      // held lights, leaf by leaf
    std::vector<glm::vec3> lo_, hi_;   // each held light's cube, by place in order_
    std::vector<uint32_t> unbounded_;  // ascending
};

}  // namespace q3
