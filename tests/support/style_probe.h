// The styled lightmaps a BSP's surface draws at a world point, read as the
// engine reads them: the surface's shader in the map's custom shader script
// (q3map2_<map>.shader), each stage that adds a styled lightmap (its map,
// $lightmap or an external page image, and its tcMod offset), sampled at
// the point's lightmap coordinates plus that offset. Works on any light
// compiler's output of a map, so two of them are read alike.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"

namespace q3test {

struct StyleStageText {
    int style = 0;
    std::string map;      // as written
    float ds = 0, dt = 0;
    std::string rgbGen;   // as written, the "// style N" comment left out
};

// The styled stages of shader `name` in a script's text, in stage order
// (empty when the script has no such shader or it has none).
std::vector<StyleStageText> styleStagesOf(const std::string& script, const std::string& name);

struct StyledProbe {
    int surface = -1;
    float staticValue = 0;          // the static lightmap's mean of R, G, B (0..255)
    std::vector<int> styles;        // per styled stage its style
    std::vector<float> values;      // and its lightmap's mean of R, G, B there
};

// `gameDir` is where maps/<map>/lm_NNNN.tga are looked up.
std::optional<StyledProbe> probeStyles(const q3::Bsp& bsp, const std::string& script,
                                       const std::filesystem::path& gameDir, const glm::vec3& point,
                                       const glm::vec3& normal);

}  // namespace q3test
