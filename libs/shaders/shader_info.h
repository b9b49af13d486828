// What the light stage needs to know about one shader, as parsed from a
// scripts/*.shader file (or implied for a texture without a script).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace q3 {

using Color3 = std::array<float, 3>;

// Surface parameters that change lighting or tracing.
enum SurfaceParm : uint32_t {
    ParmSky = 1u << 0,
    ParmNoLightmap = 1u << 1,
    ParmPointLight = 1u << 2,
    ParmTrans = 1u << 3,
    ParmNoDraw = 1u << 4,
    ParmNonSolid = 1u << 5,
    ParmAlphaShadow = 1u << 6,
    ParmLightFilter = 1u << 7,
    ParmFog = 1u << 8,
    ParmWater = 1u << 9,
    ParmLava = 1u << 10,
    ParmSlime = 1u << 11,
    ParmPlayerClip = 1u << 12,
    ParmStructural = 1u << 13,
    ParmDetail = 1u << 14,
    ParmAreaPortal = 1u << 15,
    ParmHint = 1u << 16,
    ParmOrigin = 1u << 17,
    ParmNoDlight = 1u << 18,
    ParmNoImpact = 1u << 19,
    ParmNoMarks = 1u << 20,
    ParmLightGrid = 1u << 21,
    ParmAntiPortal = 1u << 22,
    ParmSkip = 1u << 23,
    ParmClusterPortal = 1u << 24,
    ParmDoNotEnter = 1u << 25,
    ParmBotClip = 1u << 26,
    ParmMetalSteps = 1u << 27,
    ParmFleshSteps = 1u << 28,
    ParmNoSteps = 1u << 29,
    ParmSlick = 1u << 30,
    ParmDust = 1u << 31,
};

// Maps a surfaceparm name to its flag; 0 for names that do not matter here
// (they are still recorded in ShaderInfo::surfaceParmNames).
uint32_t surfaceParmFlag(const std::string& name);

struct SunParams {
    Color3 color{1, 1, 1};
    float intensity = 0;
    float yawDegrees = 0;
    float elevationDegrees = 0;
    float devianceDegrees = 0;  // q3map_sunExt only
    int samples = 1;
    // The shader's light filter radius (q3map_lightmapFilterRadius's second
    // value) as it stood when the sun's line was read, as q3map2 takes it.
    float filterRadius = 0;
    // The shader's light style (q3map_lightStyle) as it stood then, likewise.
    int style = 0;
    bool operator==(const SunParams&) const = default;
};

struct SkyLightParams {
    float value = 0;
    int iterations = 2;
    int horizonMin = 0, horizonMax = 90;  // elevations the dome spans, degrees
    bool sampleColor = true;              // suns coloured by the sky box in their direction
    bool operator==(const SkyLightParams&) const = default;
};

struct ShaderStage {
    std::string map;        // first map/clampMap/animMap image, "$lightmap", "$whiteimage", ...
    bool lightmapStage = false;
    bool normalMap = false;  // a normalMap/bumpMap stage (or "stage normalmap")
    bool clampMap = false;   // clampMap: no wrapping
    std::string blendFunc;  // as written, e.g. "gl_dst_color gl_zero" or "filter"
    // What the engine draws with, lower-cased, as written (empty: the default).
    std::vector<std::string> rgbGen;  // "identity", "vertex", "const ( 1 1 1 )", "wave ...", ...
    std::string alphaFunc;            // "gt0", "lt128", "ge128"
    std::string tcGen;                // "environment", "lightmap", ...
    bool operator==(const ShaderStage&) const = default;
};

struct ShaderInfo {
    std::string name;
    std::string file;  // script it came from; empty when implicit
    int line = 0;
    bool fromScript = false;

    uint32_t parms = 0;
    std::vector<std::string> surfaceParmNames;

    std::vector<SunParams> suns;
    std::vector<SkyLightParams> skyLights;
    float surfaceLight = 0;
    std::optional<Color3> lightRGB;
    std::string lightImage;
    float lightSubdivide = 999;
    std::optional<float> backsplashPercent;  // as written: percent of the light
    std::optional<float> backsplashDistance;

    std::optional<std::array<float, 3>> lightmapAxis;
    int lightmapSampleSize = 0;  // 0: not set
    float lightmapSampleOffset = 1.0f;
    float lightmapBrightness = 1.0f;
    std::optional<float> lightmapFilterRadius;
    std::optional<float> lightFilterRadius;
    float vertexScale = 1.0f;
    bool noVertexLight = false;
    bool forceSunlight = false;
    std::optional<float> bounceScale;
    std::optional<int> bouncePatchSize;  // q3map_bouncePatchSize: luxels per radiosity patch side
    bool noDirty = false;
    // q3map_lightStyle: the style its surface lights, sprites, suns and sky
    // domes light in (0 static, 1..254 animated by the engine; 255 none).
    int lightStyle = 0;
    // q3map_styleMarker (1) / q3map_styleMarker2 (2, the styled stages with
    // depthFunc equal): where q3map2 puts the stages of styled lightmaps.
    int styleMarker = 0;
    std::string normalImage;
    std::string ssbumpImage;   // q3map_ssbumpImage: a self-shadowed bump map (basis weights)
    std::optional<bool> rnm;   // q3map_rnm 0|1: bumped for -rnm or not, whatever the images say
    std::optional<float> shadeAngleDegrees;
    bool patchShadows = false;
    bool noClip = false;
    bool twoSided = false;  // cull none / cull disable / cull twosided
    bool autosprite = false;  // deformVertexes autosprite / autosprite2

    // The shader's body as q3map2 keeps it for the custom shaders it derives
    // from it (collectShaderText); empty for implicit shaders.
    std::string q3map2Text;

    std::string editorImage;    // qer_editorImage
    std::string implicitImage;  // q3map_implicitMap / implicitMask / implicitBlend
    std::vector<ShaderStage> stages;
    std::vector<std::string> skyParms;
    bool noPicmip = false;   // nopicmip: the engine keeps full-size images
    bool noMipmaps = false;  // nomipmaps

    // Every q3map_ / qer_ key seen, lower-cased, with its arguments, so later
    // stages can read keys this struct does not name yet.
    std::multimap<std::string, std::vector<std::string>> keys;

    bool has(SurfaceParm p) const { return (parms & p) != 0; }
    // Images that give this shader its colour, best first (light image,
    // implicit map, editor image, first stage map, the shader name).
    std::vector<std::string> colorImageCandidates() const;
    // The bump map: q3map_normalImage or a normalMap stage; empty when none.
    std::string normalMapPath() const;

    bool operator==(const ShaderInfo&) const = default;
};

}  // namespace q3
