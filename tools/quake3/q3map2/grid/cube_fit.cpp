#include "cube_fit.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

namespace q3 {

namespace {

// 1024 directions on a Fibonacci spiral, each standing for 4 pi / 1024.
const std::vector<glm::vec3>& fitDirections() {
    static const std::vector<glm::vec3> dirs = [] {
        constexpr int n = 1024;
        const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
        std::vector<glm::vec3> d(n);
        for (int i = 0; i < n; ++i) {
            const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = golden * i;
            d[size_t(i)] = glm::vec3(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
        }
        return d;
    }();
    return dirs;
}

glm::vec3 evaluate(const CubeFaces& c, const glm::vec3& n) {
    glm::vec3 e(0);
    for (int a = 0; a < 3; ++a) e += c[size_t(2 * a + (n[a] < 0 ? 1 : 0))] * (n[a] * n[a]);
    return e;
}

float luminance(const glm::vec3& c) { return 0.299f * c.x + 0.587f * c.y + 0.114f * c.z; }

}  // namespace

CubeFit fitCube(const CubeFaces& cube) {
    CubeFit fit;
    glm::vec3 gradient(0);
    for (int a = 0; a < 3; ++a) gradient[a] = luminance(cube[size_t(2 * a)]) - luminance(cube[size_t(2 * a + 1)]);
    const float gl = glm::length(gradient);
    fit.dir = gl > 1e-6f ? gradient / gl : glm::vec3(0, 0, 1);
    // Normal equations of e(n) ~ A + D h(n), h = max(0, n . dir).
    double s1 = 0, sh = 0, shh = 0;
    glm::dvec3 se(0), she(0);
    for (const glm::vec3& n : fitDirections()) {
        const double h = std::max(0.0f, glm::dot(n, fit.dir));
        const glm::dvec3 e(evaluate(cube, n));
        s1 += 1;
        sh += h;
        shh += h * h;
        se += e;
        she += e * h;
    }
    const double det = s1 * shh - sh * sh;
    for (int c = 0; c < 3; ++c) {
        double A = (shh * se[c] - sh * she[c]) / det, D = (s1 * she[c] - sh * se[c]) / det;
        if (D < 0) {
            D = 0;
            A = se[c] / s1;
        }
        if (A < 0) {
            A = 0;
            D = she[c] / shh;
        }
        fit.ambient[c] = float(A);
        fit.directed[c] = float(D);
    }
    fit.relativeError = cubeModelError(cube, fit.ambient, fit.directed, fit.dir);
    return fit;
}

float cubeModelError(const CubeFaces& cube, const glm::vec3& ambient, const glm::vec3& directed, const glm::vec3& dir) {
    double err2 = 0, mean = 0;
    for (const glm::vec3& n : fitDirections()) {
        const glm::vec3 e = evaluate(cube, n);
        const glm::vec3 m = ambient + directed * std::max(0.0f, glm::dot(n, dir));
        const double d = luminance(m - e);
        err2 += d * d;
        mean += luminance(e);
    }
    const double count = double(fitDirections().size());
    mean /= count;
    return mean > 1e-9 ? float(std::sqrt(err2 / count) / mean) : 0.0f;
}

}  // namespace q3
