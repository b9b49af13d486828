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
    std::vector<glm::vec3> dir;    // brightness-weighted direction sum; empty unless directional
    std::array<std::vector<glm::vec3>, 3> basis;  // RNM basis values; empty unless bumped

    // `directional`: keep the light direction (-deluxe needs it; nothing
    // else does, and it is a third of the store's memory).
    void resize(int w, int h, bool directional, bool bumped = false) {
        width = w;
        height = h;
        const size_t n = size_t(w) * size_t(h);
        light.assign(n, glm::vec3(0));
        dir.assign(directional ? n : 0, glm::vec3(0));
        for (auto& b : basis) b.assign(bumped ? n : 0, glm::vec3(0));
    }
    bool directional() const { return !dir.empty(); }
    bool bumped() const { return !basis[0].empty(); }
};

}  // namespace q3
