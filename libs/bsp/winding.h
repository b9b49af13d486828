// Convex polygons in double precision: the big square on a plane that brush
// faces are cut from, clipping and splitting by planes, area and centre.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

using DWinding = std::vector<glm::dvec3>;

inline constexpr double kWindingExtent = 262144;
inline constexpr double kOnPlaneEpsilon = 0.01;

// A square of half-size `extent` on the plane n.p = dist, wound clockwise
// seen from the front (the side n points to), as brush faces are.
DWinding baseWinding(const glm::dvec3& n, double dist, double extent = kWindingExtent);

// The part of `w` behind the plane (n.p - dist <= eps); empty if none.
DWinding clipBehind(const DWinding& w, const glm::dvec3& n, double dist, double eps = kOnPlaneEpsilon);

// Splits `w` into the parts in front of and behind the plane. Points within
// eps of it go to both sides; a winding lying on the plane goes to neither.
void splitWinding(const DWinding& w, const glm::dvec3& n, double dist, double eps, DWinding& front,
                  DWinding& back);

enum class PlaneSide { Front, Back, On, Cross };
PlaneSide classifyWinding(const DWinding& w, const glm::dvec3& n, double dist, double eps = kOnPlaneEpsilon);

double windingArea(const DWinding& w);
glm::dvec3 windingCenter(const DWinding& w);
// (p1 - p0) x (p2 - p0) summed over the fan, normalised; zero when degenerate.
glm::dvec3 windingNormal(const DWinding& w);

}  // namespace q3
