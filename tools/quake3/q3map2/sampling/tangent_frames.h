// The tangent frames that complete a normal. They differ on purpose: each
// reproduces the frame its q3map2 counterpart builds, so the rays or nudges
// made with it land where q3map2's do.
#pragma once

#include <glm/vec3.hpp>

namespace q3 {

// Right-handed unit vectors completing n, right along n x z (x or -x when n
// is vertical): the frame ray cones about a sample's normal are turned by
// (dirt, floodlight, radiosity transfers).
void tangentFrame(const glm::vec3& n, glm::vec3& right, glm::vec3& up);

// q3map2's plane vectors: n's components rotated (so never along n), made
// perpendicular to it, and their cross product. A plane-less surface's
// luxels are nudged out of solid along them.
void planeVectors(const glm::vec3& n, glm::vec3& right, glm::vec3& up);

// A patch sample's tangents: s = normalize(ref x n) with ref z (x for a
// normal within 26 degrees of z), t = n x s.
void patchTangents(const glm::vec3& n, glm::vec3& s, glm::vec3& t);

// q3map2's frame for tangent-space deluxe maps (-deluxemode 1): tangent
// along n x z (x, or -x facing down, for a vertical normal), binormal
// tangent x n, both made perpendicular to n; the tangent flipped when n
// has x > 0, y < 0 or z < 0. Returns the unit direction d in that frame
// (tangent, binormal, normal components).
glm::vec3 deluxeTangentSpace(const glm::vec3& n, const glm::vec3& d);

}  // namespace q3
