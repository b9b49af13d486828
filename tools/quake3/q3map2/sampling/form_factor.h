// The form factor from a differential surface element to a polygon
// (Lambert's formula), used by area lights for luxels, vertexes, the grid and
// their envelopes.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

// F = (1/2pi) * sum over edges of (edge angle) * (normal . edge plane
// normal). The winding's right-hand normal points along the emitter's
// facing; F > 0 when `point` is in front of the emitter and the emitter in
// front of the element. Up to 64 corners; 0 when the point is on a corner.
float pointToPolygonFormFactor(const glm::vec3& point, const glm::vec3& normal, const std::vector<glm::vec3>& w);

// The same for many elements and one polygon, four elements at a time in
// SSE lanes; each result is bit for bit the single-element one.
void pointToPolygonFormFactors(std::span<const glm::vec3> points, std::span<const glm::vec3> normals,
                               const std::vector<glm::vec3>& w, std::span<float> out);

// The form factors to a polygon of six elements at `point` facing +X, -X,
// +Y, -Y, +Z and -Z (an ambient cube's faces), each over the part of the
// polygon in front of the element: the irradiance per unit radiance each
// face gets, exact for a polygon that crosses a face's plane too. Signed as
// pointToPolygonFormFactor (negative from behind the emitter).
std::array<float, 6> axisFormFactors(const glm::vec3& point, const std::vector<glm::vec3>& w);

// The textbook evaluation (normalised corner directions, libm atan2) the
// fast ones are tested against.
float pointToPolygonFormFactorReference(const glm::vec3& point, const glm::vec3& normal,
                                        const std::vector<glm::vec3>& w);

}  // namespace q3
