#include "light_options.h"

#include <functional>

#include "common/strings.h"

namespace q3 {

namespace {

using Args = std::vector<std::string>;
using Apply = std::function<void(LightOptions&, const Args&)>;

float f(const Args& a, size_t i) { return float(*parseNumber(a[i])); }
int n(const Args& a, size_t i) { return int(*parseNumber(a[i])); }

#define SET_FLOAT(field) [](LightOptions& o, const Args& a) { o.field = f(a, 0); }
#define SET_INT(field) [](LightOptions& o, const Args& a) { o.field = n(a, 0); }
#define SET_TRUE(field) [](LightOptions& o, const Args&) { o.field = true; }
#define SET_FALSE(field) [](LightOptions& o, const Args&) { o.field = false; }

constexpr OptionStatus Impl = OptionStatus::Implemented;
constexpr OptionStatus NotYet = OptionStatus::NotSupportedYet;
constexpr OptionStatus Ignore = OptionStatus::Ignored;
constexpr SettingKind Flag = SettingKind::Flag, Num = SettingKind::Number, Two = SettingKind::TwoNumbers,
                      OptNum = SettingKind::OptionalNumber, Word = SettingKind::Word;

// A setting under construction: S(...) then .world(), .entity(), .shader().
struct S : Setting {
    S(const char* group_, std::vector<const char*> opts, SettingKind k, const char* def, const char* unit_,
      const char* help_, Apply a = nullptr, OptionStatus st = Impl) {
        group = group_;
        options = std::move(opts);
        kind = k;
        defaultText = def;
        unit = unit_;
        help = help_;
        apply = std::move(a);
        status = st;
    }
    S& world(std::vector<const char*> k) { return worldKeys = std::move(k), *this; }
    S& entity(std::vector<const char*> k) { return entityKeys = std::move(k), *this; }
    S& shader(std::vector<const char*> k) { return shaderKeys = std::move(k), *this; }
};

const char* const kScale = "Light scaling";
const char* const kQuality = "Speed and quality";
const char* const kSampling = "Lightmap sampling";
const char* const kDirt = "Dirt and floodlight";
const char* const kColour = "Colour of the output";
const char* const kGrid = "Light grid and vertex light";
const char* const kFiles = "Lightmaps and files";
const char* const kBounce = "Bounced light";
const char* const kWorld = "World light (keys only)";
const char* const kDebug = "Debugging";
const char* const kOwn = "This build";

std::vector<Setting> buildTable() {
    std::vector<Setting> t;
    auto add = [&](const S& s) { t.push_back(s); };
    // Light scaling.
    add(S(kScale, {"-scale"}, Num, "1", "factor", "scale every light", SET_FLOAT(scale)));
    add(S(kScale, {"-pointscale", "-point"}, Num, "1", "factor", "scale point and spot lights",
          [](LightOptions& o, const Args& a) { o.pointScale = o.spotScale = f(a, 0); }));
    add(S(kScale, {"-sphericalscale", "-spherical"}, Num, "1", "factor", "scale point lights", SET_FLOAT(pointScale)));
    add(S(kScale, {"-spotscale", "-spot"}, Num, "1", "factor", "scale spot lights", SET_FLOAT(spotScale)));
    add(S(kScale, {"-areascale", "-area"}, Num, "1", "factor", "scale area (surface) lights", SET_FLOAT(areaScale)));
    add(S(kScale, {"-skyscale", "-sky"}, Num, "1", "factor", "scale sun and sky light", SET_FLOAT(skyScale)));
    add(S(kScale, {"-extradist"}, Num, "0", "units", "extra distance added to every light's falloff",
          SET_FLOAT(extraDist))
            .entity({"_extradist"}));
    add(S(kScale, {"-wolf"}, Flag, "off", "", "linear falloff for lights by default (Wolfenstein)", SET_TRUE(wolfLinear)));
    add(S(kScale, {"-q3"}, Flag, "on", "", "inverse-square falloff by default", SET_FALSE(wolfLinear)));
    add(S(kScale, {"-backsplash"}, Two, "1 -999", "factor, units",
          "scale every area light's backsplash, and set its distance", nullptr, NotYet));
    add(S(kScale, {}, Word, "5 23", "percent, units",
          "an area light's backsplash: that part of its light again, from that far in front of it")
            .shader({"q3map_backsplash"}));
    add(S(kScale, {"-lightanglehl"}, Num, "0", "", "half-Lambert angle attenuation", nullptr, NotYet));
    // Speed and quality.
    add(S(kQuality, {"-fast"}, Flag, "off", "", "drop light contributions below each light's falloff tolerance",
          SET_TRUE(fast)));
    add(S(kQuality, {"-faster"}, Flag, "off", "", "area lights as points (no form factor); implies -fast",
          [](LightOptions& o, const Args&) { o.faster = o.fast = true; }));
    add(S(kQuality, {"-fastgrid"}, Flag, "off", "", "-fast for the light grid", SET_TRUE(fastGrid)));
    add(S(kQuality, {"-nolighttree"}, Flag, "off", "",
          "light the grid and luxels with every area light exhaustively, not through cuts of the light tree",
          SET_FALSE(lightTree)));
    add(S(kQuality, {"-lighttreeerror"}, Num, "0.01", "fraction",
          "a light tree node is split while the bound of its light passes this fraction of a grid point's light, half of it for luxels and vertexes (0: exact)",
          SET_FLOAT(lightTreeError)));
    add(S(kQuality, {"-nofastpoint"}, Flag, "off", "", "point lights are not culled by falloff", SET_TRUE(noFastPoint)));
    add(S(kQuality, {"-notrace"}, Flag, "off", "", "no shadows", SET_TRUE(notrace)));
    add(S(kQuality, {"-patchshadows"}, Flag, "off", "", "patches cast shadows", SET_TRUE(patchShadows))
            .shader({"q3map_patchShadows"}));
    add(S(kQuality, {"-onesky"}, Flag, "off", "", "every sky surface emits every sun (always so, as in q3map2)", nullptr,
          Ignore));
    add(S(kQuality, {"-cheap"}, Flag, "off", "", "stop vertex light at white", nullptr, NotYet));
    add(S(kQuality, {"-cheapgrid"}, Flag, "off", "", "cheap light grid", nullptr, NotYet));
    add(S(kQuality, {"-lomem"}, Flag, "off", "", "low memory mode", nullptr, Ignore));
    add(S(kQuality, {"-nosurf"}, Flag, "off", "", "trace against BSP nodes only", nullptr, Ignore));
    add(S(kQuality, {"-thresh"}, Num, "1", "", "triangle subdivision threshold", nullptr, Ignore));
    add(S(kQuality, {"-trianglecheck"}, Flag, "off", "", "luxel triangle check", nullptr, Ignore));
    add(S(kQuality, {"-trisoup"}, Flag, "off", "", "brush faces as triangle soup", nullptr, Ignore));
    // Lightmap sampling.
    add(S(kSampling, {"-samplesize"}, Num, "16", "units per luxel", "lightmap sample size of every surface",
          SET_INT(sampleSize))
            .world({"_lightmapsamplesize", "_samplesize", "_ss"})
            .entity({"_lightmapsamplesize", "_samplesize", "_ss"})
            .shader({"q3map_lightmapSampleSize"}));
    add(S(kSampling, {"-samplescale"}, Num, "1", "factor", "scale every sample size", SET_FLOAT(sampleScale))
            .entity({"_lightmapscale", "_ls"}));
    add(S(kSampling, {"-minsamplesize"}, Num, "1", "units per luxel", "smallest sample size", SET_INT(minSampleSize)));
    add(S(kSampling, {"-super", "-supersample"}, Num, "1", "samples per axis",
          "ordered supersampling: N x N samples per luxel", SET_INT(superSample)));
    add(S(kSampling, {"-samples"}, Num, "1", "levels",
          "adaptive supersampling of unfiltered lights at their shadow edges", SET_INT(samples)));
    add(S(kSampling, {"-filter"}, Flag, "off", "",
          "filter every light over one luxel (no -samples refinement then); a light's radius is the larger of "
          "its own and its lightmap shader's, in units", SET_TRUE(filter))
            .entity({"_filterradius", "_filteradius", "_filter_radius"})
            .shader({"q3map_lightmapFilterRadius"}));
    add(S(kSampling, {"-dark"}, Flag, "off", "", "darken lightmap seams towards the ambient light", SET_TRUE(dark)));
    add(S(kSampling, {"-shade"}, Flag, "off", "", "phong shading at 80 degrees", SET_TRUE(shade)));
    add(S(kSampling, {"-shadeangle"}, Num, "0", "degrees", "phong shading angle",
          [](LightOptions& o, const Args& a) {
              o.shade = true;
              o.shadeAngle = f(a, 0);
          })
            .shader({"q3map_shadeAngle"}));
    add(S(kSampling, {"-samplessearchboxsize"}, Num, "1", "luxels", "adaptive supersampling search box", nullptr,
          NotYet));
    add(S(kSampling, {"-randomsamples"}, Flag, "off", "", "random lightmap sampling", nullptr, NotYet));
    add(S(kSampling, {"-approx"}, Num, "0", "", "vertex light approximation tolerance", nullptr, NotYet));
    add(S(kSampling, {"-extravisnudge"}, Flag, "off", "", "nudge luxels to a better cluster", nullptr, NotYet));
    add(S(kSampling, {"-rawlightmapsizelimit"}, Num, "0", "luxels", "largest raw lightmap", nullptr, NotYet));
    // Dirt and floodlight.
    add(S(kDirt, {"-dirty"}, Flag, "off", "", "ambient occlusion (dirtmapping)", SET_TRUE(dirty))
            .shader({"q3map_noDirty (off for one shader)"}));
    add(S(kDirt, {"-dirtmode"}, Num, "0", "", "0 ordered, 1 random dirt directions", SET_INT(dirtMode)));
    add(S(kDirt, {"-dirtdepth"}, Num, "128", "units", "how far dirt rays look", SET_FLOAT(dirtDepth)));
    add(S(kDirt, {"-dirtscale"}, Num, "1", "factor", "dirt strength", SET_FLOAT(dirtScale)));
    add(S(kDirt, {"-dirtgain"}, Num, "1", "exponent", "dirt exponent", SET_FLOAT(dirtGain)));
    add(S(kDirt, {"-floodlight"}, Flag, "off", "",
          "light that brightens open areas (worldspawn _floodlight: r g b distance intensity)", SET_TRUE(floodlight))
            .world({"_floodlight"}));
    add(S(kDirt, {"-lowquality"}, Flag, "off", "", "low quality floodlight", nullptr, NotYet));
    // Colour of the output.
    add(S(kColour, {"-gamma"}, Num, "1", "exponent", "lightmap gamma", SET_FLOAT(gamma)));
    add(S(kColour, {"-compensate"}, Num, "1", "divisor", "lightmap compensate", SET_FLOAT(compensate)));
    add(S(kColour, {"-exposure"}, Num, "0", "", "soft clamp: 255 (1 - exp(-v / exposure)); 0 clamps hard",
          SET_FLOAT(exposure)));
    add(S(kColour, {"-brightness"}, Num, "1", "factor", "lightmap brightness", SET_FLOAT(brightness))
            .shader({"q3map_lightmapBrightness"}));
    add(S(kColour, {"-contrast"}, Num, "0", "-255..255", "lighting contrast", SET_FLOAT(contrast)));
    add(S(kColour, {"-saturation"}, Num, "1", "factor", "lighting saturation", SET_FLOAT(saturation)));
    add(S(kColour, {"-sRGB"}, Flag, "off", "", "sRGB colours, textures and lightmaps", SET_TRUE(srgbLight)));
    add(S(kColour, {"-nosRGB"}, Flag, "on", "", "linear colours, textures and lightmaps", SET_FALSE(srgbLight)));
    add(S(kColour, {"-sRGBlight"}, Flag, "off", "", "sRGB lightmaps", SET_TRUE(srgbLight)));
    add(S(kColour, {"-nosRGBlight"}, Flag, "on", "", "linear lightmaps", SET_FALSE(srgbLight)));
    add(S(kColour, {"-sRGBcolor"}, Flag, "off", "", "sRGB light colours", nullptr, NotYet));
    add(S(kColour, {"-nosRGBcolor"}, Flag, "on", "", "linear light colours", nullptr, NotYet));
    add(S(kColour, {"-sRGBtex"}, Flag, "off", "", "sRGB textures", nullptr, NotYet));
    add(S(kColour, {"-nosRGBtex"}, Flag, "on", "", "linear textures", nullptr, NotYet));
    // Light grid and vertex light.
    add(S(kGrid, {"-nogrid"}, Flag, "off", "", "skip the light grid (lump 15 is kept as it was)", SET_TRUE(noGrid)));
    add(S(kGrid, {"-gridscale"}, Num, "1", "factor", "scale the grid's light", SET_FLOAT(gridScale)));
    add(S(kGrid, {"-gridambientscale"}, Num, "1", "factor", "scale the grid's ambient light", SET_FLOAT(gridAmbientScale)));
    add(S(kGrid, {"-griddirectionality"}, Num, "1", "0..1", "how much directed light the grid keeps",
          SET_FLOAT(gridDirectionality)));
    add(S(kGrid, {"-gridambientdirectionality"}, Num, "0", "0..1", "how much of the ambient is directed",
          SET_FLOAT(gridAmbientDirectionality)));
    add(S(kGrid, {"(gridsize)"}, Word, "64 64 128", "units", "grid cell size (grown to stay under 1,048,576 cells)")
            .world({"gridsize"}));
    add(S(kGrid, {"-vertexscale"}, Num, "1", "factor", "scale vertex light", SET_FLOAT(vertexScale))
            .shader({"q3map_vertexScale"}));
    add(S(kGrid, {"-novertex"}, OptNum, "off", "0..1", "no vertex light, or this constant on vertex-lit surfaces",
          [](LightOptions& o, const Args& a) {
              o.noVertex = true;
              if (!a.empty()) o.constantVertexLight = f(a, 0);
          })
            .shader({"q3map_noVertexLight (keep the colours for one shader)"}));
    // Lightmaps and files.
    add(S(kFiles, {"-nolm"}, Flag, "off", "", "no lightmaps: every surface vertex lit", SET_TRUE(noLightmaps)));
    add(S(kFiles, {"-lightmapsize"}, Num, "128", "luxels", "page size (power of two); any other than 128 writes "
          "external pages", SET_INT(lightmapSize)));
    add(S(kFiles, {"-external"}, Flag, "off", "", "lightmaps as maps/<map>/lm_NNNN.tga, lump 14 empty",
          SET_TRUE(external)));
    add(S(kFiles, {"-lightmapdir"}, Word, "maps/<map>", "folder", "where external lightmaps go",
          [](LightOptions& o, const Args& a) { o.lightmapDir = a[0]; }));
    add(S(kFiles, {"-deluxe", "-deluxemap"}, Flag, "off", "", "deluxe maps (light directions) after each page",
          SET_TRUE(deluxe)));
    add(S(kFiles, {"-nodeluxe", "-nodeluxemap"}, Flag, "on", "", "no deluxe maps", SET_FALSE(deluxe)));
    add(S(kFiles, {"-deluxemode"}, Num, "0", "", "0 world-space, 1 tangent-space deluxe maps", nullptr, NotYet));
    add(S(kFiles, {"-nocollapse"}, Flag, "off", "", "do not share identical lightmaps or give those of at most 2 x 2 luxels one colour", SET_TRUE(noCollapse)));
    add(S(kFiles, {"-style", "-styles"}, Flag, "on", "", "light styles", nullptr, NotYet));
    add(S(kFiles, {"-nostyle", "-nostyles"}, Flag, "off", "", "no light styles", nullptr, NotYet));
    add(S(kFiles, {"-extlmhacksize"}, OptNum, "off", "", "external lightmap shader hack", nullptr, NotYet));
    add(S(kFiles, {"-export"}, Flag, "off", "", "export lightmaps when done", nullptr, NotYet));
    add(S(kFiles, {"-fill"}, Flag, "off", "", "fill unused lightmap texels", nullptr, NotYet));
    add(S(kFiles, {"-fillpink"}, Flag, "off", "", "fill unused lightmap texels pink", nullptr, NotYet));
    add(S(kFiles, {"-lightmapsearchblocksize"}, Num, "0", "", "restricted lightmap search block size", nullptr, Ignore));
    add(S(kFiles, {"-lightmapsearchpower"}, Num, "0", "", "restricted lightmap search power", nullptr, Ignore));
    add(S(kFiles, {"-nolightmapsearch"}, Flag, "off", "", "no packing search", nullptr, Ignore));
    add(S(kFiles, {"-slowallocate"}, Flag, "off", "", "old lightmap packing", nullptr, Ignore));
    add(S(kFiles, {"-custinfoparms"}, Flag, "off", "", "read scripts/custinfoparms.txt", nullptr, NotYet));
    add(S(kFiles, {"-cpma"}, Flag, "off", "", "CPMA vertex lighting", nullptr, NotYet));
    // Bounced light.
    add(S(kBounce, {"-bounce"}, Num, "0", "bounces", "bounced light: at most this many bounces (docs/radiosity.md)",
          SET_INT(bounce)));
    add(S(kBounce, {"-radiosity"}, Flag, "off", "",
          "bounced light to convergence (0.1% of the first bounce, at most 100 or -bounce N), reflectivity as the "
          "textures are (-bouncescale 1), and in the light grid",
          SET_TRUE(radiosity)));
    add(S(kBounce, {"-bouncescale"}, Num, "0.25 (-radiosity: 1)", "factor", "scale every surface's reflectivity",
          [](LightOptions& o, const Args& a) { o.bounceScale = f(a, 0); })
            .shader({"q3map_bounceScale"}));
    add(S(kBounce, {"-bouncecolorratio"}, Num, "1", "0..1",
          "how much of the texture's colour bounced light takes (0: grey)", SET_FLOAT(bounceColorRatio)));
    add(S(kBounce, {"-bouncegrid"}, Flag, "off (-radiosity: on)", "", "bounced light in the light grid",
          SET_TRUE(bounceGrid)));
    add(S(kBounce, {"-bounceonly"}, Flag, "off", "", "store only the bounced light (with ambient and minimum)",
          SET_TRUE(bounceOnly)));
    add(S(kBounce, {"-bouncepatchsize"}, Num, "4", "luxels", "radiosity patch side, in luxels",
          SET_INT(bouncePatchSize))
            .shader({"q3map_bouncePatchSize"}));
    add(S(kBounce, {"-bouncerays"}, Num, "256", "rays", "rays per patch that find what it sees", SET_INT(bounceRays)));
    add(S(kBounce, {"-fastbounce"}, Flag, "off", "", "q3map2's -fast for bounce lights (this solver has no "
          "per-light cut-off to drop)", nullptr, Ignore));
    add(S(kBounce, {"-nobouncestore"}, Flag, "off", "", "do not store files between bounces (none are stored)",
          nullptr, Ignore));
    add(S(kBounce, {"-dump"}, Flag, "off", "", "dump radiosity lights as prefabs", nullptr, NotYet));
    // World light: keys only.
    add(S(kWorld, {}, Word, "0", "light", "ambient light added everywhere (times _color)").world({"_ambient", "ambient"}));
    add(S(kWorld, {}, Word, "1 1 1", "colour", "colour of _ambient and _minlight").world({"_color"}));
    add(S(kWorld, {}, Word, "0", "light", "minimum light of luxels, vertexes and grid cells").world({"_minlight"}));
    add(S(kWorld, {}, Word, "_minlight", "light", "minimum vertex light").world({"_minvertexlight"}));
    add(S(kWorld, {}, Word, "_minlight", "light", "minimum grid light").world({"_mingridlight"}));
    add(S(kWorld, {}, Word, "1", "", "cast shadows (brush entities and models; world always casts)")
            .entity({"_castShadows", "_cs"}));
    add(S(kWorld, {}, Word, "1", "", "receive shadows").entity({"_receiveShadows", "_rs"}));
    // Debugging.
    add(S(kDebug, {"-debugsamplesize"}, Flag, "off", "", "name every surface whose sample size grew",
          SET_TRUE(debugSampleSize)));
    add(S(kDebug, {"-dirtdebug", "-debugdirt"}, Flag, "off", "", "store dirt as the lightmap", SET_TRUE(dirtDebug)));
    for (const char* d : {"-debug", "-debugaxis", "-debugcluster", "-debugdeluxe", "-debugnormals", "-debugorigin",
                          "-normalmap", "-border"})
        add(S(kDebug, {d}, Flag, "off", "", "debug colouring of the lightmaps", nullptr, NotYet));
    add(S(kDebug, {"-debugsurfaces", "-debugsurface"}, Flag, "off", "", "debug colouring by surface", nullptr, NotYet));
    add(S(kDebug, {"-sunonly"}, Flag, "off", "", "only sun light", nullptr, NotYet));
    // This build's own.
    add(S(kOwn, {"-hdr"}, Flag, "off", "",
          "also write HDR lightmaps (OpenEXR, RGBE32) and HDR vertex and grid light (docs/formats.md)", SET_TRUE(hdr)));
    add(S(kOwn, {"-ioq3hdr"}, Flag, "on with -hdr", "",
          "-hdr and ioquake3 opengl2's files: maps/<map>/lm_NNNN.hdr, lightgrid.raw, vertlight.raw (docs/ambient-cubes.md)",
          [](LightOptions& o, const Args&) { o.hdr = o.ioq3Hdr = true; }));
    add(S(kOwn, {"-areavertex"}, Flag, "off", "",
          "light each vertex of a vertex-lit surface over the part of its triangles it stands for, not at one point "
          "beside it as q3map2 does (docs/models.md)",
          SET_TRUE(areaVertex)));
    add(S(kOwn, {"-noioq3hdr"}, Flag, "off", "", "with -hdr, leave out ioquake3 opengl2's files",
          [](LightOptions& o, const Args&) { o.ioq3Hdr = false; }));
    add(S(kOwn, {"-trace"}, Word, "embree", "embree|native", "ray tracer: Embree, or this project's own BVH",
          nullptr));
    add(S(kOwn, {"-rnm"}, Flag, "off", "",
          "radiosity normal mapping: three basis lightmaps per bumped surface in the HDR sidecars (implies -hdr; docs/rnm.md)",
          [](LightOptions& o, const Args&) { o.hdr = o.rnm = true; }));
    return t;
}

}  // namespace

const std::vector<Setting>& lightSettings() {
    static const std::vector<Setting> table = buildTable();
    return table;
}

namespace {

int argCount(SettingKind k) {
    switch (k) {
    case SettingKind::Flag: return 0;
    case SettingKind::TwoNumbers: return 2;
    case SettingKind::OptionalNumber: return -1;
    default: return 1;
    }
}

const Setting* findSetting(const std::string& arg) {
    for (const Setting& s : lightSettings())
        for (const char* nm : s.options)
            if (nm[0] == '-' && iequals(arg, nm)) return &s;
    return nullptr;
}

std::string nearestOption(const std::string& arg) {
    std::string best;
    size_t bestD = 4;
    for (const Setting& s : lightSettings())
        for (const char* nm : s.options) {
            size_t d = editDistance(arg, nm);
            if (d < bestD) {
                bestD = d;
                best = nm;
            }
        }
    return best;
}

std::string joined(const std::vector<const char*>& v, const char* sep = ", ") {
    std::string out;
    for (const char* x : v) out += (out.empty() ? "" : sep) + std::string(x);
    return out;
}

std::string argumentText(const Setting& s) {
    switch (s.kind) {
    case SettingKind::Number: return " <N>";
    case SettingKind::TwoNumbers: return " <N N>";
    case SettingKind::OptionalNumber: return " [N]";
    case SettingKind::Word: return " <word>";
    default: return "";
    }
}

const char* statusText(OptionStatus st) {
    return st == OptionStatus::NotSupportedYet ? "not supported yet" : st == OptionStatus::Ignored ? "accepted, no effect" : "";
}

}  // namespace

LightParseResult parseLightOptions(const std::vector<std::string>& args, Log& log) {
    LightParseResult r;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.empty() || arg[0] != '-') {
            r.errors.push_back(format("\"%s\" is not a light option: -light takes one map, the last argument",
                                      arg.c_str()));
            continue;
        }
        const Setting* spec = findSetting(arg);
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
        const int count = argCount(spec->kind);
        Args values;
        if (count == -1) {
            if (i + 1 < args.size() && parseNumber(args[i + 1])) values.push_back(args[++i]);
        } else {
            for (int k = 0; k < count; ++k) {
                if (i + 1 >= args.size()) {
                    r.errors.push_back(format("option %s needs %d argument%s", arg.c_str(), count, count == 1 ? "" : "s"));
                    break;
                }
                values.push_back(args[++i]);
            }
            if (int(values.size()) != count) continue;
        }
        if (iequals(arg, "-trace")) {
            if (iequals(values[0], "embree")) r.options.trace = TraceBackendKind::Embree;
            else if (iequals(values[0], "native") || iequals(values[0], "bvh")) r.options.trace = TraceBackendKind::Native;
            else r.errors.push_back(format("-trace takes embree or native, not \"%s\"", values[0].c_str()));
            continue;
        }
        if (spec->kind != SettingKind::Word) {
            bool numeric = true;
            for (const std::string& v : values) numeric &= parseNumber(v).has_value();
            if (!numeric) {
                r.errors.push_back(format("option %s: \"%s\" is not a number", arg.c_str(), values[0].c_str()));
                continue;
            }
        }
        if (spec->apply) spec->apply(r.options, values);
        if (spec->status == OptionStatus::NotSupportedYet)
            log.warning(format("option %s is not supported yet; ignored", arg.c_str()));
        else if (spec->status == OptionStatus::Ignored)
            log.info(format("option %s has no effect in this light stage (accepted for compatibility)", arg.c_str()));
    }
    return r;
}

std::string lightOptionsHelp() {
    std::string s = "Light stage: q3map2 [common options] -light [options] <map.bsp|map.map>\n";
    std::string group;
    for (const Setting& st : lightSettings()) {
        if (st.options.empty() || st.options[0][0] != '-') continue;
        if (group != st.group) {
            group = st.group;
            s += "\n" + group + ":\n";
        }
        std::string names = joined(st.options) + argumentText(st);
        std::string tail;
        if (st.kind != SettingKind::Flag && *st.defaultText)
            tail = format(" (default %s%s%s)", st.defaultText, *st.unit ? " " : "", st.unit);
        if (st.status != OptionStatus::Implemented) tail += format(" [%s]", statusText(st.status));
        s += format("  %-34s %s%s\n", names.c_str(), st.help, tail.c_str());
    }
    s += "\nWorldspawn, entity and shader keys that set the same things: docs/options.md.\n";
    return s;
}

std::string lightOptionsMarkdown() {
    std::string s =
        "# Light stage settings\n\n"
        "Every setting of `q3map2 -light`, with each place it may be given: the command line, a "
        "worldspawn key, a key of another entity (a light, a brush entity, a `misc_model`), or a "
        "shader directive. Where several apply, the most specific wins (a shader over an entity, an "
        "entity over worldspawn, worldspawn over the command line) unless the setting's text says how "
        "they combine. Settings marked \"not "
        "supported yet\" are accepted with a warning and have no effect; \"accepted, no effect\" ones "
        "are q3map2 options that do not apply to this light stage. `q3map2 -help light` prints the "
        "command-line ones.\n\n"
        "This file is generated from the settings table (`tools/quake3/q3map2/light_options.cpp`, "
        "`q3map2 -help light-markdown`); a test keeps it equal to that output.\n";
    std::string group;
    for (const Setting& st : lightSettings()) {
        if (group != st.group) {
            group = st.group;
            s += "\n## " + group + "\n\n| command line | keys | default | unit | what |\n| --- | --- | --- | --- | --- |\n";
        }
        std::string opts;
        for (const char* o : st.options)
            if (o[0] == '-') opts += std::string(opts.empty() ? "" : ", ") + "`" + o + "`";
        if (!opts.empty()) opts += argumentText(st) == "" ? "" : " " + argumentText(st).substr(1);
        std::string keys;
        auto addKeys = [&](const std::vector<const char*>& v, const char* where) {
            if (v.empty()) return;
            std::string k;
            for (const char* x : v) k += std::string(k.empty() ? "" : ", ") + "`" + x + "`";
            keys += std::string(keys.empty() ? "" : "; ") + where + " " + k;
        };
        addKeys(st.worldKeys, "worldspawn");
        addKeys(st.entityKeys, "entity");
        addKeys(st.shaderKeys, "shader");
        std::string what = st.help;
        if (st.status != OptionStatus::Implemented) what += std::string(" (") + statusText(st.status) + ")";
        auto cell = [](std::string v) {
            for (size_t p = 0; (p = v.find('|', p)) != std::string::npos; p += 2) v.replace(p, 1, "\\|");
            for (size_t p = 0; (p = v.find('<', p)) != std::string::npos; p += 4) v.replace(p, 1, "&lt;");
            return v.empty() ? std::string("-") : v;
        };
        s += "| " + cell(opts) + " | " + cell(keys) + " | " + cell(st.defaultText) + " | " + cell(st.unit) + " | " +
             cell(what) + " |\n";
    }
    return s;
}

}  // namespace q3
