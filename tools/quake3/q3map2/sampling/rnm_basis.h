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

}  // namespace q3
