// The worldspawn keys the light stage reads, read in one place: ambient and
// minimum light, the light grid's cell size, floodlight, and the default
// lightmap sample size (docs/options.md lists them with the command-line
// settings they go with).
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
};

// `entities` worldspawn first (an empty list gives the defaults).
WorldSettings readWorldSettings(const std::vector<Entity>& entities);

}  // namespace q3
