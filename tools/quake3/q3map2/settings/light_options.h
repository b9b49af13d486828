// The light stage's command-line settings, declared once in the table of
// light_options.cpp (setting_table.h): spellings, the map keys that set the
// same thing, kind, unit, group, help, status. The defaults are this
// struct's initialisers. Parsed values land in LightOptions; each pass
// resolves the small settings struct it reads from it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/log.h"
#include "game_profiles.h"
#include "setting_table.h"
#include "trace/trace_scene.h"

namespace q3 {

// Bounds on values whose cost grows without limit: -super N lights N x N
// sub-samples a luxel, -samples N refines N levels deep, a page of side S
// holds S x S texels.
inline constexpr int kMaxSuperSample = 16;
inline constexpr int kMaxSamples = 16;
inline constexpr int kMaxLightmapSize = 8192;

struct LightOptions {
    // Light scaling.
    float pointScale = 1, spotScale = 1, areaScale = 1, skyScale = 1;
    float scale = 1;
    float extraDist = 0;
    bool wolfLinear = false;     // -wolf: linear falloff by default
    bool fast = false, faster = false, fastGrid = false;
    bool fastBounce = false;  // -fastbounce (and -fast, -faster): -fast for q3map2's bounce lights
    bool oneSky = false;      // -onesky: any sky surface lets any shader's suns through
    bool dumpBounceLights = false;  // -dump: each bounce's lights as maps/<map>_bounce_NNN.map
    // Many lights: the light grid takes area lights through a cut of the
    // light tree, each node's bound at most this fraction of a point's light
    // (-nolighttree: every light exhaustively).
    bool lightTree = true;
    float lightTreeError = 0.01f;
    bool noFastPoint = false;
    bool debugSampleSize = false;
    // Sampling.
    int sampleSize = 16;
    float sampleScale = 1;
    int minSampleSize = 1;
    int superSample = 1;
    int samples = 1;
    bool filter = false;
    bool dark = false;
    bool patchShadows = false;
    bool notrace = false;
    bool shade = false;
    float shadeAngle = 0;
    // Dirt and floodlight.
    bool dirty = false;
    int dirtMode = 0;
    float dirtDepth = 128, dirtScale = 1, dirtGain = 1;
    bool dirtDebug = false;
    bool floodlight = false;
    bool floodlightLowQuality = false;  // -lowquality: as q3map2's, no global floodlight
    bool sunOnly = false;               // -sunonly
    bool cpma = false;                  // -cpma: lightmapped surfaces' vertexes lit directly, unshadowed
    bool extraVisNudge = false;         // -extravisnudge
    int approx = 0;                     // -approx: vertex light approximation tolerance in byte steps
    bool randomSamples = false;         // -randomsamples
    bool samplesExact = false;          // -samples +N
    // Debug colourings (output/debug_colours.h).
    bool debugSurfaces = false, debugAxis = false, debugCluster = false, debugOrigin = false, normalMap = false;
    bool debugNormals = false, debugBorder = false, debugLuxels = false, debugDeluxe = false;
    float backsplashScale = 1;          // -backsplash: default fraction scale
    std::optional<float> backsplashDistance;  // -backsplash: default distance
    int samplesSearchBox = 1;           // -samplessearchboxsize
    int rawLightmapSizeLimit = 0;       // -rawlightmapsizelimit
    // Output conversion.
    float gamma = 1, compensate = 1, exposure = 0, brightness = 1, contrast = 0, saturation = 1;
    // sRGB, as q3map2 applies it: the lightmap, vertex and grid bytes are
    // encoded last (-sRGBlight), textures' texels decoded where bounced light
    // samples them (-sRGBtex), the colours a map gives decoded before use
    // (-sRGBcolor). The game's defaults, then the switches given, in
    // q3map2's precedence (srgbSwitches, resolveSrgb).
    bool srgbLight = false, srgbTextures = false, srgbColors = false;
    bool srgbDefaults[3] = {false, false, false};
    unsigned srgbSwitches = 0;
    bool lightAngleHL = false;  // half-Lambert angle attenuation
    float vertexScale = 1;
    float gridScale = 1, gridAmbientScale = 1, gridDirectionality = 1, gridAmbientDirectionality = 0;
    bool gridFitCube = false;  // -gridfit cube: lump 15 fitted to the ambient cubes
    // Layout and files.
    int lightmapSize = 128;
    int nativeLightmapSize = 128;  // the game's page size: another writes external pages
    // -extlmhacksize: pages of another size than the game's referenced by
    // custom shaders (maps/<map>/lm_NNNN.tga in a stage of their own) rather
    // than by surface lightmap numbers, for engines without external pages.
    bool extLightmapHack = false;
    std::string shaderDir = "scripts";  // the game's shader script folder (custom shaders go there)
    bool external = false;
    bool exportLightmaps = false;  // -export: the pages as lightmap_NNNN.tga too
    bool fill = false, fillPink = false;  // -fill, -fillpink
    std::string lightmapDir;
    bool noCollapse = false;
    bool deluxe = false;
    int deluxeMode = 0;  // the game's: 1 tangent space
    bool noStyles = false;  // -nostyle, or the game's: suns, skies and surface lights static
    // -incremental: pieces of work whose inputs did not change since the last
    // run are taken from its cache (maps/<map>/lightcache, or -cachedir).
    bool incremental = false;
    std::string cacheDir;
    bool noGrid = false, noLightmaps = false, noVertex = false;
    std::optional<float> constantVertexLight;
    // Bounced light (light_bounce.h).
    int bounce = 0;                   // -bounce N: at most N bounces
    bool radiosity = false;           // -radiosity: to convergence, physical reflectivity
    float bounceScale = 1;  // -bouncescale: multiplies the mode's reflectivity scale (0.25 with -bounce, 1 with -radiosity)
    float bounceColorRatio = 1;
    bool bounceGrid = false;
    bool bounceOnly = false;
    int bouncePatchSize = 4;          // luxels per patch side
    int bounceRays = 256;             // rays per patch for the transfers
    // This build's own.
    bool hdr = false;
    double maxMemoryMiB = 0;  // -maxmemory: a memory limit of the mapper's (0: the machine's)
    bool ioq3Hdr = true;   // with hdr: ioquake3 opengl2's lm_NNNN.hdr, lightgrid.raw, vertlight.raw
    bool rnm = false;      // -rnm: basis lightmaps for bumped surfaces (implies hdr)
    bool areaVertex = false;  // -areavertex: each vertex lit over the part of its triangles it stands for
    TraceBackendKind trace = TraceBackendKind::Embree;
    // Not an option: keep every stage of the stores after the run (tests and
    // tools that compare direct light with finished light).
    bool keepLightStages = false;
    // Options the stage does not know (warned about and skipped).
    std::vector<std::string> unknown;
};

// The options -game `g` starts from: its light defaults.
LightOptions lightDefaults(const GameProfile& g);

// Every light setting, in the order help and docs show them (grouped).
const std::vector<Setting<LightOptions>>& lightSettings();

// Parses the arguments between -light and the map name. Unknown options are
// warned about (with the nearest known name) and skipped, as q3map2 does;
// known but unimplemented ones are warned about by name. Bad values and
// stray words are errors.
struct LightParseResult {
    LightOptions options;
    std::vector<std::string> errors;
};
LightParseResult parseLightOptions(const std::vector<std::string>& args, Log& log);
// The same from a game's defaults (an option given overrides them).
LightParseResult parseLightOptions(const std::vector<std::string>& args, const LightOptions& start, Log& log);

// `q3map2 -help light`: the command-line settings by group.
std::string lightOptionsHelp();

}  // namespace q3
