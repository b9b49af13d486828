// The sRGB transfer curve both ways, on 0..1 values: decoding a colour or
// texel written in sRGB to linear light, and encoding linear light as sRGB.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

namespace q3 {

inline float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
inline float linearToSrgb(float c) { return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }

inline glm::vec3 srgbToLinear(const glm::vec3& c) { return {srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z)}; }

}  // namespace q3
