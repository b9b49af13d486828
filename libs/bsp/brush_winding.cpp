#include "bsp/brush_winding.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "bsp/winding.h"

namespace q3 {

namespace {

bool unitPlane(const BspPlane& pl, glm::dvec3& n, double& dist) {
    n = glm::dvec3(pl.normal.x, pl.normal.y, pl.normal.z);
    double len = glm::length(n);
    if (len < 0.5) return false;
    n /= len;
    dist = pl.dist / len;
    return true;
}

}  // namespace

Winding brushSideWinding(const Bsp& bsp, const BspBrush& brush, int sideIndex) {
    const BspBrushSide& side = bsp.brushSides[size_t(brush.firstSide + sideIndex)];
    glm::dvec3 n;
    double dist;
    if (!unitPlane(bsp.planes[size_t(side.planeNum)], n, dist)) return {};
    // Counter-clockwise seen from the front: the order the trace scene's
    // triangles were built and measured with.
    DWinding base = baseWinding(n, dist);
    DWinding w = {base[0], base[3], base[2], base[1]};
    for (int k = 0; k < brush.numSides && !w.empty(); ++k) {
        if (k == sideIndex) continue;
        const BspBrushSide& other = bsp.brushSides[size_t(brush.firstSide + k)];
        if (other.planeNum == side.planeNum) continue;
        glm::dvec3 on;
        double od;
        if (!unitPlane(bsp.planes[size_t(other.planeNum)], on, od)) continue;
        if (glm::dot(on, n) > 0.999999 && std::fabs(od - dist) < 1e-6) continue;  // duplicate plane
        w = clipBehind(w, on, od);
    }
    Winding result;
    // Bevel planes touch the brush along an edge: their clipped face is a
    // sliver of (almost) no area and is not a real face.
    if (w.size() < 3 || windingArea(w) < 0.5) return result;
    for (const glm::dvec3& p : w) result.push_back({float(p.x), float(p.y), float(p.z)});
    return result;
}

}  // namespace q3
