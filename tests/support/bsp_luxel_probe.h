// The lightmap value a BSP stores at a world point, read from the BSP alone
// (so two light compilers' outputs of one map are read the same way): the
// planar or triangle-soup triangle under the point facing `normal`, its
// lightmap st interpolated, the page sampled bilinearly. Mean of R, G, B on
// the byte scale.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"

namespace q3test {

struct BspLuxelProbe {
    float value = 0;      // mean of the three channels, 0..255
    glm::vec3 rgb{0};
    int surface = -1;
    float distance = 0;   // from the point to the triangle's plane
    float st[2] = {0, 0};  // the lightmap coordinates there
};

// Bilinear sample of an RGB page of P x P texels at lightmap coordinates st
// (texel centres at half-integers, clamped to the page), on the byte scale.
glm::vec3 samplePageBytes(const uint8_t* page, int P, float s, float t);

// Triangles within `maxDistance` of the point along the normal, whose plane
// faces within about 25 degrees of `normal`; the nearest wins. Pages are the
// BSP's lightmapPageSize.
std::optional<BspLuxelProbe> probeLightmap(const q3::Bsp& bsp, const glm::vec3& point, const glm::vec3& normal,
                                        float maxDistance = 4.0f);

}  // namespace q3test
