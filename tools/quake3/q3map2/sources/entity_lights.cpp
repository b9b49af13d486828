// Light entities into light sources: q3map2's point, spot, linear and
// jittered lights, _sun spots, lightJunior, and Source's light_spot,
// light_environment and falloff keys (docs/lights.md).
#include "light_sources.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "common/strings.h"
#include "directions.h"
#include "map_keys.h"
#include "sun_lights.h"

namespace q3 {

namespace {

glm::vec3 vecKey(const Entity& e, const MapKey& key, glm::vec3 fallback) {
    auto v = key.vector3(e);
    return v ? glm::vec3(float((*v)[0]), float((*v)[1]), float((*v)[2])) : fallback;
}

glm::vec3 origin(const Entity& e) {
    auto v = e.vector3("origin");
    return v ? glm::vec3(float((*v)[0]), float((*v)[1]), float((*v)[2])) : glm::vec3(0);
}

glm::vec3 normalizeColor(glm::vec3 c) {
    float m = std::max({c.x, c.y, c.z});
    return m > 0 ? c / m : glm::vec3(1);
}

const Entity* findTarget(const std::vector<Entity>& ents, const std::string& name) {
    for (const Entity& e : ents)
        if (e.value("targetname") == name) return &e;
    return nullptr;
}

// Source's "r g b brightness" form of _light / _ambient.
bool sourceColor(const Entity& e, const MapKey& key, glm::vec3& color, float& brightness) {
    std::optional<std::string> v = key.text(e);
    if (!v) return false;
    auto parts = splitWhitespace(*v);
    if (parts.size() < 4) return false;
    double n[4];
    for (int i = 0; i < 4; ++i) {
        auto x = parseNumber(parts[size_t(i)]);
        if (!x) return false;
        n[i] = *x;
    }
    color = glm::vec3(float(n[0]), float(n[1]), float(n[2])) / 255.0f;
    brightness = float(n[3]);
    return true;
}

// Source's entity direction: "pitch" (negative looks down) overrides the
// pitch of "angles" (Source convention, positive looks down); "angle" is
// the yaw, -1 straight up and -2 straight down.
glm::vec3 sourceDirection(const Entity& e) {
    float pitch = 0, yaw = 0;
    if (auto a = kAngles.vector3(e)) {
        pitch = -float((*a)[0]);
        yaw = float((*a)[1]);
    }
    if (auto y = kAngle.number(e)) {
        if (*y == -1) return {0, 0, 1};
        if (*y == -2) return {0, 0, -1};
        yaw = float(*y);
    }
    if (auto p = kPitch.number(e)) pitch = float(*p);
    float pr = glm::radians(pitch), yr = glm::radians(yaw);
    return {std::cos(pr) * std::cos(yr), std::cos(pr) * std::sin(yr), std::sin(pr)};
}

void addEnvironmentLights(const Entity& e, size_t index, const SourceSettings& opt, std::vector<Light>& out) {
    glm::vec3 color(1);
    float brightness = 0;
    if (!sourceColor(e, kSourceLight, color, brightness)) {
        brightness = float(kLightIntensity.number(e).value_or(200));
        color = glm::vec3(1);
    }
    glm::vec3 toSun = -sourceDirection(e);
    float spread = float(kSunSpreadAngle.number(e).value_or(0));
    int samples = spread > 0 ? 16 : 1;
    std::mt19937 rng(uint32_t(0x70000 + index));
    appendSuns(out, toSun, color, brightness / float(samples) * opt.skyScale * opt.scale,
               glm::radians(spread) * 0.5f, samples, rng);
    // Sky ambient: the cosine-weighted visible fraction of the sky.
    glm::vec3 ambColor = color;
    float ambBrightness = brightness * 0.5f;
    sourceColor(e, kSourceAmbient, ambColor, ambBrightness);
    if (ambBrightness > 0) appendSkyAmbient(out, ambColor, ambBrightness, opt.skyScale, opt.scale);
}

// The light and samples - 1 copies jittered in a cube of +-deviance, seeded
// per entity so runs repeat.
void addWithJitter(std::vector<Light>& out, const Light& l, int samples, float deviance, uint32_t seed) {
    out.push_back(l);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> U(-1, 1);
    for (int k = 1; k < samples; ++k) {
        Light c = l;
        c.origin += glm::vec3(U(rng), U(rng), U(rng)) * deviance;
        out.push_back(c);
    }
}

}  // namespace

namespace {

// q3map2's attenuation flags from spawnflags (1 linear, 2 no angle; -wolf
// swaps the defaults), 16 not in the grid, and a lightJunior's grid-only.
Light entityLightBase(const Entity& e, bool junior, const SourceSettings& opt) {
    int spawnflags = int(kSpawnflags.number(e).value_or(0));
    Light l;
    if (!opt.wolfLinear) {
        if (spawnflags & 1) {
            l.attenLinear = true;
            l.attenAngle = false;
        }
        if (spawnflags & 2) l.attenAngle = false;
    } else {
        l.attenLinear = true;
        l.attenAngle = false;
        if (spawnflags & 1) {
            l.attenLinear = false;
            l.attenAngle = true;
        }
        if (spawnflags & 2) l.attenAngle = true;
    }
    if (spawnflags & 16) l.grid = false;
    if (junior) {
        l.grid = true;
        l.surfaces = false;
    }
    if (l.attenLinear) {
        l.fade = float(kLightFade.number(e).value_or(0));
        if (l.fade == 0) l.fade = 1;
    }
    l.angleScale = float(kLightAngleScale.number(e).value_or(0));
    if (l.angleScale != 0) l.attenAngle = true;
    l.origin = origin(e);
    if (kLightColor.present(e)) {
        l.color = decodedColor(vecKey(e, kLightColor, glm::vec3(1)), opt.srgbColors);
        if (!(spawnflags & 32)) l.color = normalizeColor(l.color);
    }
    l.extraDist = float(kLightExtraDist.number(e).value_or(opt.extraDist));
    l.filterRadius = std::max(0.0f, float(kLightFilterRadius.number(e).value_or(0)));
    l.type = LightType::Point;
    return l;
}

// A light with Source keys ("r g b brightness" _light, constant / linear /
// quadratic or fitted falloff, a cone): fills `l` and returns true; false
// when the entity has none of them.
bool sourceEntityLight(const Entity& e, const std::string& cls, const std::vector<Entity>& entities, float intensity,
                       int samples, const SourceSettings& opt, Log& log, Light& l) {
    glm::vec3 srcColor;
    float srcBrightness;
    bool srcLight = sourceColor(e, kSourceLight, srcColor, srcBrightness);
    bool srcFalloff = parseSourceFalloff(e, l, log);
    bool srcCone = iequals(cls, "light_spot") || kCone.present(e) || kInnerCone.present(e);
    if (!srcLight && !srcFalloff && !srcCone) return false;
    if (srcLight) {
        l.color = srcColor;
        intensity = srcBrightness / float(samples);
    }
    if (!l.sourceFalloff) {
        l.sourceFalloff = true;
        l.constantAttn = 1;
    }
    float ratio = l.constantAttn + 100 * l.linearAttn + 10000 * l.quadraticAttn;
    l.photons = intensity * (ratio > 0 ? ratio : 1.0f) * opt.pointScale * opt.scale;
    l.attenLinear = false;
    if (!srcCone) return true;
    float inner = float(kInnerCone.number(e).value_or(0));
    if (inner == 0) inner = 10;
    float outer = float(kCone.number(e).value_or(0));
    if (outer == 0 || outer < inner) outer = std::max(outer, inner);
    if (inner >= 180 && outer >= 180) return true;
    inner = std::min(inner, 90.0f);
    outer = std::min(outer, 90.0f);
    l.type = LightType::Spot;
    l.sourceCone = true;
    l.coneInnerCos = std::cos(glm::radians(inner));
    l.coneOuterCos = std::cos(glm::radians(outer));
    l.coneExponent = float(kConeExponent.number(e).value_or(0));
    std::string target = kLightTarget.text(e).value_or("");
    const Entity* t = target.empty() ? nullptr : findTarget(entities, target);
    if (t) {
        glm::vec3 d = origin(*t) - l.origin;
        l.normal = glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, -1);
    } else {
        l.normal = glm::normalize(sourceDirection(e));
    }
    return true;
}

// A q3map2 spot: a light with a target. Returns false when the target is
// missing (the light stays a point light). A spot with _sun becomes `samples`
// suns along its axis (jittered by _deviance degrees), added to `out`, and
// `l` is then not added.
bool q3map2Spot(const Entity& e, size_t ei, const std::vector<Entity>& entities, float intensity, int samples,
                float deviance, const SourceSettings& opt, Log& log, Light& l, bool& becameSun, std::vector<Light>& out) {
    becameSun = false;
    const Entity* t = findTarget(entities, kLightTarget.text(e).value_or(""));
    if (!t) {
        log.warning(format("light at (%d %d %d) has missing target \"%s\"", int(l.origin.x), int(l.origin.y),
                           int(l.origin.z), kLightTarget.text(e).value_or("").c_str()));
        return false;
    }
    glm::vec3 d = origin(*t) - l.origin;
    float dist = glm::length(d);
    l.normal = dist > 0 ? d / dist : glm::vec3(0, 0, -1);
    float radius = float(kSpotRadius.number(e).value_or(0));
    if (radius == 0) radius = 64;
    if (dist == 0) dist = 64;
    l.radiusByDist = (radius + 16) / dist;
    l.type = LightType::Spot;
    l.attenLinear = false;
    l.attenAngle = true;
    l.fade = 1;
    if (kSpotSun.number(e).value_or(0) == 0) return true;
    // A spot with _sun is a sun shining along the spot's axis.
    std::mt19937 rng(uint32_t(0x50000 + ei));
    const size_t from = out.size();
    appendSuns(out, -l.normal, l.color, intensity * opt.skyScale * opt.scale, deviance * 3.14159265358979323846f / 180.0f,
               samples, rng);
    for (size_t k = from; k < out.size(); ++k) out[k].style = opt.noStyles ? 0 : l.style;
    becameSun = true;
    return true;
}

}  // namespace

std::vector<Light> createEntityLights(const std::vector<Entity>& entities, const SourceSettings& opt, Log& log) {
    std::vector<Light> out;
    const float pointScale = kPointScale * opt.pointScale * opt.scale;
    const float spotScale = kPointScale * opt.spotScale * opt.scale;
    for (size_t ei = 0; ei < entities.size(); ++ei) {
        const Entity& e = entities[ei];
        std::string cls = e.classname();
        bool junior = iequals(cls, "lightJunior");
        if (!junior && !istartsWith(cls, "light")) continue;
        if (iequals(cls, "light_environment")) {
            addEnvironmentLights(e, ei, opt, out);
            continue;
        }
        Light l = entityLightBase(e, junior, opt);
        l.style = int(kLightStyle.number(e).value_or(0));
        if (l.style < 0 || l.style >= kStyleNone)
            throw std::runtime_error(format("light entity %zu (%s at %s): invalid light style %d (styles are 0 to %d)",
                                            ei, cls.c_str(), e.value("origin").c_str(), l.style, kStyleNone - 1));
        float intensity = float(kLightIntensity.number(e).value_or(300));
        if (intensity == 0) intensity = 300;
        if (float sc = float(kLightScale.number(e).value_or(0)); sc != 0) intensity *= sc;
        float deviance = std::max(0.0f, float(kLightDeviance.number(e).value_or(0)));
        int samples = std::max(1, int(kLightSamples.number(e).value_or(1)));
        intensity /= float(samples);
        l.photons = intensity;
        l.falloffTolerance = opt.falloffTolerance / float(samples);
        if (sourceEntityLight(e, cls, entities, intensity, samples, opt, log, l)) {
            addWithJitter(out, l, samples, deviance, uint32_t(0x10000 + ei));
            continue;
        }
        bool becameSun = false;
        if (!kLightTarget.text(e).value_or("").empty() &&
            q3map2Spot(e, ei, entities, intensity, samples, deviance, opt, log, l, becameSun, out)) {
            if (becameSun) continue;
            l.photons *= spotScale;
        } else {
            l.photons *= pointScale;
        }
        addWithJitter(out, l, samples, deviance, uint32_t(0x10000 + ei));
    }
    return out;
}

}  // namespace q3
