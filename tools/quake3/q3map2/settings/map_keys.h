// Every key a map or shader sets that a stage reads: worldspawn keys, keys
// of light entities, of brush entities and misc_models, and the shader
// directives that override the command line. Each is declared once here
// with its spellings, what value it takes, its default and help; code reads
// a key through its declaration (kLightmapScale.number(entity)), so a
// spelling is never written twice, and docs/options.md lists them all.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/strings.h"

namespace q3 {

enum class KeyScope { World, Light, Entity, Shader };

struct MapKey {
    KeyScope scope = KeyScope::World;
    std::vector<const char*> names;  // spellings, tried in order
    const char* value = "N";         // what it takes ("N", "r g b", "0|1", ...)
    const char* defaultText = "";
    const char* help = "";
    // A value that differs from the default: the key test sets it and
    // expects what the stage reads to change.
    const char* example = "1";

    // The value of the first spelling present (any entity type with
    // has(key) and value(key)).
    template <class E>
    const char* present(const E& e) const {
        for (const char* n : names)
            if (e.has(n)) return n;
        return nullptr;
    }
    template <class E>
    std::optional<std::string> text(const E& e) const {
        const char* n = present(e);
        if (!n) return std::nullopt;
        return std::string(e.value(n));
    }
    // The first spelling whose value is a number.
    template <class E>
    std::optional<double> number(const E& e) const {
        for (const char* n : names)
            if (e.has(n))
                if (auto v = parseNumber(std::string(e.value(n)))) return v;
        return std::nullopt;
    }
    // The first spelling whose value is three numbers.
    template <class E>
    std::optional<std::array<double, 3>> vector3(const E& e) const {
        for (const char* n : names)
            if (e.has(n)) {
                std::vector<std::string> parts = splitWhitespace(std::string(e.value(n)));
                if (parts.size() < 3) continue;
                std::array<double, 3> v{};
                bool ok = true;
                for (int i = 0; i < 3 && ok; ++i) {
                    auto x = parseNumber(parts[size_t(i)]);
                    ok = x.has_value();
                    v[size_t(i)] = x.value_or(0);
                }
                if (ok) return v;
            }
        return std::nullopt;
    }
    bool set(const auto& e) const { return present(e) != nullptr; }
};

// Worldspawn.
extern const MapKey kWorldAmbient, kWorldColor, kWorldMinLight, kWorldMinVertexLight, kWorldMinGridLight, kGridSize,
    kWorldFloodlight, kNoShaderSun, kKeepLights;
// Sample size and scale: worldspawn, brush entities, misc_models.
extern const MapKey kSampleSize, kLightmapScale;
// Shadows of brush entities and misc_models (worldspawn: always cast).
extern const MapKey kCastShadows, kReceiveShadows;
// Light entities (light, lightJunior, light_spot, light_environment).
extern const MapKey kLightIntensity, kLightColor, kSpawnflags, kLightFade, kLightAngleScale, kLightExtraDist,
    kLightFilterRadius, kLightDeviance, kLightSamples, kLightScale, kLightStyle, kLightTarget, kSpotRadius, kSpotSun, kSourceLight,
    kSourceAmbient, kConstantAttn, kLinearAttn, kQuadraticAttn, kFiftyPercentDistance, kZeroPercentDistance,
    kHardFalloff, kFalloffStart, kFalloffEnd, kCone, kInnerCone, kConeExponent, kPitch, kAngles, kAngle,
    kSunSpreadAngle;
// Shader directives the light stage reads (libs/shaders parses them).
extern const MapKey kShaderSampleSize, kShaderBacksplash, kShaderPatchShadows, kShaderFilterRadius, kShaderShadeAngle,
    kShaderNoDirty, kShaderBrightness, kShaderVertexScale, kShaderNoVertexLight, kShaderBounceScale,
    kShaderBouncePatchSize, kShaderLightStyle, kShaderStyleMarker;

// Every key, in the order docs/options.md lists them.
const std::vector<const MapKey*>& mapKeys();

// The default of _castShadows where the entity does not set it: misc_models
// cast as the world does, brush entities do not (q3map2's defaults).
inline constexpr int kBrushEntityCastShadows = 0, kModelCastShadows = 1, kDefaultReceiveShadows = 1;

// "worldspawn `_ambient`, `ambient`; shader `q3map_backsplash`" for docs.
std::string mapKeysText(const std::vector<const MapKey*>& keys);
const char* keyScopeName(KeyScope s);

}  // namespace q3
