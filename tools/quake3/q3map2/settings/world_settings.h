// The worldspawn keys the stages read, read in one place through their
// declarations (map_keys.h): ambient and minimum light, the light grid's
// cell size, floodlight, the default lightmap sample size and scale, and
// the switches for shader suns and kept light entities.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/entities.h"

namespace q3 {

struct WorldSettings {
    glm::vec3 ambient{0};      // _ambient (or ambient) times _color
    glm::vec3 minLight{0};     // _minlight times _color
    glm::vec3 minVertex{0};    // _minvertexlight, else _minlight
    glm::vec3 minGrid{0};      // _mingridlight, else _minlight
    glm::vec3 gridSize{64, 64, 128};  // gridsize
    // _floodlight "r g b distance intensity" as given (empty when absent).
    std::optional<std::vector<double>> floodlight;
    double sampleSize = 0;     // _lightmapsamplesize / _samplesize / _ss; 0 when absent
    double lightmapScale = 0;  // _lightmapscale / _ls; 0 when absent
    bool noShaderSun = false;  // _noshadersun: the shaders' suns are left out
    bool keepLights = false;   // _keepLights: the BSP kept its light entities

    bool operator==(const WorldSettings&) const = default;
};

// `entities` worldspawn first (an empty list gives the defaults).
// With `srgbColors` (-sRGBcolor) a _color that is given is decoded from sRGB.
WorldSettings readWorldSettings(const std::vector<Entity>& entities, bool srgbColors = false);

}  // namespace q3
