#include "light_options.h"

#include <functional>

#include "common/strings.h"

namespace q3 {

namespace {

using Args = std::vector<std::string>;
using Apply = std::function<void(LightOptions&, const Args&)>;

struct OptionSpec {
    std::vector<const char*> names;
    int args;  // fixed count; -1: one optional numeric argument
    OptionStatus status;
    const char* help;
    Apply apply;
};

float f(const Args& a, size_t i) { return float(*parseNumber(a[i])); }
int n(const Args& a, size_t i) { return int(*parseNumber(a[i])); }

#define SET_FLOAT(field) [](LightOptions& o, const Args& a) { o.field = f(a, 0); }
#define SET_INT(field) [](LightOptions& o, const Args& a) { o.field = n(a, 0); }
#define SET_TRUE(field) [](LightOptions& o, const Args&) { o.field = true; }
#define SET_FALSE(field) [](LightOptions& o, const Args&) { o.field = false; }

constexpr OptionStatus Impl = OptionStatus::Implemented;
constexpr OptionStatus NotYet = OptionStatus::NotSupportedYet;
constexpr OptionStatus Ignore = OptionStatus::Ignored;

// Every option of q3map2's light stage help, plus this build's own.
const std::vector<OptionSpec>& specs() {
    static const std::vector<OptionSpec> table = {
        {{"-approx"}, 1, NotYet, "vertex light approximation tolerance", SET_FLOAT(approx)},
        {{"-areascale", "-area"}, 1, Impl, "scale area lights", SET_FLOAT(areaScale)},
        {{"-backsplash"}, 2, NotYet, "area light backsplash scale and distance", nullptr},
        {{"-border"}, 0, NotYet, "red lightmap borders for debugging", nullptr},
        {{"-bouncecolorratio"}, 1, NotYet, "texture colouring of bounced light", nullptr},
        {{"-bouncegrid"}, 0, NotYet, "radiosity on the light grid", SET_TRUE(bounceGrid)},
        {{"-bounceonly"}, 0, NotYet, "only compute radiosity", SET_TRUE(bounceOnly)},
        {{"-bouncescale"}, 1, NotYet, "scale radiosity", SET_FLOAT(bounceScale)},
        {{"-bounce"}, 1, NotYet, "number of radiosity bounces", SET_INT(bounce)},
        {{"-brightness"}, 1, Impl, "lightmap brightness factor", SET_FLOAT(brightness)},
        {{"-cheapgrid"}, 0, NotYet, "cheap light grid", nullptr},
        {{"-cheap"}, 0, NotYet, "stop vertex light at white", nullptr},
        {{"-compensate"}, 1, Impl, "lightmap compensate divisor", SET_FLOAT(compensate)},
        {{"-contrast"}, 1, Impl, "lighting contrast -255..255", SET_FLOAT(contrast)},
        {{"-cpma"}, 0, NotYet, "CPMA vertex lighting", nullptr},
        {{"-custinfoparms"}, 0, NotYet, "read scripts/custinfoparms.txt", nullptr},
        {{"-dark"}, 0, Impl, "darken lightmap seams", SET_TRUE(dark)},
        {{"-debugaxis"}, 0, NotYet, "debug: colour by lightmap axis", nullptr},
        {{"-debugcluster"}, 0, NotYet, "debug: colour by cluster", nullptr},
        {{"-debugdeluxe"}, 0, NotYet, "debug: show deluxemaps", nullptr},
        {{"-debugnormals"}, 0, NotYet, "debug: colour by normal", nullptr},
        {{"-debugorigin"}, 0, NotYet, "debug: colour by luxel origin", nullptr},
        {{"-debugsamplesize"}, 0, Impl, "print every sample size warning", SET_TRUE(debugSampleSize)},
        {{"-debugsurfaces", "-debugsurface"}, 0, NotYet, "debug: colour by surface", nullptr},
        {{"-debug"}, 0, NotYet, "debug: mark lightmaps by cluster", nullptr},
        {{"-deluxemode"}, 1, NotYet, "0 world-space, 1 tangent-space deluxemaps", SET_INT(deluxeMode)},
        {{"-deluxe", "-deluxemap"}, 0, Impl, "write deluxemaps", SET_TRUE(deluxe)},
        {{"-dirtdebug", "-debugdirt"}, 0, Impl, "store dirt as the lightmap", SET_TRUE(dirtDebug)},
        {{"-dirtdepth"}, 1, Impl, "dirt depth", SET_FLOAT(dirtDepth)},
        {{"-dirtgain"}, 1, Impl, "dirt exponent", SET_FLOAT(dirtGain)},
        {{"-dirtmode"}, 1, Impl, "0 ordered, 1 random dirt directions", SET_INT(dirtMode)},
        {{"-dirtscale"}, 1, Impl, "dirt scale", SET_FLOAT(dirtScale)},
        {{"-dirty"}, 0, Impl, "ambient occlusion (dirtmapping)", SET_TRUE(dirty)},
        {{"-dump"}, 0, NotYet, "dump radiosity as prefabs", nullptr},
        {{"-export"}, 0, NotYet, "export lightmaps when done", nullptr},
        {{"-exposure"}, 1, Impl, "lightmap exposure", SET_FLOAT(exposure)},
        {{"-external"}, 0, Impl, "external lightmaps", SET_TRUE(external)},
        {{"-extlmhacksize"}, -1, NotYet, "external lightmap shader hack", nullptr},
        {{"-extradist"}, 1, Impl, "extra light distance", SET_FLOAT(extraDist)},
        {{"-extravisnudge"}, 0, NotYet, "nudge luxels to a better cluster", nullptr},
        {{"-fastbounce"}, 0, NotYet, "-fast style radiosity", SET_TRUE(fastBounce)},
        {{"-faster"}, 0, Impl, "faster falloff, implies -fast",
         [](LightOptions& o, const Args&) { o.faster = o.fast = true; }},
        {{"-fastgrid"}, 0, Impl, "-fast style light grid", SET_TRUE(fastGrid)},
        {{"-fast"}, 0, Impl, "ignore tiny light contributions", SET_TRUE(fast)},
        {{"-fill"}, 0, NotYet, "fill unused lightmap texels", nullptr},
        {{"-fillpink"}, 0, NotYet, "fill unused lightmap texels pink", nullptr},
        {{"-filter"}, 0, Impl, "filter every light over one luxel (no -samples refinement then)", SET_TRUE(filter)},
        {{"-floodlight"}, 0, Impl, "floodlight", SET_TRUE(floodlight)},
        {{"-gamma"}, 1, Impl, "lightmap gamma", SET_FLOAT(gamma)},
        {{"-gridambientdirectionality"}, 1, Impl, "grid ambient directionality",
         SET_FLOAT(gridAmbientDirectionality)},
        {{"-gridambientscale"}, 1, Impl, "grid ambient scale", SET_FLOAT(gridAmbientScale)},
        {{"-griddirectionality"}, 1, Impl, "grid directionality", SET_FLOAT(gridDirectionality)},
        {{"-gridscale"}, 1, Impl, "grid scale", SET_FLOAT(gridScale)},
        {{"-lightanglehl"}, 1, NotYet, "half-Lambert angle attenuation", nullptr},
        {{"-lightmapdir"}, 1, Impl, "directory of external lightmaps",
         [](LightOptions& o, const Args& a) { o.lightmapDir = a[0]; }},
        {{"-lightmapsearchblocksize"}, 1, Ignore, "restricted lightmap search block size", nullptr},
        {{"-lightmapsearchpower"}, 1, Ignore, "restricted lightmap search power", nullptr},
        {{"-lightmapsize"}, 1, Impl, "lightmap page size (power of two)", SET_INT(lightmapSize)},
        {{"-lomem"}, 0, Ignore, "low memory mode", nullptr},
        {{"-lowquality"}, 0, NotYet, "low quality floodlight", SET_TRUE(lowQuality)},
        {{"-minsamplesize"}, 1, Impl, "minimum sample size", SET_INT(minSampleSize)},
        {{"-nobouncestore"}, 0, Ignore, "do not store files between bounces", nullptr},
        {{"-nocollapse"}, 0, Impl, "do not share identical lightmaps", SET_TRUE(noCollapse)},
        {{"-nodeluxe", "-nodeluxemap"}, 0, Impl, "no deluxemaps", SET_FALSE(deluxe)},
        {{"-nofastpoint"}, 0, Impl, "no fast point lights", SET_TRUE(noFastPoint)},
        {{"-nogrid"}, 0, Impl, "skip the light grid", SET_TRUE(noGrid)},
        {{"-nolightmapsearch"}, 0, Ignore, "no packing search", nullptr},
        {{"-nolm"}, 0, Impl, "skip lightmaps", SET_TRUE(noLightmaps)},
        {{"-normalmap"}, 0, NotYet, "debug: colour by normal", nullptr},
        {{"-nosRGB"}, 0, Impl, "linear colours, textures and lightmaps",
         [](LightOptions& o, const Args&) { o.srgbLight = o.srgbTex = o.srgbColor = false; }},
        {{"-nosRGBcolor"}, 0, NotYet, "linear light colours", SET_FALSE(srgbColor)},
        {{"-nosRGBlight"}, 0, Impl, "linear lightmaps", SET_FALSE(srgbLight)},
        {{"-nosRGBtex"}, 0, NotYet, "linear textures", SET_FALSE(srgbTex)},
        {{"-nostyle", "-nostyles"}, 0, NotYet, "no light styles", SET_TRUE(noStyles)},
        {{"-nosurf"}, 0, Ignore, "trace against BSP nodes only", nullptr},
        {{"-notrace"}, 0, Impl, "no shadows", SET_TRUE(notrace)},
        {{"-novertex"}, -1, Impl, "no vertex light, or a constant value",
         [](LightOptions& o, const Args& a) {
             o.noVertex = true;
             if (!a.empty()) o.constantVertexLight = f(a, 0);
         }},
        {{"-onesky"}, 0, Impl, "every sky emits every sun", SET_TRUE(oneSky)},
        {{"-patchshadows"}, 0, Impl, "patches cast shadows", SET_TRUE(patchShadows)},
        {{"-pointscale", "-point"}, 1, Impl, "scale point and spot lights",
         [](LightOptions& o, const Args& a) { o.pointScale = o.spotScale = f(a, 0); }},
        {{"-q3"}, 0, NotYet, "inverse-square falloff by default", SET_FALSE(wolfLinear)},
        {{"-randomsamples"}, 0, NotYet, "random lightmap sampling", SET_TRUE(randomSamples)},
        {{"-rawlightmapsizelimit"}, 1, NotYet, "maximum raw lightmap resolution", nullptr},
        {{"-samplescale"}, 1, Impl, "scale every sample size", SET_FLOAT(sampleScale)},
        {{"-samplesize"}, 1, Impl, "default sample size", SET_INT(sampleSize)},
        {{"-samplessearchboxsize"}, 1, NotYet, "adaptive supersampling search box",
         SET_INT(samplesSearchBoxSize)},
        {{"-samples"}, 1, Impl, "adaptive supersampling of unfiltered lights at their shadow edges", SET_INT(samples)},
        {{"-saturation"}, 1, Impl, "lighting saturation", SET_FLOAT(saturation)},
        {{"-scale"}, 1, Impl, "scale every light", SET_FLOAT(scale)},
        {{"-shadeangle"}, 1, Impl, "phong shading angle",
         [](LightOptions& o, const Args& a) {
             o.shade = true;
             o.shadeAngle = f(a, 0);
         }},
        {{"-shade"}, 0, Impl, "phong shading at the default angle", SET_TRUE(shade)},
        {{"-skyscale", "-sky"}, 1, Impl, "scale sky and sun light", SET_FLOAT(skyScale)},
        {{"-slowallocate"}, 0, Ignore, "old lightmap packing", nullptr},
        {{"-sphericalscale", "-spherical"}, 1, Impl, "scale point lights", SET_FLOAT(pointScale)},
        {{"-spotscale", "-spot"}, 1, Impl, "scale spot lights", SET_FLOAT(spotScale)},
        {{"-sRGB"}, 0, Impl, "sRGB colours, textures and lightmaps",
         [](LightOptions& o, const Args&) { o.srgbLight = o.srgbTex = o.srgbColor = true; }},
        {{"-sRGBcolor"}, 0, NotYet, "sRGB light colours", SET_TRUE(srgbColor)},
        {{"-sRGBlight"}, 0, Impl, "sRGB lightmaps", SET_TRUE(srgbLight)},
        {{"-sRGBtex"}, 0, NotYet, "sRGB textures", SET_TRUE(srgbTex)},
        {{"-style", "-styles"}, 0, NotYet, "light styles", SET_FALSE(noStyles)},
        {{"-sunonly"}, 0, NotYet, "only sun light", nullptr},
        {{"-super", "-supersample"}, 1, Impl, "ordered supersampling", SET_INT(superSample)},
        {{"-thresh"}, 1, Ignore, "triangle subdivision threshold", nullptr},
        {{"-trianglecheck"}, 0, Ignore, "luxel triangle check", nullptr},
        {{"-trisoup"}, 0, Ignore, "brush faces as triangle soup", nullptr},
        {{"-vertexscale"}, 1, Impl, "scale vertex light", SET_FLOAT(vertexScale)},
        {{"-wolf"}, 0, Impl, "linear falloff by default", SET_TRUE(wolfLinear)},
        // This build's own options.
        {{"-hdr"}, 0, Impl, "write HDR lightmaps (OpenEXR, RGBE32) and HDR vertex/grid sidecars", SET_TRUE(hdr)},
        {{"-ioq3hdr"}, 0, Impl, "with -hdr, also ioquake3 opengl2 lm_NNNN.hdr files",
         [](LightOptions& o, const Args&) { o.hdr = o.ioq3Hdr = true; }},
        {{"-rnm"}, 0, NotYet, "radiosity normal mapping", SET_TRUE(rnm)},
        {{"-radiosity"}, 0, NotYet, "patch-based progressive radiosity", SET_TRUE(radiosity)},
        {{"-trace"}, 1, Impl, "tracer: embree (default) or native", nullptr},
    };
    return table;
}

const OptionSpec* findSpec(const std::string& arg) {
    for (const OptionSpec& s : specs())
        for (const char* nm : s.names)
            if (iequals(arg, nm)) return &s;
    return nullptr;
}

std::string nearestOption(const std::string& arg) {
    std::string best;
    size_t bestD = 4;
    for (const OptionSpec& s : specs())
        for (const char* nm : s.names) {
            size_t d = editDistance(arg, nm);
            if (d < bestD) {
                bestD = d;
                best = nm;
            }
        }
    return best;
}

}  // namespace

LightParseResult parseLightOptions(const std::vector<std::string>& args, Log& log) {
    LightParseResult r;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const OptionSpec* spec = findSpec(arg);
        if (arg.empty() || arg[0] != '-') {
            r.errors.push_back(format("\"%s\" is not a light option: -light takes one map, the last argument",
                                      arg.c_str()));
            continue;
        }
        if (!spec) {
            // As q3map2 does: an option this stage does not know is named and
            // skipped, so replayed command lines still run.
            std::string near = nearestOption(arg);
            log.warning(format("unknown light option \"%s\" ignored%s", arg.c_str(),
                               near.empty() ? "" : format(" (did you mean %s?)", near.c_str()).c_str()));
            r.options.unknown.push_back(arg);
            // Its values belong to it; do not report each as another unknown option.
            while (i + 1 < args.size() && parseNumber(args[i + 1])) ++i;
            continue;
        }
        Args values;
        if (spec->args == -1) {
            if (i + 1 < args.size() && parseNumber(args[i + 1])) values.push_back(args[++i]);
        } else {
            for (int k = 0; k < spec->args; ++k) {
                if (i + 1 >= args.size()) {
                    r.errors.push_back(format("option %s needs %d argument%s", arg.c_str(), spec->args,
                                              spec->args == 1 ? "" : "s"));
                    break;
                }
                values.push_back(args[++i]);
            }
            if (int(values.size()) != spec->args) continue;
        }
        if (iequals(arg, "-trace")) {
            if (iequals(values[0], "embree")) r.options.trace = TraceBackend::Embree;
            else if (iequals(values[0], "native") || iequals(values[0], "bvh")) r.options.trace = TraceBackend::Native;
            else r.errors.push_back(format("-trace takes embree or native, not \"%s\"", values[0].c_str()));
            continue;
        }
        bool numeric = true;
        for (const std::string& v : values)
            if (!parseNumber(v) && !iequals(arg, "-lightmapdir")) numeric = false;
        if (!numeric) {
            r.errors.push_back(format("option %s: \"%s\" is not a number", arg.c_str(), values[0].c_str()));
            continue;
        }
        if (spec->apply) spec->apply(r.options, values);
        if (spec->status == OptionStatus::NotSupportedYet) {
            r.options.notSupported.push_back(arg);
            log.warning(format("option %s is not supported yet; ignored", arg.c_str()));
        } else if (spec->status == OptionStatus::Ignored) {
            log.info(format("option %s has no effect in this light stage (accepted for compatibility)",
                            arg.c_str()));
        }
    }
    return r;
}

std::string lightOptionsHelp() {
    std::string s = "Light stage: q3map2 [common options] -light [options] <map.bsp|map.map>\n";
    for (const OptionSpec& spec : specs()) {
        std::string names;
        for (const char* nm : spec.names) names += (names.empty() ? "" : ", ") + std::string(nm);
        if (spec.args > 0) names += spec.args == 1 ? " <N>" : " <N N>";
        if (spec.args < 0) names += " [N]";
        const char* tag = spec.status == OptionStatus::NotSupportedYet ? " (not supported yet)"
                          : spec.status == OptionStatus::Ignored       ? " (accepted, no effect)"
                                                                       : "";
        s += format("  %-34s %s%s\n", names.c_str(), spec.help, tag);
    }
    return s;
}

}  // namespace q3
