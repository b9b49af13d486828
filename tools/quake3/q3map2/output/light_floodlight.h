// Floodlight (-floodlight, worldspawn _floodlight): cheap ambient light
// that brightens open areas: per sample, the average openness over 64 rays
// (16 azimuths x 4 elevations within 88 degrees of the normal), times the
// floodlight colour and intensity. A ray counts as q3map2's trace counts it:
// one that enters the world's solid (a solid BSP leaf) within the range
// counts the distance to where it enters over the range, whatever surface it
// met before; otherwise the first opaque surface's distance over the range,
// or 1 when it meets none, or meets sky or an alpha-shadow or filter
// surface first.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/entities.h"
#include "light_options.h"
#include "surface_samples.h"
#include "trace/trace_scene.h"
#include "world_settings.h"

namespace q3 {

struct Floodlight {
    glm::vec3 color{0.94f, 0.94f, 1.0f};  // normalised so the largest channel is 1
    float distance = 1024, intensity = 128;
};

// From -floodlight (`option`) or worldspawn "_floodlight" "r g b distance intensity".
// With `srgbColors` (-sRGBcolor) the colour, given or the default, is
// decoded from sRGB before it is normalised.
// With `lowQuality` (-lowquality) none, as q3map2's.
std::optional<Floodlight> floodlightSettings(const WorldSettings& world, bool option, bool srgbColors = false,
                                             bool lowQuality = false);

// Whether a point lies in the world's solid (q3map2's solid trace leaves).
using SolidTest = std::function<bool(const glm::vec3&)>;

// The light floodlight adds to each sample (zero for unlit samples).
std::vector<glm::vec3> floodlightForSamples(const std::vector<SurfaceSample>& samples, const TraceScene& scene,
                                            const Floodlight& f, const SolidTest& solidAt = {});

}  // namespace q3
