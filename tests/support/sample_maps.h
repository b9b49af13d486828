// The sample maps of maps/: a game directory to compile them in, and their
// named luxel checks (maps/<name>.points).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace q3test {

std::filesystem::path sampleMapsDir();
std::vector<std::string> sampleMapNames();  // stems of maps/*.map, sorted

// Copies maps/scripts, textures, models and every .map into
// <root>/baseq3/{scripts,...,maps}; returns <root>/baseq3/maps.
std::filesystem::path makeSampleGame(const std::filesystem::path& root);

// One line of a .points file:
//   name  x y z  nx ny nz  set  tolerance  kind [arguments]
// set: "all" or an option set name. Kinds (values on the 0..255 luxel
// scale, mean of the three channels):
//   point I lx ly lz        q3map2 point light I at (lx ly lz): I*7500*cos/d^2
//                           at the luxel's own sample point (relative tolerance)
//   scaled F I lx ly lz     the same times F (a filter in the way)
//   sun I yaw elevation     a sun: I * (normal . direction to the sun)
//   zero                    at most `tolerance` (absolute)
//   baseline V              V, a reviewed value (relative tolerance)
//   above V                 at least V
struct PointCheck {
    std::string name;
    glm::vec3 point{0}, normal{0};
    std::string set;
    float tolerance = 0;
    std::string kind;
    std::vector<float> args;
    int line = 0;
};

std::vector<PointCheck> readPointChecks(const std::filesystem::path& file);

// The line "camera x y z yaw pitch [options]" of a .points file: where the
// picture check's preview looks from, and any further -preview options.
struct PreviewView {
    float camera[5] = {0, 0, 0, 0, 0};
    std::vector<std::string> options;
};
std::optional<PreviewView> readPreviewView(const std::filesystem::path& file);

// The line "game openarena" of a .points file: the map uses OpenArena's
// files (an md3 in its pk3s). Returns the common options that find them
// beside the sample game at `gameRoot` (empty for a map that needs none).
std::vector<std::string> sampleMapGameArgs(const std::string& name, const std::filesystem::path& gameRoot);

// The value a check expects for a luxel sampled at `origin` facing `normal`.
float expectedValue(const PointCheck& c, const glm::vec3& origin, const glm::vec3& normal);

}  // namespace q3test
