// The classic Quake texture projection of .map brush sides: the texture
// plane is the axis plane closest to the face, turned by `rotate` degrees,
// scaled by `scale` texels per unit and shifted by `shift` texels.
#pragma once

#include <glm/vec3.hpp>

#include "map/map_file.h"

namespace q3 {

struct TextureVecs {
    glm::dvec3 s{0}, t{0};   // texels per world unit along each axis
    double sOffset = 0, tOffset = 0;
    // Texture coordinates (in repeats of the image) at `p`.
    void st(const glm::dvec3& p, int width, int height, float out[2]) const;
};

TextureVecs quakeTextureVecs(const glm::dvec3& normal, const MapBrushSide& side);

}  // namespace q3
