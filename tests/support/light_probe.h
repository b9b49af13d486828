// Reading light back at world points after an in-process light run, the
// way light compilers test themselves: find the luxel of the surface at a
// point, and return its value with the sample point it was computed at.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "light.h"
#include "light_grid.h"

namespace q3test {

struct LuxelProbe {
    glm::vec3 value;   // HDR float, 0..255 scale
    glm::vec3 origin;  // the luxel's sample point
    glm::vec3 normal;
    size_t raw = 0, index = 0;
};

// The luxel nearest to `point` on a lightmapped surface facing `normal`.
std::optional<LuxelProbe> probeLuxel(const q3::LightRun& run, const q3::Bsp& bsp, const glm::vec3& point,
                                     const glm::vec3& normal);

// Loads <bsp> with the VFS rooted at its base directory, lights it with the
// given options (q3map2 syntax, e.g. "-fast -super 2") and returns the run.
struct LitMap {
    q3::LightInputs inputs;
    q3::LightRun run;
};
// `gameArgs`: "-fs_basepath DIR", "-fs_game NAME" and "-shaderorder ORDER" pairs (sampleMapGameArgs)
// that replace the base path with their own.
LitMap lightMap(const std::filesystem::path& bsp, const std::string& options, unsigned threads = 2,
                const std::filesystem::path& basePath = {}, const std::vector<std::string>& gameArgs = {});

// The light arriving at grid points of a run under test against a reference
// run of the same map (the sum of each cube's six faces' luminance): the
// mean difference (sum |test - ref| / sum ref) and the largest relative one
// over cells whose reference light is at least 1, with that cell count.
// Both runs must have the same lit cells (false otherwise).
struct GridLightError {
    double mean = 0, largest = 0;
    size_t cells = 0;
};
bool gridLightError(const std::vector<q3::GridSample>& ref, const std::vector<q3::GridSample>& test,
                    GridLightError& out);
// The same over the luxels of two runs with the same lightmap layout (each
// raw lightmap's final light, luminance on the 0..255 scale); `cells`
// counts the luxels of at least 1.
bool luxelLightError(const q3::LightRun& ref, const q3::LightRun& test, GridLightError& out);

}  // namespace q3test
