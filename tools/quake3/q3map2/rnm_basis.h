// Radiosity normal mapping: the three basis directions of a bumped surface
// and how light arriving from one direction splits among them (docs/rnm.md).
//
// Tangent space: b0 = (sqrt(2/3), 0, 1/sqrt(3)), b1 = (-1/sqrt(6), 1/sqrt(2),
// 1/sqrt(3)), b2 = (-1/sqrt(6), -1/sqrt(2), 1/sqrt(3)), orthonormal, each
// 54.74 degrees from the normal. In the world: Z is the shading normal N,
// Y = normalize(N x S) with S the texture's s axis, X = normalize(Y x N);
// Y flips when the texture is mirrored (N . (S x T) < 0).
//
// Normalisation: each basis value is sqrt(3) times the light that a surface
// facing b_i would receive, so light along the normal gives the flat value
// in all three, and whenever every b_i . L >= 0 the mean of the three is the
// flat value: a flat normal map reconstructs the flat lightmap exactly.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"
#include "shaders/shader_info.h"
#include "vfs/vfs.h"

namespace q3 {

using RnmBasis = std::array<glm::vec3, 3>;

// The tangent-space basis (z is the normal).
const RnmBasis& rnmTangentBasis();

// The world basis at a sample with shading normal n and texture axis s
// (need not be perpendicular to n; a degenerate s is replaced).
RnmBasis rnmWorldBasis(const glm::vec3& n, const glm::vec3& s, bool mirrored);

// Where light of `flat` arriving from unit direction `l` at a surface with
// normal n goes: out[i] += flat * sqrt(3) * max(0, b_i . l) / (n . l).
// `cosine` is the receiver cosine the flat value already contains (n . l
// for most lights; 1 for a light without angle attenuation); light from
// behind a two-sided surface is mirrored through its plane first.
void addToBasis(const RnmBasis& b, const glm::vec3& n, const glm::vec3& l, const glm::vec3& flat, float cosine,
                glm::vec3 out[3]);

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
