#include "sun_lights.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "directions.h"

namespace q3 {

namespace {

float radiansOf(double degrees) { return float(degrees * 3.14159265358979323846 / 180.0); }

}  // namespace

void appendSuns(std::vector<Light>& out, const glm::vec3& direction, const glm::vec3& color, float photonsEach,
                float deviance, int samples, std::mt19937& rng) {
    for (int i = 0; i < std::max(1, samples); ++i) {
        const glm::vec3 dir = i > 0 && deviance > 0 ? jitteredDirection(direction, deviance, rng) : direction;
        Light l;
        l.type = LightType::Sun;
        l.normal = glm::normalize(dir);
        l.origin = l.normal * kWorldEnvelope;
        l.color = color;
        l.photons = photonsEach;
        out.push_back(l);
    }
}

void appendSkyDome(std::vector<Light>& out, const SkyLightParams& sky, const glm::vec3& color, float skyScale) {
    if (sky.value <= 0 || sky.iterations < 2) return;
    const int angleSteps = (sky.iterations - 1) * 4;
    const float eleStep = 90.0f / float(sky.iterations);
    const float eleMin = eleStep * 0.5f, eleMax = 90.0f - eleStep * 1.5f;
    const int elevationSteps = int(1 + std::max(0.0f, (eleMax - eleMin) / eleStep));
    const int numSuns = angleSteps * elevationSteps + 1;
    const float photons = sky.value / float(numSuns) * skyScale;
    const float angleStep = radiansOf(360.0f / float(angleSteps)), elevationStep = radiansOf(eleStep);
    float elevation = radiansOf(eleMin), angle = 0;
    std::mt19937 unused(0);
    for (int i = 0; i < elevationSteps; ++i) {
        for (int j = 0; j < angleSteps; ++j) {
            appendSuns(out, sphericalDirection(angle, elevation), color, photons, 0, 1, unused);
            angle += angleStep;
        }
        elevation += elevationStep;
        angle += angleStep / float(elevationSteps);
    }
    appendSuns(out, glm::vec3(0, 0, 1), color, photons, 0, 1, unused);
}

void appendSkyAmbient(std::vector<Light>& out, const glm::vec3& color, float brightness, float skyScale, float scale) {
    const std::vector<glm::vec3> dirs = cosineHemisphere(162);
    float cosSum = 0;
    for (const glm::vec3& d : dirs) cosSum += d.z;
    for (const glm::vec3& d : dirs) {
        Light sky;
        sky.type = LightType::Sun;
        sky.normal = d;
        sky.origin = d * kWorldEnvelope;
        sky.color = color;
        sky.photons = brightness / cosSum * skyScale * scale;
        out.push_back(sky);
    }
}

}  // namespace q3
