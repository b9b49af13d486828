// Light sources of the light stage, created from light entities (light.cpp)
// and from shaders (surface_lights.cpp), with q3map2's semantics.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_tree.h"
#include "light_inputs.h"
#include "light_options.h"

namespace q3 {

enum class LightType { Point, Spot, Area, Sun };

// q3map2's default scales and tolerances.
inline constexpr float kPointScale = 7500.0f;
inline constexpr float kAreaScale = 0.25f;
inline constexpr float kFormFactorValueScale = 3.0f;
inline constexpr float kLinearScale = 1.0f / 8000.0f;
inline constexpr float kFalloffTolerance = 1.0f;
inline constexpr float kDefaultBacksplashFraction = 0.05f;
inline constexpr float kDefaultBacksplashDistance = 23.0f;
inline constexpr float kWorldEnvelope = 65536.0f * 8.0f;

struct Light {
    LightType type = LightType::Point;
    glm::vec3 origin{0};
    glm::vec3 normal{0, 0, 1};  // spot: towards the target; area: facing; sun: towards the light
    glm::vec3 color{1};
    float photons = 0;
    float add = 0;              // area lights: value * formFactorValueScale * areaScale
    float fade = 1;
    float angleScale = 0;
    float radiusByDist = 0;     // spot cone
    float extraDist = 0;
    float filterRadius = 0;     // world units; lightmaps blur this light's light over it (_filterradius)
    float falloffTolerance = kFalloffTolerance;
    float envelope = kWorldEnvelope;
    float planeDist = 0;        // area: dot(origin, normal)
    bool attenLinear = false;
    bool attenAngle = true;
    bool attenDistance = true;
    bool twoSided = false;
    bool fast = false;          // contributions below falloffTolerance are dropped
    bool grid = true, surfaces = true;
    std::vector<glm::vec3> winding;  // area lights
    float area = 0;          // area lights: winding area
    float radius = 0;        // area lights: farthest winding point from origin
    int cluster = -1;
    int32_t emitterSurface = -1;
    // Suns and sky domes of a shader: the (first) BSP shader index of that
    // shader, whose sky surfaces alone let them through, as in q3map2 (-1:
    // any sky surface, as for entity suns and with -onesky).
    int skyShader = -1;
    // The light style (0 static light; 1..254 a lightmap of its own that
    // the engine animates), as q3map2 reads it for each kind of light.
    int style = 0;
    glm::vec3 pvsMins{-kWorldEnvelope}, pvsMaxs{kWorldEnvelope};

    // Source-style falloff (light_falloff.cpp): 1 / (c + l d + q d^2), d >= 1.
    bool sourceFalloff = false;
    float constantAttn = 0, linearAttn = 0, quadraticAttn = 0;
    // Fade to exactly zero between these distances (hard falloff or the
    // explicit _falloff_start/_falloff_end pair); fadeEnd 0: no fade.
    float fadeStart = 0, fadeEnd = 0;
    // Source spot cone: cosines of the inner and outer angles, and exponent.
    bool sourceCone = false;
    float coneInnerCos = 1, coneOuterCos = 1, coneExponent = 0;

    bool operator==(const Light&) const = default;
};

// Source-style distance attenuation at distance d: 1 / (c + l d + q d^2)
// with d at least 1, times the fade when one is set; the factor the light's
// intensity is multiplied by before the angle term. (q3map2's own inverse
// square is in the light model, kept in its operation order.)
float sourceFalloff(const Light& l, float d);
// Source spot cone factor for cos(angle from the axis): 1 inside the inner
// cone, ((dot - cos outer) / (cos inner - cos outer))^exponent between,
// 0 outside; times dot, as VRAD does.
float sourceConeFactor(const Light& l, float axisDot);
// The smooth fade: 1 - t^3 (t (6t - 15) + 10) over [start, end].
float fadeFactor(float d, float start, float end);
// Reads the Source falloff keys of a light entity into l; returns false when
// the entity has none of them (the light keeps q3map2's model).
bool parseSourceFalloff(const Entity& e, Light& l, Log& log);

// What the light sources read of the options: q3map2's scales, -extradist,
// -wolf's default falloff and -nofastpoint.
struct SourceSettings {
    float scale = 1, pointScale = 1, spotScale = 1, areaScale = 1, skyScale = 1;
    float extraDist = 0;
    bool wolfLinear = false;
    bool noFastPoint = false;
    bool srgbColors = false;  // -sRGBcolor: light and sun colours decoded from sRGB
    float backsplashScale = 1;        // -backsplash: the default fraction's scale
    float backsplashDistance = kDefaultBacksplashDistance;  // -backsplash: the default distance
    // A contribution at or under this is dropped (-fast); with sRGB
    // lightmaps one byte step of the encoded value, in linear light.
    float falloffTolerance = kFalloffTolerance;
    bool oneSky = false;  // -onesky: shader suns pass any sky surface
    // -nostyle (and games without styles): suns, skies and surface lights
    // static; light entities and sprites keep their styles, as in q3map2.
    bool noStyles = false;
    static SourceSettings from(const LightOptions& o);
};

// An sRGB-written colour (0..1 a channel, as a map gives it) in linear light
// when `srgb`; as it is otherwise.
glm::vec3 decodedColor(const glm::vec3& c, bool srgb);

struct LightCounts {
    size_t point = 0, spot = 0, area = 0, sun = 0, culled = 0;
};

// Entity lights (light, lightJunior, light_*): point, spot, linear, jittered
// copies, and _sun spots turned into suns.
std::vector<Light> createEntityLights(const std::vector<Entity>& entities, const SourceSettings& opt, Log& log);

// Shader lights: q3map_sun / q3map_sunExt (unless `noShaderSun`,
// worldspawn's _noshadersun), q3map_skyLight domes and q3map_surfacelight
// area lights (subdivided, with backsplash).
std::vector<Light> createSurfaceLights(const LightInputs& in, const SourceSettings& opt, bool noShaderSun, Log& log);

// The light colour of a shader: q3map_lightRGB, else the average colour of
// its light image; normalised so the largest channel is 1.
// With `srgbColors` q3map_lightRGB is decoded from sRGB first (an image's
// average is not, as in q3map2).
glm::vec3 shaderLightColor(const ShaderInfo& si, ImageCache& images, bool srgbColors = false);

// q3map2's SetupEnvelopes: finds each light's cluster (nudging it out of
// solid, dropping it if that fails), decides which lights cull by falloff
// (point lights always unless `noFastPoint`; all with `fastFlag`), and
// limits the envelope by the light's PVS bounds.
void setupEnvelopes(std::vector<Light>& lights, const Bsp& bsp, const BspTree& tree, bool fastFlag, bool noFastPoint,
                    LightCounts* counts);

}  // namespace q3
