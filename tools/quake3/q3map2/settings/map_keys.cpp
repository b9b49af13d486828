#include "map_keys.h"

#include "shaders/shader_directives.h"

namespace q3 {

namespace {

MapKey key(KeyScope scope, std::vector<const char*> names, const char* value, const char* def, const char* help,
           const char* example = "1") {
    MapKey k;
    k.scope = scope;
    k.names = std::move(names);
    k.value = value;
    k.defaultText = def;
    k.help = help;
    k.example = example;
    return k;
}

constexpr KeyScope W = KeyScope::World, L = KeyScope::Light, E = KeyScope::Entity, S = KeyScope::Shader;

}  // namespace

const MapKey kWorldAmbient = key(W, {"_ambient", "ambient"}, "N", "0", "ambient light added everywhere (times _color)", "20");
const MapKey kWorldColor = key(W, {"_color"}, "r g b", "1 1 1", "colour of _ambient and _minlight", "1 0 0");
const MapKey kWorldMinLight =
    key(W, {"_minlight"}, "N", "0", "minimum light of luxels, vertexes and grid cells (times _color)", "30");
const MapKey kWorldMinVertexLight = key(W, {"_minvertexlight"}, "N", "_minlight", "minimum vertex light", "30");
const MapKey kWorldMinGridLight = key(W, {"_mingridlight"}, "N", "_minlight", "minimum grid light", "30");
const MapKey kGridSize =
    key(W, {"gridsize"}, "x y z", "64 64 128", "light grid cell size (grown to stay under 1,048,576 cells)", "32 32 64");
const MapKey kWorldFloodlight = key(W, {"_floodlight"}, "r g b distance intensity", "-",
                                    "floodlight: light that brightens open areas (with -floodlight, or alone)",
                                    "255 200 200 512 64");
const MapKey kNoShaderSun =
    key(W, {"_noshadersun"}, "0|1", "0", "ignore the q3map_sun and q3map_sunExt suns of the map's shaders");
const MapKey kKeepLights = key(W, {"_keepLights"}, "0|1", "0",
                               "keep light entities in the BSP's entity lump (else the light stage reads them "
                               "from the .map beside it)");

const MapKey kSampleSize = key(E, {"_lightmapsamplesize", "_samplesize", "_ss"}, "N", "-samplesize",
                               "lightmap sample size of the entity's surfaces (worldspawn: every surface's default)",
                               "8");
const MapKey kLightmapScale = key(E, {"_lightmapscale", "_ls"}, "N", "1",
                                  "scales the entity's sample size (worldspawn: the world's)", "2");
const MapKey kCastShadows = key(E, {"_castShadows", "_cs"}, "N", "0 on brush entities, 1 on misc_models",
                                "the entity's surfaces cast shadows when above 0 (the world always casts)", "1");
const MapKey kReceiveShadows =
    key(E, {"_receiveShadows", "_rs"}, "N", "1", "the entity's surfaces receive shadows when above 0", "0");

const MapKey kLightIntensity = key(L, {"_light", "light"}, "N", "300",
                                   "intensity; photons = intensity x 7500 x -point (or -spot) x -scale", "500");
const MapKey kLightColor = key(L, {"_color"}, "r g b", "1 1 1",
                               "colour, normalised so the largest channel is 1 (spawnflag 32 keeps it as given)",
                               "1 0.5 0");
const MapKey kSpawnflags = key(L, {"spawnflags"}, "N", "0",
                               "1 linear falloff, 2 no angle term (-wolf swaps both), 16 not in the light grid, "
                               "32 colour as given",
                               "1");
const MapKey kLightFade = key(L, {"fade"}, "N", "1", "linear lights: light lost per unit of distance", "2");
const MapKey kLightAngleScale = key(L, {"_anglescale"}, "N", "0", "divides the angle term (clamped to 1)", "0.5");
const MapKey kLightExtraDist =
    key(L, {"_extradist"}, "N", "-extradist", "added in quadrature to the distance (units)", "64");
const MapKey kLightFilterRadius = key(L, {"_filterradius", "_filteradius", "_filter_radius"}, "N", "0",
                                      "lightmaps blur this light's light over this radius (units)", "16");
const MapKey kLightDeviance =
    key(L, {"_deviance", "_deviation", "_jitter"}, "N", "0", "half-size of the cube _samples copies are jittered in",
        "8");
const MapKey kLightSamples =
    key(L, {"_samples"}, "N", "1", "jittered copies of the light, each with 1/N of its intensity", "4");
const MapKey kLightScale = key(L, {"scale"}, "N", "1", "multiplies the intensity", "2");
const MapKey kLightStyle = key(L, {"_style", "style"}, "0..254", "0",
                               "light style: the light gets lightmaps of its own that the engine animates with "
                               "worldspawn's _style<N>rgbGen (default a flicker)",
                               "1");
const MapKey kLightTarget =
    key(L, {"target"}, "name", "-", "makes a spot aimed at the entity with that targetname", "t");
const MapKey kSpotRadius = key(L, {"radius"}, "N", "64", "spot: cone radius at the target, plus 16 units", "128");
const MapKey kSpotSun = key(L, {"_sun"}, "0|1", "0", "a spot with _sun 1 is a sun shining along its axis");
const MapKey kSourceLight = key(L, {"_light"}, "r g b brightness", "-",
                                "Source's light: colour (0..255) and brightness (its value at 100 units)",
                                "255 128 0 200");
const MapKey kSourceAmbient = key(L, {"_ambient"}, "r g b brightness", "half the sun",
                                  "light_environment: sky light over 162 directions", "128 128 255 100");
const MapKey kConstantAttn = key(L, {"_constant_attn"}, "N", "0", "Source falloff 1 / (c + l d + q d^2): c", "2");
const MapKey kLinearAttn = key(L, {"_linear_attn"}, "N", "0", "Source falloff: l", "0.01");
const MapKey kQuadraticAttn = key(L, {"_quadratic_attn"}, "N", "0", "Source falloff: q (all zero: c = 1)", "0.0001");
const MapKey kFiftyPercentDistance =
    key(L, {"_fifty_percent_distance"}, "N", "-", "distance where the light is half its value at 0", "128");
const MapKey kZeroPercentDistance = key(L, {"_zero_percent_distance"}, "N", "-",
                                        "distance where it is 1/256 of it (with _fifty_percent_distance)", "4096");
const MapKey kHardFalloff = key(L, {"_hardfalloff"}, "0|1", "0",
                                "with _zero_percent_distance: fade to exactly zero between 0.75 d0 + 0.25 d50 and d0");
const MapKey kFalloffStart = key(L, {"_falloff_start"}, "N", "-", "start of a fade to zero (any falloff)", "100");
const MapKey kFalloffEnd = key(L, {"_falloff_end"}, "N", "-", "end of the fade to zero", "300");
const MapKey kCone = key(L, {"_cone"}, "degrees", "_inner_cone", "Source spot: outer cone angle (at most 90)", "45");
const MapKey kInnerCone = key(L, {"_inner_cone"}, "degrees", "10", "Source spot: inner cone angle", "20");
const MapKey kConeExponent =
    key(L, {"_exponent"}, "N", "0", "Source spot: exponent of the ramp between the cones", "2");
const MapKey kPitch = key(L, {"pitch"}, "degrees", "-", "Source direction: pitch, -90 looks down", "-45");
const MapKey kAngles = key(L, {"angles"}, "pitch yaw roll", "-", "Source direction (pitch +90 looks down)", "45 90 0");
const MapKey kAngle = key(L, {"angle"}, "degrees", "-", "Source direction: yaw, -1 straight up, -2 straight down", "90");
const MapKey kSunSpreadAngle =
    key(L, {"SunSpreadAngle"}, "degrees", "0", "light_environment: sun disc, 16 jittered suns", "5");

namespace {

// A shader directive's key: its spellings, what it takes, its help and its
// example come from the shader library's table, which parses it.
MapKey shaderKey(const char* name, const char* def) {
    const ShaderDirective* d = findShaderDirective(name);
    return key(S, d ? d->names : std::vector<const char*>{name}, d ? d->args : "", def, d ? d->help : "",
               d ? d->example : "");
}

}  // namespace

const MapKey kShaderSampleSize = shaderKey(directive::kLightmapSampleSize, "-");
const MapKey kShaderBacksplash = shaderKey(directive::kBacksplash, "5 23");
const MapKey kShaderPatchShadows = shaderKey(directive::kPatchShadows, "-");
const MapKey kShaderFilterRadius = shaderKey(directive::kLightmapFilterRadius, "-");
const MapKey kShaderShadeAngle = shaderKey(directive::kShadeAngle, "-");
const MapKey kShaderNoDirty = shaderKey(directive::kNoDirty, "-");
const MapKey kShaderBrightness = shaderKey(directive::kLightmapBrightness, "1");
const MapKey kShaderVertexScale = shaderKey(directive::kVertexScale, "1");
const MapKey kShaderNoVertexLight = shaderKey(directive::kNoVertexLight, "-");
const MapKey kShaderBounceScale = shaderKey(directive::kBounceScale, "1");
const MapKey kShaderBouncePatchSize = shaderKey(directive::kBouncePatchSize, "-bouncepatchsize");
const MapKey kShaderLightStyle = shaderKey(directive::kLightStyle, "0");
const MapKey kShaderStyleMarker = shaderKey(directive::kStyleMarker, "-");

const std::vector<const MapKey*>& mapKeys() {
    static const std::vector<const MapKey*> all = {
        &kWorldAmbient, &kWorldColor, &kWorldMinLight, &kWorldMinVertexLight, &kWorldMinGridLight, &kGridSize,
        &kWorldFloodlight, &kNoShaderSun, &kKeepLights,
        &kSampleSize, &kLightmapScale, &kCastShadows, &kReceiveShadows,
        &kLightIntensity, &kLightColor, &kSpawnflags, &kLightFade, &kLightAngleScale, &kLightExtraDist,
        &kLightFilterRadius, &kLightDeviance, &kLightSamples, &kLightScale, &kLightStyle, &kLightTarget, &kSpotRadius, &kSpotSun,
        &kSourceLight, &kSourceAmbient, &kConstantAttn, &kLinearAttn, &kQuadraticAttn, &kFiftyPercentDistance,
        &kZeroPercentDistance, &kHardFalloff, &kFalloffStart, &kFalloffEnd, &kCone, &kInnerCone, &kConeExponent,
        &kPitch, &kAngles, &kAngle, &kSunSpreadAngle,
        &kShaderSampleSize, &kShaderBacksplash, &kShaderPatchShadows, &kShaderFilterRadius, &kShaderShadeAngle,
        &kShaderNoDirty, &kShaderBrightness, &kShaderVertexScale, &kShaderNoVertexLight, &kShaderBounceScale,
        &kShaderBouncePatchSize, &kShaderLightStyle, &kShaderStyleMarker};
    return all;
}

const char* keyScopeName(KeyScope s) {
    switch (s) {
    case KeyScope::World: return "worldspawn";
    case KeyScope::Light: return "light";
    case KeyScope::Entity: return "entity";
    case KeyScope::Shader: return "shader";
    }
    return "";
}

std::string mapKeysText(const std::vector<const MapKey*>& keys) {
    std::string out;
    for (const MapKey* k : keys) {
        std::string names;
        for (const char* n : k->names) names += std::string(names.empty() ? "" : ", ") + "`" + n + "`";
        out += std::string(out.empty() ? "" : "; ") + keyScopeName(k->scope) + " " + names;
    }
    return out;
}

}  // namespace q3
