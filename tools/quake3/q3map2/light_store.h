// The float store: linear HDR light per luxel (on q3map2's 0..255 scale,
// unclamped), the weighted light direction for deluxe maps, and room for
// three radiosity-normal-mapping basis values per bumped luxel.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

struct LuxelStore {
    int width = 0, height = 0;
    std::vector<glm::vec3> light;  // flat (non-directional) value
    std::vector<glm::vec3> dir;    // brightness-weighted direction sum
    std::array<std::vector<glm::vec3>, 3> basis;  // RNM basis values; empty unless bumped

    void resize(int w, int h, bool bumped = false) {
        width = w;
        height = h;
        light.assign(size_t(w) * size_t(h), glm::vec3(0));
        dir.assign(size_t(w) * size_t(h), glm::vec3(0));
        for (auto& b : basis) b.assign(bumped ? size_t(w) * size_t(h) : 0, glm::vec3(0));
    }
    bool bumped() const { return !basis[0].empty(); }
};

}  // namespace q3
