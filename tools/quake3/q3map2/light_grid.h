// The light grid (lump 15): ambient, directed colour and direction at
// points of a regular grid over the world model, for lighting entities.
#pragma once

#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "color_convert.h"
#include "light_ydnar.h"
#include "threads/thread_pool.h"

namespace q3 {

struct GridLayout {
    glm::vec3 size{64, 64, 128};
    glm::vec3 mins{0};
    int bounds[3] = {0, 0, 0};
    bool sizeChanged = false;  // grew to stay under the point limit
    size_t points() const { return size_t(bounds[0]) * size_t(bounds[1]) * size_t(bounds[2]); }
};

inline constexpr size_t kMaxGridPoints = 1048576;

// Cell size from worldspawn "gridsize" (default 64 64 128, at least 8),
// bounds from the world model, growing the size by 16 units an axis in turn
// until the grid has at most kMaxGridPoints points.
GridLayout layoutGrid(const Bsp& bsp, const glm::vec3& requestedSize);

struct GridSample {
    glm::vec3 ambient{0}, directed{0}, dir{0, 0, 1};
    bool valid = false;  // false: in solid, stored as all zeros
};

// Bounced light at a grid point, added to its ambient (empty: none).
using GridBounce = std::function<glm::vec3(const glm::vec3&)>;

// Float grid values (for HDR sidecars) and the encoded lump.
std::vector<GridSample> computeGrid(const GridLayout& grid, const Illuminator& illum, const BspTree& tree,
                                    const glm::vec3& ambient, const glm::vec3& minGridLight, const LightOptions& opt,
                                    ThreadPool& pool, Log& log, const GridBounce& bounce = {});
std::vector<uint8_t> encodeGrid(const std::vector<GridSample>& samples, const LightOptions& opt, const ColorConversion& cc);

// The two direction bytes of a grid point (the engine's lat/long encoding).
void normalToLatLong(const glm::vec3& n, uint8_t out[2]);

}  // namespace q3
