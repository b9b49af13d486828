// Every fixed set of directions the light stage samples with, and the
// tangent frames they are turned into the world by: one home, so two
// passes that mean the same pattern use the same one.
#pragma once

#include <random>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

// `count` cosine-weighted directions about +z: concentric rings of equal
// projected area, each point turned by the golden angle from the last (a
// Fibonacci spiral), the same every run. Sky ambient domes and radiosity
// transfers use it.
std::vector<glm::vec3> cosineHemisphere(int count);

// 162 directions over the whole sphere: cosineHemisphere(81) re-spread
// uniformly (z = 1 - r^2) and mirrored below. What a point in space gathers
// bounced light over.
const std::vector<glm::vec3>& uniformSphere162();

// Tangent-space directions of a cone about +z: `azimuths` x `elevations`,
// elevations centred in equal steps up to `coneDegrees` from the axis
// (dirt and floodlight cones).
std::vector<glm::vec3> coneDirections(int azimuths, int elevations, float coneDegrees);

// The direction at an azimuth and elevation (radians), the cosines taken in
// double precision as q3map2 takes them.
glm::vec3 sphericalDirection(double azimuth, double elevation);

// A direction within `deviance` radians of `direction` (uniform over the
// disk of azimuth and elevation offsets), for the jittered copies of a sun.
glm::vec3 jitteredDirection(const glm::vec3& direction, float deviance, std::mt19937& rng);

}  // namespace q3
