// The light grid (lump 15): ambient, directed colour and direction at
// points of a regular grid over the world model, for lighting entities.
#pragma once

#include <array>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "illuminator.h"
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

// An ambient cube: the light a surface facing each axis direction receives,
// in the order +X, -X, +Y, -Y, +Z, -Z (linear, the grid's 0..255 scale).
using AmbientCube = std::array<glm::vec3, 6>;

// The cube's light for a unit normal: sum over axes of n_axis^2 times the
// face on n's side of that axis.
glm::vec3 evaluateCube(const AmbientCube& cube, const glm::vec3& n);

struct GridSample {
    glm::vec3 ambient{0}, directed{0}, dir{0, 0, 1};
    bool valid = false;  // false: in solid, stored as all zeros
    // The cell's ambient cube from the same light: every light's arrival
    // projected on the six faces, the ambient and minimum light on all six,
    // bounced light gathered per face. Solid cells take their lit
    // neighbours' mean (fillSolidCubes); `cubeFilled` says so. Without an
    // illuminator's cube faces (IlluminationSettings::cubeFaces) it holds
    // only the ambient, minimum and bounced light.
    AmbientCube cube{};
    bool cubeFilled = false;
    // With -gridfit cube: the fit's RMS error over its cube's mean
    // (cube_fit.h), and q3map2's split's error measured the same way.
    float fitError = 0, q3map2FitError = 0;
};

// Bounced light at a grid point: the mean over orientations (added to the
// lump's ambient) and per cube face.
struct GridBounceSample {
    glm::vec3 mean{0};
    AmbientCube cube{};
};
using GridBounce = std::function<GridBounceSample(const glm::vec3&)>;

// Solid cells' cubes from their lit neighbours (the six around them, in
// passes, up to `passes` cells away); cells with none stay black.
void fillSolidCubes(const GridLayout& grid, std::vector<GridSample>& samples, int passes = 8);

// What the grid reads of the options and worldspawn: how much of the
// light that is not along a cell's main direction stays directed
// (-griddirectionality, -gridambientdirectionality), and the ambient and
// minimum light (_ambient, _mingridlight).
struct GridSettings {
    float directionality = 1, ambientDirectionality = 0;
    glm::vec3 ambient{0}, minLight{0};
    // -gridfit cube: the lump's values fitted to each cell's cube
    // (cube_fit.h) instead of q3map2's split of the arrivals.
    bool cubeFit = false;
};

// Finished blocks of grid points kept from run to run (-incremental). A
// block's key covers what lit it: `lights`, the lights its points' clusters
// may receive (each cluster's list after a marker with the cluster), with
// `tree` when the light tree's cuts lit it too and `all` when a point in a
// cluster the tree does not know took every light. `take` fills a block kept
// under its key; `keep` stores one just lit (from any worker).
class GridBlockStore {
public:
    virtual ~GridBlockStore() = default;
    virtual uint64_t key(size_t firstPoint, const std::vector<uint32_t>& lights, bool tree, bool all) const = 0;
    virtual bool take(size_t firstPoint, uint64_t key, std::span<GridSample> out) = 0;
    virtual void keep(size_t firstPoint, uint64_t key, std::span<const GridSample> block) = 0;
};

// Float grid values: what the lump encoder (grid_encode.h) and the HDR
// sidecars read. With `store`, blocks whose key it holds are taken from it
// (not with `bounce`, whose light the keys do not cover).
std::vector<GridSample> computeGrid(const GridLayout& grid, const Illuminator& illum, const GridSettings& settings,
                                    ThreadPool& pool, Log& log, const GridBounce& bounce = {},
                                    GridBlockStore* store = nullptr);

}  // namespace q3
