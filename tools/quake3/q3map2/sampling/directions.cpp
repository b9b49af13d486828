#include "directions.h"

#include <algorithm>
#include <cmath>

namespace q3 {

std::vector<glm::vec3> cosineHemisphere(int count) {
    std::vector<glm::vec3> out;
    out.reserve(size_t(std::max(0, count)));
    const float golden = 2.39996322972865332f;
    for (int i = 0; i < count; ++i) {
        float u = (float(i) + 0.5f) / float(count);
        float r = std::sqrt(u), phi = golden * float(i);
        out.push_back({r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1 - u))});
    }
    return out;
}

const std::vector<glm::vec3>& uniformSphere162() {
    static const std::vector<glm::vec3> directions = [] {
        std::vector<glm::vec3> all;
        for (const glm::vec3& v : cosineHemisphere(81)) {
            float r = std::sqrt(v.x * v.x + v.y * v.y);
            float z = 1 - r * r;
            float s = std::sqrt(std::max(0.0f, 1 - z * z)) / std::max(r, 1e-6f);
            all.push_back({v.x * s, v.y * s, z});
            all.push_back({-v.x * s, v.y * s, -z});
        }
        return all;
    }();
    return directions;
}

std::vector<glm::vec3> coneDirections(int azimuths, int elevations, float coneDegrees) {
    std::vector<glm::vec3> v;
    const float pi = 3.14159265358979323846f;
    float angleStep = 2 * pi / float(azimuths), elevationStep = coneDegrees * pi / 180.0f / float(elevations);
    for (int i = 0; i < azimuths; ++i)
        for (int j = 0; j < elevations; ++j) {
            float a = float(i) * angleStep, e = elevationStep * (0.5f + float(j));
            v.push_back({std::sin(e) * std::cos(a), std::sin(e) * std::sin(a), std::cos(e)});
        }
    return v;
}

glm::vec3 sphericalDirection(double azimuth, double elevation) {
    return {float(std::cos(azimuth) * std::cos(elevation)), float(std::sin(azimuth) * std::cos(elevation)),
            float(std::sin(elevation))};
}

glm::vec3 jitteredDirection(const glm::vec3& direction, float deviance, std::mt19937& rng) {
    std::uniform_real_distribution<float> U(-1, 1);
    float d = std::sqrt(direction.x * direction.x + direction.y * direction.y);
    float angle = std::atan2(direction.y, direction.x), elevation = std::atan2(direction.z, d);
    float da, de;
    do {
        da = U(rng) * deviance;
        de = U(rng) * deviance;
    } while (da * da + de * de > deviance * deviance);
    return sphericalDirection(angle + da, elevation + de);
}

}  // namespace q3
