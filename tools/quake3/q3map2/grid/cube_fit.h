// Lump 15's ambient, directed colour and direction fitted to an ambient
// cube (-gridfit cube): the engine lights a model at a grid point with
// ambient + directed * max(0, n . dir) for each normal n; the fit makes that
// the closest, in the least-squares sense over the sphere of normals, to the
// cube's irradiance sum over axes of n_a^2 * face(a, sign n_a). The
// direction is the cube's luminance gradient (+face minus -face per axis),
// then ambient and directed per channel solve the 2 x 2 normal equations
// (clamped to be non-negative), integrated over a fixed set of 1024 evenly
// spread directions.
#pragma once

#include <array>

#include <glm/vec3.hpp>

namespace q3 {

using CubeFaces = std::array<glm::vec3, 6>;  // +X, -X, +Y, -Y, +Z, -Z

struct CubeFit {
    glm::vec3 ambient{0}, directed{0}, dir{0, 0, 1};
    // The fit's RMS error over the sphere divided by the cube's mean
    // irradiance (luminance); 0 for a black cube.
    float relativeError = 0;
};

CubeFit fitCube(const CubeFaces& cube);

// The relative error (as CubeFit's) of any such model against a cube.
float cubeModelError(const CubeFaces& cube, const glm::vec3& ambient, const glm::vec3& directed, const glm::vec3& dir);

}  // namespace q3
