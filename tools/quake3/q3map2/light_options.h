// Options of the light stage, q3map2 names and defaults, parsed into one
// struct that is handed down to every pass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/log.h"

namespace q3 {

enum class TraceBackend { Embree, Native };

struct LightOptions {
    // Light scaling.
    float pointScale = 1, spotScale = 1, areaScale = 1, skyScale = 1, bounceScale = 0.25f;
    float scale = 1;
    float extraDist = 0;
    bool wolfLinear = false;     // -wolf: linear falloff by default
    bool fast = false, faster = false, fastGrid = false, fastBounce = false;
    bool noFastPoint = false;
    bool oneSky = false;
    bool debugSampleSize = false;
    // Sampling.
    int sampleSize = 16;
    float sampleScale = 1;
    int minSampleSize = 1;
    int superSample = 1;
    int samples = 1;
    int samplesSearchBoxSize = 1;
    bool randomSamples = false;
    bool filter = false;
    bool dark = false;
    bool patchShadows = false;
    bool notrace = false;
    bool shade = false;
    float shadeAngle = 0;
    float approx = 0;
    // Dirt and floodlight.
    bool dirty = false;
    int dirtMode = 0;
    float dirtDepth = 128, dirtScale = 1, dirtGain = 1;
    bool dirtDebug = false;
    bool floodlight = false;
    bool lowQuality = false;
    // Output conversion.
    float gamma = 1, compensate = 1, exposure = 0, brightness = 1, contrast = 0, saturation = 1;
    bool srgbLight = false, srgbTex = false, srgbColor = false;
    float vertexScale = 1;
    float gridScale = 1, gridAmbientScale = 1, gridDirectionality = 1, gridAmbientDirectionality = 0;
    // Layout and files.
    int lightmapSize = 128;
    bool external = false;
    std::string lightmapDir;
    bool noCollapse = false;
    bool deluxe = false;
    int deluxeMode = 0;
    bool noGrid = false, noLightmaps = false, noVertex = false;
    std::optional<float> constantVertexLight;
    bool noStyles = false;
    // Bounce (radiosity), later work.
    int bounce = 0;
    bool bounceOnly = false, bounceGrid = false;
    // Source-style features from the brief.
    bool hdr = false, rnm = false, radiosity = false;
    bool ioq3Hdr = false;  // also write ioquake3's maps/<map>/lm_NNNN.hdr
    TraceBackend trace = TraceBackend::Embree;
    // Everything the user gave that this build accepts but does not act on.
    std::vector<std::string> notSupported;
    // Options the stage does not know (warned about and skipped).
    std::vector<std::string> unknown;
};

enum class OptionStatus { Implemented, NotSupportedYet, Ignored };

// Parses the arguments between -light and the map name. Unknown options are
// warned about (with the nearest known name) and skipped, as q3map2 does;
// known but unimplemented ones are listed in LightOptions::notSupported and
// warned about by name. Bad values and stray words are errors.
struct LightParseResult {
    LightOptions options;
    std::vector<std::string> errors;
};
LightParseResult parseLightOptions(const std::vector<std::string>& args, Log& log);

// One line per option for -help light.
std::string lightOptionsHelp();

}  // namespace q3
