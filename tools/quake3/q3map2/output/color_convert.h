// q3map2's float-to-byte conversion of light values (lightmaps, vertex
// colours, grid), in q3map2's order: brightness scale, contrast, gamma,
// exposure, saturation, compensate, the colour-preserving clamp, optional
// sRGB. Values are on the 0..255 byte scale.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

#include "light_options.h"

namespace q3 {

struct ColorConversion {
    float gamma = 1, compensate = 1, exposure = 0, saturation = 1, contrast = 1, maxLight = 255;
    bool srgb = false;
    static ColorConversion fromOptions(const LightOptions& o);
};

// The converted value before it is truncated to bytes (0..255 per channel).
glm::vec3 convertColor(const glm::vec3& color, float scale, const ColorConversion& cc);
std::array<uint8_t, 3> colorToBytes(const glm::vec3& color, float scale, const ColorConversion& cc);

}  // namespace q3
