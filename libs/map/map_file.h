// The Quake 3 .map source format as NetRadiant saves it: entities with
// "key" "value" pairs, classic brushes (three points per plane and a
// shift/rotate/scale texture projection) and patchDef2 bezier patches.
#pragma once

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

struct MapBrushSide {
    std::array<glm::dvec3, 3> points{};  // plane through them; normal by the Quake rule
    std::string shader;                   // "textures/" + the name in the file
    double shift[2] = {0, 0};
    double rotate = 0;
    double scale[2] = {0.5, 0.5};
    int contents = 0, flags = 0, value = 0;  // the optional trailing three integers
};

struct MapBrush {
    std::vector<MapBrushSide> sides;
    int line = 0;  // where it starts, for messages
};

struct MapPatchPoint {
    glm::dvec3 xyz{0};
    double st[2] = {0, 0};
};

struct MapPatch {
    std::string shader;
    int width = 0, height = 0;          // control points per row, rows
    std::vector<MapPatchPoint> points;  // row-major: points[row * width + column]
    int line = 0;
};

struct MapEntity {
    std::vector<std::pair<std::string, std::string>> keys;
    std::vector<MapBrush> brushes;
    std::vector<MapPatch> patches;
    int line = 0;

    // Empty when absent; the first of a repeated key wins.
    std::string value(const std::string& key) const;
    bool has(const std::string& key) const;
    std::string classname() const { return value("classname"); }
};

struct MapFile {
    std::vector<MapEntity> entities;  // worldspawn first
};

// Thrown for text that is not a .map this parser understands; the message
// names the file and line.
struct MapError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// `source` names the text in messages.
MapFile parseMap(const std::string& text, const std::string& source);
MapFile readMapFile(const std::filesystem::path& path);

// The plane of a brush side: the normal is (p0 - p1) x (p2 - p1) normalised
// (points clockwise seen from outside the brush), dist = normal . p0.
// Returns false for collinear points.
bool sidePlane(const MapBrushSide& side, glm::dvec3& normal, double& dist);

}  // namespace q3
