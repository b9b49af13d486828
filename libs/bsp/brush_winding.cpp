#include "bsp/brush_winding.h"

#include <cmath>

namespace q3 {

namespace {

struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 normalize(D3 a) {
    double l = std::sqrt(dot(a, a));
    return l > 0 ? a * (1 / l) : a;
}

}  // namespace

Winding brushSideWinding(const Bsp& bsp, const BspBrush& brush, int sideIndex) {
    const BspBrushSide& side = bsp.brushSides[size_t(brush.firstSide + sideIndex)];
    const BspPlane& pl = bsp.planes[size_t(side.planeNum)];
    D3 n{pl.normal.x, pl.normal.y, pl.normal.z};
    double len = std::sqrt(dot(n, n));
    if (len < 0.5) return {};
    n = n * (1 / len);
    double dist = pl.dist / len;
    D3 up = std::fabs(n.z) > 0.9 ? D3{1, 0, 0} : D3{0, 0, 1};
    D3 u = normalize(cross(up, n)), v = cross(n, u);
    const double R = 262144;
    D3 c = n * dist;
    std::vector<D3> w = {c + (u + v) * R, c + (v - u) * R, c - (u + v) * R, c + (u - v) * R};
    for (int k = 0; k < brush.numSides && !w.empty(); ++k) {
        if (k == sideIndex) continue;
        const BspBrushSide& other = bsp.brushSides[size_t(brush.firstSide + k)];
        if (other.planeNum == side.planeNum) continue;
        const BspPlane& op = bsp.planes[size_t(other.planeNum)];
        D3 on{op.normal.x, op.normal.y, op.normal.z};
        double ol = std::sqrt(dot(on, on));
        if (ol < 0.5) continue;
        on = on * (1 / ol);
        double od = op.dist / ol;
        if (dot(on, n) > 0.999999 && std::fabs(od - dist) < 1e-6) continue;  // duplicate plane
        std::vector<D3> out;
        const double eps = 0.01;
        for (size_t i = 0; i < w.size(); ++i) {
            D3 a = w[i], b = w[(i + 1) % w.size()];
            double da = dot(on, a) - od, db = dot(on, b) - od;
            if (da <= eps) out.push_back(a);
            if ((da < -eps && db > eps) || (da > eps && db < -eps)) out.push_back(a + (b - a) * (da / (da - db)));
        }
        w.swap(out);
    }
    Winding result;
    if (w.size() < 3) return result;
    // Bevel planes touch the brush along an edge: their clipped face is a
    // sliver of (almost) no area and is not a real face.
    D3 areaVec{0, 0, 0};
    for (size_t i = 1; i + 1 < w.size(); ++i) areaVec = areaVec + cross(w[i] - w[0], w[i + 1] - w[0]);
    if (std::sqrt(dot(areaVec, areaVec)) * 0.5 < 0.5) return result;
    for (const D3& p : w) result.push_back({float(p.x), float(p.y), float(p.z)});
    return result;
}

}  // namespace q3
