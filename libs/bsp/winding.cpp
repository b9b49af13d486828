#include "bsp/winding.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace q3 {

DWinding baseWinding(const glm::dvec3& n, double dist, double extent) {
    glm::dvec3 up = std::fabs(n.z) > 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
    glm::dvec3 u = glm::normalize(glm::cross(up, n)), v = glm::cross(n, u);
    glm::dvec3 c = n * dist;
    // u x v = n, so c+u+v, c+u-v, c-u-v, c-u+v turns clockwise seen from +n.
    return {c + (u + v) * extent, c + (u - v) * extent, c - (u + v) * extent, c + (v - u) * extent};
}

void splitWinding(const DWinding& w, const glm::dvec3& n, double dist, double eps, DWinding& front,
                  DWinding& back) {
    front.clear();
    back.clear();
    if (w.empty()) return;
    std::vector<double> d(w.size());
    bool anyFront = false, anyBack = false;
    for (size_t i = 0; i < w.size(); ++i) {
        d[i] = glm::dot(n, w[i]) - dist;
        anyFront |= d[i] > eps;
        anyBack |= d[i] < -eps;
    }
    if (!anyFront && !anyBack) return;
    if (!anyBack) {
        front = w;
        return;
    }
    if (!anyFront) {
        back = w;
        return;
    }
    for (size_t i = 0; i < w.size(); ++i) {
        size_t j = (i + 1) % w.size();
        if (d[i] >= -eps) front.push_back(w[i]);
        if (d[i] <= eps) back.push_back(w[i]);
        if ((d[i] > eps && d[j] < -eps) || (d[i] < -eps && d[j] > eps)) {
            glm::dvec3 p = w[i] + (w[j] - w[i]) * (d[i] / (d[i] - d[j]));
            front.push_back(p);
            back.push_back(p);
        }
    }
    if (front.size() < 3) front.clear();
    if (back.size() < 3) back.clear();
}

DWinding clipBehind(const DWinding& w, const glm::dvec3& n, double dist, double eps) {
    DWinding f, b;
    splitWinding(w, n, dist, eps, f, b);
    if (b.empty() && classifyWinding(w, n, dist, eps) == PlaneSide::On) return w;
    return b;
}

PlaneSide classifyWinding(const DWinding& w, const glm::dvec3& n, double dist, double eps) {
    bool f = false, b = false;
    for (const glm::dvec3& p : w) {
        double d = glm::dot(n, p) - dist;
        f |= d > eps;
        b |= d < -eps;
    }
    if (f && b) return PlaneSide::Cross;
    if (f) return PlaneSide::Front;
    if (b) return PlaneSide::Back;
    return PlaneSide::On;
}

double windingArea(const DWinding& w) {
    glm::dvec3 a(0);
    for (size_t i = 1; i + 1 < w.size(); ++i) a += glm::cross(w[i] - w[0], w[i + 1] - w[0]);
    return 0.5 * glm::length(a);
}

glm::dvec3 windingCenter(const DWinding& w) {
    glm::dvec3 c(0);
    for (const glm::dvec3& p : w) c += p;
    return w.empty() ? c : c / double(w.size());
}

glm::dvec3 windingNormal(const DWinding& w) {
    glm::dvec3 a(0);
    for (size_t i = 1; i + 1 < w.size(); ++i) a += glm::cross(w[i] - w[0], w[i + 1] - w[0]);
    double l = glm::length(a);
    return l > 0 ? a / l : a;
}

}  // namespace q3
