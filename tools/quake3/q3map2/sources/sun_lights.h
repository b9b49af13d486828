// Lights at infinity: suns (q3map_sun, q3map_sunExt, a spot with _sun,
// light_environment) and skies of suns (q3map_skyLight, light_environment's
// _ambient). Their rays must reach a sky surface (light_visibility.h).
#pragma once

#include <random>
#include <vector>

#include <glm/vec3.hpp>

#include "light_sources.h"
#include "shaders/shader_info.h"
#include "sky_probes.h"

namespace q3 {

// `samples` suns along `direction` (towards the light): the first exactly
// along it, the others jittered within `deviance` radians by `rng` (seeded
// by the caller, so runs repeat), each giving `photonsEach`.
void appendSuns(std::vector<Light>& out, const glm::vec3& direction, const glm::vec3& color, float photonsEach,
                float deviance, int samples, std::mt19937& rng);

// q3map2's sky dome: (iterations - 1) * 4 azimuths per elevation ring, the
// rings half an elevation step inside the horizons (a step and a half from
// a pole the dome reaches, where one sun stands straight up or down), the
// value shared among the suns (times the elevations spanned over 90, at
// least a quarter). With `probes` each sun takes the sky box's colour
// towards it, all divided by the largest channel among them; else `color`.
void appendSkyDome(std::vector<Light>& out, const SkyLightParams& sky, const glm::vec3& color, float skyScale,
                   const SkyProbes* probes = nullptr);

// Source's sky ambient: suns over 162 cosine-weighted directions of the
// upper hemisphere, so an open surface facing up receives `brightness` (times
// the scales) and a shadowed one the visible fraction.
void appendSkyAmbient(std::vector<Light>& out, const glm::vec3& color, float brightness, float skyScale, float scale);

}  // namespace q3
