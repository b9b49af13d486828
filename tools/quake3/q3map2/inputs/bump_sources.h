// Which surfaces -rnm gives basis light (the shader's bump image) and the
// texture axes each bumped sample's tangent frame is built from.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"
#include "shaders/shader_info.h"
#include "vfs/vfs.h"

namespace q3 {

// A surface's texture axes in the world, from its drawverts: the world
// directions along which s and t grow (least squares over its triangles).
struct TextureAxes {
    glm::vec3 s{1, 0, 0}, t{0, 1, 0};
    bool valid = false;
    // N . (S x T) < 0 for the surface's normal: the mapping is mirrored.
    bool mirrored(const glm::vec3& n) const;
};
TextureAxes textureAxes(const Bsp& bsp, const BspSurface& s);

// Whether -rnm gives a surface of this shader basis lightmaps, and from
// which image: the shader's q3map_rnm 0|1 decides when given; else a
// q3map_ssbumpImage, a q3map_normalImage, a normalMap/bumpMap stage, or an
// image beside the texture named <texture>_n, _norm or _nm (in that order).
// Empty `image` with `bumped` true: q3map_rnm 1 without any image.
struct BumpSource {
    bool bumped = false;
    bool ssbump = false;  // the image holds basis weights, not normals
    std::string image;
};
BumpSource bumpSource(const ShaderInfo& si, const Vfs& vfs);

}  // namespace q3
