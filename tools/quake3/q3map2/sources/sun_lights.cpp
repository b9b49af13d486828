#include "sun_lights.h"

#include <algorithm>
#include <cmath>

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

void appendSkyDome(std::vector<Light>& out, const SkyLightParams& sky, const glm::vec3& color, float skyScale,
                   const SkyProbes* probes) {
    if (sky.value <= 0 || sky.iterations < 2 || sky.horizonMin > sky.horizonMax) return;
    const bool bottom = sky.horizonMin == -90, top = sky.horizonMax == 90;
    const int angleSteps = (sky.iterations - 1) * 4;
    const float eleStep = 90.0f / float(sky.iterations);
    const float eleMin = bottom ? -90.0f + eleStep * 1.5f : float(sky.horizonMin) + eleStep * 0.5f;
    const float eleMax = top ? 90.0f - eleStep * 1.5f : float(sky.horizonMax) - eleStep * 0.5f;
    const int elevationSteps = int(std::lrint(1 + std::max(0.0f, (eleMax - eleMin) / eleStep)));
    const int numSuns = angleSteps * elevationSteps + int(bottom) + int(top);
    const float photons = sky.value / float(numSuns) *
                          float(std::max(0.25, double(sky.horizonMax - sky.horizonMin) / 90.0)) * skyScale;
    const float angleStep = radiansOf(360.0f / float(angleSteps)), elevationStep = radiansOf(eleStep);
    std::vector<glm::vec3> dirs;
    float elevation = radiansOf(std::min(eleMin, float(sky.horizonMax))), angle = 0;
    for (int i = 0; i < elevationSteps; ++i) {
        for (int j = 0; j < angleSteps; ++j) {
            dirs.push_back(sphericalDirection(angle, elevation));
            angle += angleStep;
        }
        elevation += elevationStep;
        angle += angleStep / float(elevationSteps);
    }
    if (bottom) dirs.push_back(glm::vec3(0, 0, -1));
    if (top) dirs.push_back(glm::vec3(0, 0, 1));
    // With the sky box's colours, each sun takes the box's colour towards it,
    // all of them divided by the largest channel among them.
    std::vector<glm::vec3> colors(dirs.size(), color);
    if (probes && !probes->empty()) {
        const glm::vec3 limit = sky.horizonMin >= 0 ? glm::vec3(0, 0, 1)
                                : sky.horizonMax <= 0 ? glm::vec3(0, 0, -1) : glm::vec3(0);
        float peak = 0;
        for (size_t k = 0; k < dirs.size(); ++k) {
            colors[k] = probes->colorAt(dirs[k], limit);
            peak = std::max({peak, colors[k].x, colors[k].y, colors[k].z});
        }
        if (peak != 0)
            for (glm::vec3& c : colors) c /= peak;
    }
    std::mt19937 unused(0);
    for (size_t k = 0; k < dirs.size(); ++k) appendSuns(out, dirs[k], colors[k], photons, 0, 1, unused);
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
