// From a world point to the luxel that lights it: for passes that start from
// positions (radiosity gathering, probes in tests, tools) rather than from
// lightmaps. Indexes the surface point of every mapped luxel (its sample
// point moved back onto the surface) in a hash grid.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "raw_lightmap.h"

namespace q3 {

struct LuxelRef {
    uint32_t raw = 0;     // index into the layout's raw lightmaps
    uint32_t luxel = 0;   // index into that raw lightmap's luxels
    float distance = 0;   // from the query point to the luxel's surface point
};

class LuxelLocator {
public:
    explicit LuxelLocator(const LightmapLayout& layout, float cellSize = 32.0f);

    // The nearest mapped luxel to `point` within `maxDistance` whose surface
    // normal is within about 25 degrees of `normal` (dot at least 0.9); ties
    // go to the lowest raw lightmap, then luxel, index.
    std::optional<LuxelRef> find(const glm::vec3& point, const glm::vec3& normal, float maxDistance = 256.0f) const;

private:
    struct Entry {
        glm::vec3 point, normal;
        uint32_t raw, luxel;
    };
    uint64_t key(int x, int y, int z) const;
    float cell_;
    std::vector<Entry> entries_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

}  // namespace q3
