#include "light_options.h"

#include "common/strings.h"

namespace q3 {

namespace {

using O = LightOptions;
using S = Setting<O>;
using Args = S::Args;
using settings::accepted;
using settings::flag;
using settings::number;

constexpr OptionStatus Ignore = OptionStatus::Ignored;
constexpr SettingKind Flag = SettingKind::Flag, Num = SettingKind::Number, Two = SettingKind::TwoNumbers,
                      OptNum = SettingKind::OptionalNumber;

const char* const kScale = "Light scaling";
const char* const kQuality = "Speed and quality";
const char* const kSampling = "Lightmap sampling";
const char* const kDirt = "Dirt and floodlight";
const char* const kColour = "Colour of the output";
const char* const kGrid = "Light grid and vertex light";
const char* const kFiles = "Lightmaps and files";
const char* const kBounce = "Bounced light";
const char* const kDebug = "Debugging";
const char* const kOwn = "This build";

enum : unsigned {
    kSrgbLight = 1, kNoSrgbLight = 2, kSrgbTex = 4, kNoSrgbTex = 8, kSrgbColor = 16, kNoSrgbColor = 32,
    kSrgbAll = 64, kNoSrgbAll = 128,
};

// The sRGB flags from the game's defaults and the switches seen, in
// q3map2's order.
void resolveSrgb(O& o) {
    bool light = o.srgbDefaults[0], tex = o.srgbDefaults[1], color = o.srgbDefaults[2];
    const unsigned s = o.srgbSwitches;
    if (s & kSrgbLight) light = true;
    if (s & kNoSrgbLight) light = false;
    if (s & kSrgbTex) tex = true;
    if (s & kNoSrgbTex) tex = false;
    if (s & kSrgbColor) color = true;
    if (s & kNoSrgbColor) color = false;
    if (s & kSrgbAll) light = tex = color = true;
    if (s & kNoSrgbAll) light = tex = color = false;
    o.srgbLight = light;
    o.srgbTextures = tex;
    o.srgbColors = color;
}

S& keys(S& s, std::vector<const MapKey*> k) {
    s.keys = std::move(k);
    return s;
}
S withKeys(S s, std::vector<const MapKey*> k) { return keys(s, std::move(k)); }
// A folder given on the command line, kept as written.
S folder(const char* group, const char* option, std::string O::*field, const char* help, const char* defaultNote,
         const char* example) {
    S s;
    s.group = group;
    s.options = {option};
    s.kind = SettingKind::Word;
    s.unit = "folder";
    s.help = help;
    s.defaultNote = defaultNote;
    s.example = example;
    s.apply = [field](O& o, const Args& a) {
        o.*field = a[0];
        return std::string();
    };
    s.show = [field](const O& o) { return o.*field; };
    return s;
}
S noted(S s, const char* note) {
    s.defaultNote = note;
    return s;
}

// A switch with an effect beyond one field: `apply` sets, `isOn` reads it back.
S custom(const char* group, std::vector<const char*> names, const char* help, std::function<void(O&)> apply,
         std::function<bool(const O&)> isOn) {
    S s;
    s.group = group;
    s.options = std::move(names);
    s.help = help;
    s.apply = [apply](O& o, const Args&) {
        apply(o);
        return std::string();
    };
    s.show = [isOn](const O& o) { return std::string(isOn(o) ? "on" : "off"); };
    return s;
}

void scaling(std::vector<S>& t) {
    t.push_back(number(kScale, {"-scale"}, &O::scale, "factor", "scale every light"));
    S point = number(kScale, {"-pointscale", "-point"}, &O::pointScale, "factor", "scale point and spot lights");
    point.apply = [](O& o, const Args& a) {
        o.pointScale = o.spotScale = float(*parseNumber(a[0]));
        return std::string();
    };
    t.push_back(point);
    t.push_back(number(kScale, {"-sphericalscale", "-spherical"}, &O::pointScale, "factor", "scale point lights"));
    t.push_back(number(kScale, {"-spotscale", "-spot"}, &O::spotScale, "factor", "scale spot lights"));
    t.push_back(number(kScale, {"-areascale", "-area"}, &O::areaScale, "factor", "scale area (surface) lights"));
    t.push_back(number(kScale, {"-skyscale", "-sky"}, &O::skyScale, "factor", "scale sun and sky light"));
    t.push_back(withKeys(number(kScale, {"-extradist"}, &O::extraDist, "units",
                                "extra distance added to every light's falloff"),
                         {&kLightExtraDist}));
    t.push_back(flag(kScale, {"-wolf"}, &O::wolfLinear, true, "linear falloff for lights by default (Wolfenstein)"));
    t.push_back(flag(kScale, {"-q3"}, &O::wolfLinear, false, "inverse-square falloff by default"));
    S splash;
    splash.group = kScale;
    splash.options = {"-backsplash"};
    splash.kind = Two;
    splash.unit = "scale distance";
    splash.help = "area lights' backsplash: the default fraction 0.05 times the scale, and (a distance of -900 or "
                  "more) the distance, default 23 (a shader's q3map_backsplash keeps its own)";
    splash.defaultNote = "1 -999";
    splash.example = "0 -999";
    splash.apply = [](O& o, const Args& a) {
        o.backsplashScale = float(*parseNumber(a[0]));
        const float d = float(*parseNumber(a[1]));
        if (d >= -900) o.backsplashDistance = d;
        return std::string();
    };
    splash.show = [](const O& o) {
        return numberText(o.backsplashScale) + " " + (o.backsplashDistance ? numberText(*o.backsplashDistance) : "-999");
    };
    t.push_back(withKeys(splash, {&kShaderBacksplash}));
    S hl = number(kScale, {"-lightanglehl"}, &O::lightAngleHL, "0|1",
                  "half-Lambert angle attenuation of point, spot and sun light on surfaces");
    hl.apply = [](O& o, const Args& a) {
        o.lightAngleHL = *parseNumber(a[0]) != 0;
        return std::string();
    };
    hl.show = [](const O& o) { return std::string(o.lightAngleHL ? "1" : "0"); };
    t.push_back(hl);
}

void quality(std::vector<S>& t) {
    t.push_back(custom(kQuality, {"-fast"}, "drop light contributions below each light's falloff tolerance, on "
                       "luxels, vertexes, the grid and bounce lights alike (implies -fastgrid and -fastbounce, as in q3map2)",
                       [](O& o) { o.fast = o.fastGrid = o.fastBounce = true; }, [](const O& o) { return o.fast; }));
    t.push_back(custom(kQuality, {"-faster"}, "area lights as points (no form factor); implies -fast",
                       [](O& o) { o.faster = o.fast = o.fastGrid = o.fastBounce = true; },
                       [](const O& o) { return o.faster; }));
    t.push_back(flag(kQuality, {"-fastgrid"}, &O::fastGrid, true, "-fast for the light grid"));
    t.push_back(flag(kQuality, {"-nolighttree"}, &O::lightTree, false,
                     "light the grid and luxels with every area light exhaustively, not through cuts of the light tree"));
    t.push_back(number(kQuality, {"-lighttreeerror"}, &O::lightTreeError, "fraction",
                       "a light tree node is split while the bound of its light passes this fraction of a grid "
                       "point's light, half of it for luxels and vertexes (0: exact)"));
    t.push_back(flag(kQuality, {"-nofastpoint"}, &O::noFastPoint, true, "point lights are not culled by falloff"));
    t.push_back(flag(kQuality, {"-notrace"}, &O::notrace, true, "no shadows"));
    t.push_back(withKeys(flag(kQuality, {"-patchshadows"}, &O::patchShadows, true, "patches cast shadows"),
                         {&kShaderPatchShadows}));
    t.push_back(flag(kQuality, {"-onesky"}, &O::oneSky, true,
                     "every sky surface lets every shader's suns and sky light through (without it, as in q3map2, a "
                     "shader's suns reach only through its own sky surfaces)"));
    t.push_back(accepted<O>(kQuality, {"-cheap"}, Flag, "off",
                            "q3map2's shortcut that stops adding lights to a vertex once it is white in every channel "
                            "(and -cheapgrid); here every light is added: such a vertex is white in the bytes either "
                            "way, its hue at most a little different",
                            Ignore));
    t.push_back(accepted<O>(kQuality, {"-cheapgrid"}, Flag, "off",
                            "the same shortcut for grid points; every light is added here", Ignore));
    t.push_back(accepted<O>(kQuality, {"-lomem"}, Flag, "off", "low memory mode", Ignore));
    t.push_back(accepted<O>(kQuality, {"-nosurf"}, Flag, "off", "trace against BSP nodes only", Ignore));
    t.push_back(accepted<O>(kQuality, {"-thresh"}, Num, "1", "triangle subdivision threshold", Ignore));
    t.push_back(accepted<O>(kQuality, {"-trianglecheck"}, Flag, "off", "luxel triangle check", Ignore));
    t.push_back(accepted<O>(kQuality, {"-trisoup"}, Flag, "off", "brush faces as triangle soup", Ignore));
}

void sampling(std::vector<S>& t) {
    t.push_back(withKeys(number(kSampling, {"-samplesize"}, &O::sampleSize, "units per luxel",
                                "lightmap sample size of every surface"),
                         {&kSampleSize, &kShaderSampleSize}));
    t.push_back(withKeys(number(kSampling, {"-samplescale"}, &O::sampleScale, "factor", "scale every sample size"),
                         {&kLightmapScale}));
    t.push_back(number(kSampling, {"-minsamplesize"}, &O::minSampleSize, "units per luxel", "smallest sample size"));
    t.push_back(number(kSampling, {"-super", "-supersample"}, &O::superSample, "samples per axis",
                       "ordered supersampling: N x N samples per luxel (1..16)", 1, kMaxSuperSample));
    S samples = number(kSampling, {"-samples"}, &O::samples, "levels",
                       "adaptive supersampling of unfiltered lights at their shadow edges (+N: exactly N with "
                       "-randomsamples; 1..16: a 16th level's samples lie 1/65536 luxel apart)");
    samples.apply = [](O& o, const Args& a) {
        const auto v = parseNumber(a[0]);
        if (!v) return "-samples: \"" + a[0] + "\" is not a number";
        if (!(*v <= kMaxSamples))
            return format("-samples: %s is more than %d levels (each level halves the distance between sub-samples)",
                          a[0].c_str(), kMaxSamples);
        o.samples = std::max(1, int(std::max(*v, 1.0)));  // as q3map2: less than 1 is 1
        o.samplesExact = !a[0].empty() && a[0][0] == '+';
        return std::string();
    };
    t.push_back(samples);
    t.push_back(withKeys(flag(kSampling, {"-filter"}, &O::filter, true,
                              "filter every light over one luxel (no -samples refinement then); a light's radius is "
                              "the larger of its own and its lightmap shader's, in units"),
                         {&kLightFilterRadius, &kShaderFilterRadius}));
    t.push_back(flag(kSampling, {"-dark"}, &O::dark, true, "darken lightmap seams towards the ambient light"));
    t.push_back(flag(kSampling, {"-shade"}, &O::shade, true,
                     "phong shading: coincident vertices within their shader's q3map_shadeAngle (or -shadeangle's) "
                     "share one normal"));
    S shadeAngle = number(kSampling, {"-shadeangle"}, &O::shadeAngle, "degrees",
                          "phong shading angle for shaders without q3map_shadeAngle; above 0 it turns -shade on");
    shadeAngle.apply = [](O& o, const Args& a) {
        o.shadeAngle = std::max(0.0f, float(*parseNumber(a[0])));
        if (o.shadeAngle > 0) o.shade = true;
        return std::string();
    };
    t.push_back(withKeys(shadeAngle, {&kShaderShadeAngle}));
    S box = number(kSampling, {"-samplessearchboxsize"}, &O::samplesSearchBox, "1..4",
                   "-samples: the first sub-samples this many quarter luxels off centre");
    box.apply = [](O& o, const Args& a) {
        o.samplesSearchBox = std::clamp(int(*parseNumber(a[0])), 1, 4);
        return std::string();
    };
    t.push_back(box);
    t.push_back(flag(kSampling, {"-randomsamples"}, &O::randomSamples, true,
                     "adaptive supersampling by random sub-samples (16, 64 or 256 for -samples up to 2, 3, 4)"));

    t.push_back(number(kSampling, {"-approx"}, &O::approx, "bytes",
                       "draw a lightmap by vertex light when the vertex colours give its luxels within this many byte "
                       "steps (at the vertices and along the edges); 0: never"));
    t.push_back(flag(kSampling, {"-extravisnudge"}, &O::extraVisNudge, true,
                     "take each luxel's PVS cluster (and its nudges out of solid) a unit further off the surface, the "
                     "luxel left where it was (q3map2 calls it broken)"));
    t.push_back(number(kSampling, {"-rawlightmapsizelimit"}, &O::rawLightmapSizeLimit, "luxels",
                       "a projected lightmap's largest side (its sample size grows until it fits; 0: the page; "
                       "patches mapped along their curves are not limited)"));
}

void dirt(std::vector<S>& t) {
    t.push_back(withKeys(flag(kDirt, {"-dirty"}, &O::dirty, true, "ambient occlusion (dirtmapping)"), {&kShaderNoDirty}));
    t.push_back(number(kDirt, {"-dirtmode"}, &O::dirtMode, "", "0 ordered, 1 random dirt directions"));
    t.push_back(number(kDirt, {"-dirtdepth"}, &O::dirtDepth, "units", "how far dirt rays look"));
    t.push_back(number(kDirt, {"-dirtscale"}, &O::dirtScale, "factor", "dirt strength"));
    t.push_back(number(kDirt, {"-dirtgain"}, &O::dirtGain, "exponent", "dirt exponent"));
    t.push_back(withKeys(flag(kDirt, {"-floodlight"}, &O::floodlight, true,
                              "light that brightens open areas (worldspawn _floodlight: r g b distance intensity)"),
                         {&kWorldFloodlight}));
    t.push_back(flag(kDirt, {"-lowquality"}, &O::floodlightLowQuality, true,
                     "q3map2's low-quality floodlight, which traces nothing: the global floodlight adds no light"));
}

void colour(std::vector<S>& t) {
    t.push_back(number(kColour, {"-gamma"}, &O::gamma, "exponent", "lightmap gamma"));
    t.push_back(number(kColour, {"-compensate"}, &O::compensate, "divisor", "lightmap compensate"));
    t.push_back(number(kColour, {"-exposure"}, &O::exposure, "", "soft clamp: 255 (1 - exp(-v / exposure)); 0 clamps hard"));
    t.push_back(withKeys(number(kColour, {"-brightness"}, &O::brightness, "factor", "lightmap brightness"),
                         {&kShaderBrightness}));
    t.push_back(number(kColour, {"-contrast"}, &O::contrast, "-255..255", "lighting contrast"));
    t.push_back(number(kColour, {"-saturation"}, &O::saturation, "factor", "lighting saturation"));
    // q3map2 takes these in this order whatever the command line's, so a
    // later one here wins over an earlier one: -nosRGB over every other.
    const struct {
        const char* name;
        unsigned bit;
        const char* help;
    } switches[] = {
        {"-sRGBlight", kSrgbLight, "sRGB lightmaps, vertex colours and grid"},
        {"-nosRGBlight", kNoSrgbLight, "linear lightmaps, vertex colours and grid"},
        {"-sRGBtex", kSrgbTex, "sRGB textures (where bounced light samples their texels)"},
        {"-nosRGBtex", kNoSrgbTex, "linear textures"},
        {"-sRGBcolor", kSrgbColor, "sRGB colours: light _color, worldspawn _color, q3map_sun, q3map_lightRGB, _floodlight"},
        {"-nosRGBcolor", kNoSrgbColor, "linear colours"},
        {"-sRGB", kSrgbAll, "sRGB colours, textures and lightmaps"},
        {"-nosRGB", kNoSrgbAll, "linear colours, textures and lightmaps"},
    };
    for (const auto& sw : switches) {
        S s = custom(kColour, {sw.name}, sw.help,
                     [bit = sw.bit](O& o) {
                         o.srgbSwitches |= bit;
                         resolveSrgb(o);
                     },
                     [bit = sw.bit](const O& o) { return (o.srgbSwitches & bit) != 0; });
        t.push_back(s);
    }
}

void grid(std::vector<S>& t) {
    t.push_back(flag(kGrid, {"-nogrid"}, &O::noGrid, true, "skip the light grid (lump 15 is kept as it was)"));
    // These two multiply the game's value, as in q3map2.
    S gridScale = number(kGrid, {"-gridscale"}, &O::gridScale, "factor", "scale the grid's light (times the game's)");
    gridScale.apply = [](O& o, const Args& a) {
        o.gridScale *= float(*parseNumber(a[0]));
        return std::string();
    };
    t.push_back(gridScale);
    S ambientScale = number(kGrid, {"-gridambientscale"}, &O::gridAmbientScale, "factor",
                            "scale the grid's ambient light (times the game's)");
    ambientScale.apply = [](O& o, const Args& a) {
        o.gridAmbientScale *= float(*parseNumber(a[0]));
        return std::string();
    };
    t.push_back(ambientScale);
    t.push_back(number(kGrid, {"-griddirectionality"}, &O::gridDirectionality, "0..1",
                       "how much directed light the grid keeps"));
    t.push_back(number(kGrid, {"-gridambientdirectionality"}, &O::gridAmbientDirectionality, "0..1",
                       "how much of the ambient is directed"));
    t.push_back(withKeys(number(kGrid, {"-vertexscale"}, &O::vertexScale, "factor", "scale vertex light"),
                         {&kShaderVertexScale}));
    S novertex;
    novertex.group = kGrid;
    novertex.options = {"-novertex"};
    novertex.kind = OptNum;
    novertex.unit = "0..1";
    novertex.help = "no vertex light, or this constant on vertex-lit surfaces";
    novertex.apply = [](O& o, const Args& a) {
        o.noVertex = true;
        if (!a.empty()) o.constantVertexLight = float(*parseNumber(a[0]));
        return std::string();
    };
    novertex.show = [](const O& o) {
        return !o.noVertex ? std::string("off") : o.constantVertexLight ? numberText(*o.constantVertexLight) : "on";
    };
    t.push_back(withKeys(novertex, {&kShaderNoVertexLight}));
}

// A page side must be a power of two the game can upload: q3map2 turns
// other values into 128 with a warning; this stage refuses them. 8192 keeps
// a page's buffers (about 10 bytes a texel while it is encoded) under 1 GiB.
std::string pageSizeError(const char* option, const std::string& text) {
    const auto v = parseNumber(text);
    if (!v) return format("%s: \"%s\" is not a number", option, text.c_str());
    const double n = *v;
    const bool power = n >= 2 && n <= kMaxLightmapSize && n == std::floor(n) && (int(n) & (int(n) - 1)) == 0;
    if (!power)
        return format("%s: %s is not a power of two from 2 to %d (a lightmap page is a square texture)", option,
                      text.c_str(), kMaxLightmapSize);
    return std::string();
}

void files(std::vector<S>& t) {
    t.push_back(flag(kFiles, {"-nolm"}, &O::noLightmaps, true, "no lightmaps: every surface vertex lit"));
    S size = number(kFiles, {"-lightmapsize"}, &O::lightmapSize, "luxels",
                    "page size (a power of two, 2..8192); any other than the game's (128 but for tenebrae and qfusion) "
                    "writes external pages");
    size.example = "256";
    size.apply = [](O& o, const Args& a) {
        const std::string error = pageSizeError("-lightmapsize", a[0]);
        if (error.empty()) o.lightmapSize = int(*parseNumber(a[0]));
        return error;
    };
    t.push_back(size);
    t.push_back(flag(kFiles, {"-external"}, &O::external, true, "lightmaps as maps/<map>/lm_NNNN.tga, lump 14 empty"));
    t.push_back(folder(kFiles, "-lightmapdir", &O::lightmapDir, "where external lightmaps go", "maps/<map>", "lightmaps"));
    t.push_back(flag(kFiles, {"-deluxe", "-deluxemap"}, &O::deluxe, true, "deluxe maps (light directions) after each page"));
    t.push_back(flag(kFiles, {"-nodeluxe", "-nodeluxemap"}, &O::deluxe, false, "no deluxe maps"));
    S mode = number(kFiles, {"-deluxemode"}, &O::deluxeMode, "0|1",
                    "deluxe map directions: 0 in world space, 1 in each luxel's tangent frame (any other value is 0)");
    mode.apply = [](O& o, const Args& a) {
        o.deluxeMode = *parseNumber(a[0]) == 1 ? 1 : 0;
        return std::string();
    };
    t.push_back(mode);
    t.push_back(flag(kFiles, {"-nocollapse"}, &O::noCollapse, true,
                     "do not share identical lightmaps or give those of at most 2 x 2 luxels one colour"));
    t.push_back(flag(kFiles, {"-style", "-styles"}, &O::noStyles, false,
                     "light styles of suns, skies and surface lights (the default, but for games without styles)"));
    t.push_back(flag(kFiles, {"-nostyle", "-nostyles"}, &O::noStyles, true,
                     "suns, skies and surface lights static whatever their shader's q3map_lightStyle (light "
                     "entities keep their styles, as in q3map2)"));
    S hack;
    hack.group = kFiles;
    hack.options = {"-extlmhacksize"};
    hack.kind = Num;
    hack.unit = "luxels";
    hack.help = "page size (power of two) as -lightmapsize, but pages of another size than the game's are referenced "
                "by custom shaders (scripts/q3map2_<map>.shader: each lightmapped surface's shader with its lightmap "
                "stage drawing maps/<map>/lm_NNNN.tga), for engines that cannot read external lightmaps";
    hack.defaultNote = "off";
    hack.example = "512";
    hack.apply = [](O& o, const Args& a) {
        const std::string error = pageSizeError("-extlmhacksize", a[0]);
        if (!error.empty()) return error;
        o.lightmapSize = int(*parseNumber(a[0]));
        o.extLightmapHack = true;
        return std::string();
    };
    hack.show = [](const O& o) { return o.extLightmapHack ? std::to_string(o.lightmapSize) : std::string("off"); };
    t.push_back(hack);
    t.push_back(flag(kFiles, {"-export"}, &O::exportLightmaps, true,
                     "also write the BSP's lightmap pages as maps/<map>/lightmap_NNNN.tga (as q3map2 -export; not with "
                     "external lightmaps)"));
    t.push_back(flag(kFiles, {"-fill"}, &O::fill, true,
                     "grow the used texels' colours into the unused ones of every page (for compressed pages)"));
    t.push_back(flag(kFiles, {"-fillpink"}, &O::fillPink, true, "paint the unused texels of every page magenta (not with -fill)"));
    t.push_back(accepted<O>(kFiles, {"-lightmapsearchblocksize"}, Num, "0", "restricted lightmap search block size", Ignore));
    t.push_back(accepted<O>(kFiles, {"-lightmapsearchpower"}, Num, "0", "restricted lightmap search power", Ignore));
    t.push_back(accepted<O>(kFiles, {"-nolightmapsearch"}, Flag, "off", "no packing search", Ignore));
    t.push_back(accepted<O>(kFiles, {"-slowallocate"}, Flag, "off", "old lightmap packing", Ignore));
    t.push_back(accepted<O>(kFiles, {"-custinfoparms"}, Flag, "off",
                            "q3map2's light stage reads scripts/custinfoparms.txt only to silence its warnings about "
                            "unknown surfaceparms; this stage takes surface flags from the BSP and never warns so",
                            Ignore));
    t.push_back(flag(kFiles, {"-cpma"}, &O::cpma, true,
                     "lightmapped surfaces' vertex colours lit directly at the vertices, without shadows, rather "
                     "than read from their lightmaps (Challenge ProMode's vertex lighting)"));
}

void bounce(std::vector<S>& t) {
    t.push_back(number(kBounce, {"-bounce"}, &O::bounce, "bounces",
                       "bounced light: at most this many bounces (docs/radiosity.md)"));
    t.push_back(flag(kBounce, {"-radiosity"}, &O::radiosity, true,
                     "bounced light to convergence (0.1% of the first bounce, at most 100 or -bounce N), "
                     "reflectivity as the textures are (-bouncescale 1), and in the light grid"));
    S scale;
    scale.group = kBounce;
    scale.options = {"-bouncescale"};
    scale.kind = Num;
    scale.unit = "factor";
    scale.help = "multiply every surface's reflectivity: -bounce's 0.25 (q3map2's: -bouncescale 3 reflects 0.75) or "
                 "-radiosity's 1";
    scale.defaultNote = "1";
    scale.apply = [](O& o, const Args& a) {
        o.bounceScale *= float(*parseNumber(a[0]));
        return std::string();
    };
    scale.show = [](const O& o) { return numberText(o.bounceScale); };
    t.push_back(withKeys(scale, {&kShaderBounceScale}));
    t.push_back(number(kBounce, {"-bouncecolorratio"}, &O::bounceColorRatio, "0..1",
                       "how much of the texture's colour bounced light takes (0: grey)"));
    t.push_back(noted(flag(kBounce, {"-bouncegrid"}, &O::bounceGrid, true, "bounced light in the light grid"),
                      "off (-radiosity: on)"));
    t.push_back(flag(kBounce, {"-bounceonly"}, &O::bounceOnly, true,
                     "store only the bounced light (with ambient and minimum)"));
    t.push_back(withKeys(number(kBounce, {"-bouncepatchsize"}, &O::bouncePatchSize, "luxels",
                                "radiosity patch side, in luxels"),
                         {&kShaderBouncePatchSize}));
    t.push_back(number(kBounce, {"-bouncerays"}, &O::bounceRays, "rays",
                       "rays per patch that find what it sees (16..65536; each thread holds a patch's rays at once)", 16,
                       65536));
    t.push_back(flag(kBounce, {"-fastbounce"}, &O::fastBounce, true,
                     "-fast for -bounce's area lights: their light below the falloff tolerance is dropped"));
    t.push_back(accepted<O>(kBounce, {"-nobouncestore"}, Flag, "off",
                            "do not store files between bounces (none are stored)", Ignore));
    t.push_back(flag(kBounce, {"-dump"}, &O::dumpBounceLights, true,
                     "write each bounce's area lights beside the BSP as a prefab of point light entities, "
                     "<map>_bounce_NNN.map (light: its intensity, _color: its colour), as q3map2 does"));
}

void debugging(std::vector<S>& t) {
    t.push_back(flag(kDebug, {"-debugsamplesize"}, &O::debugSampleSize, true,
                     "name every surface whose sample size grew"));
    t.push_back(flag(kDebug, {"-dirtdebug", "-debugdirt"}, &O::dirtDebug, true, "store dirt as the lightmap"));
    t.push_back(flag(kDebug, {"-debugsurfaces", "-debugsurface"}, &O::debugSurfaces, true,
                     "colour each lightmap (and vertex-lit surface) by its number, 12 colours, instead of light"));
    t.push_back(flag(kDebug, {"-debugaxis"}, &O::debugAxis, true, "colour lightmaps by their projection axis"));
    t.push_back(flag(kDebug, {"-debugcluster"}, &O::debugCluster, true, "colour luxels by their PVS cluster, 12 colours"));
    t.push_back(flag(kDebug, {"-debugorigin"}, &O::debugOrigin, true,
                     "colour luxels by q3map2's formula of their position in the lightmap's bounds"));
    t.push_back(flag(kDebug, {"-normalmap"}, &O::normalMap, true, "store (normal + 1) x 127.5 instead of light"));
    t.push_back(flag(kDebug, {"-debugnormals"}, &O::debugNormals, true,
                     "store normal x 127 + 127 over the light (after floodlight, before dirt)"));
    t.push_back(flag(kDebug, {"-border"}, &O::debugBorder, true, "paint each lightmap's edge luxels red"));
    t.push_back(flag(kDebug, {"-debug"}, &O::debugLuxels, true,
                     "luxels off the surface yellow, in solid magenta, filled from neighbours blue; one-colour "
                     "lightmaps red"));
    t.push_back(custom(kDebug, {"-debugdeluxe"},
                       "deluxe maps on, and surfaces drawn with their deluxe page instead of their lightmap",
                       [](O& o) { o.debugDeluxe = o.deluxe = true; }, [](const O& o) { return o.debugDeluxe; }));
    t.push_back(flag(kDebug, {"-sunonly"}, &O::sunOnly, true,
                     "only sun and sky light (q3map_sun, _sun, q3map_skyLight) on lightmaps, vertexes and the grid; "
                     "no bounce"));
}

void own(std::vector<S>& t) {
    t.push_back(flag(kOwn, {"-hdr"}, &O::hdr, true,
                     "also write HDR lightmaps (OpenEXR, RGBE32) and HDR vertex and grid light (docs/formats.md)"));
    t.push_back(number(kOwn, {"-maxmemory"}, &O::maxMemoryMiB, "MiB",
                       "refuse a job whose luxels need more memory than this (0: what the machine, ulimit and cgroup "
                       "allow; docs/reliability.md)",
                       0, 1e9));
    t.push_back(noted(custom(kOwn, {"-ioq3hdr"},
                             "-hdr and ioquake3 opengl2's files: maps/<map>/lm_NNNN.hdr, lightgrid.raw, vertlight.raw "
                             "(docs/ambient-cubes.md)",
                             [](O& o) { o.hdr = o.ioq3Hdr = true; }, [](const O& o) { return o.hdr && o.ioq3Hdr; }),
                      "on with -hdr"));
    t.push_back(flag(kOwn, {"-areavertex"}, &O::areaVertex, true,
                     "light each vertex of a vertex-lit surface over the part of its triangles it stands for, not at "
                     "one point beside it as q3map2 does (docs/models.md)"));
    t.push_back(flag(kOwn, {"-noioq3hdr"}, &O::ioq3Hdr, false, "with -hdr, leave out ioquake3 opengl2's files"));
    t.push_back(flag(kOwn, {"-incremental"}, &O::incremental, true,
                     "relight only what changed since the last run (its cache: maps/<map>/lightcache); "
                     "byte-identical to a full relight"));
    t.push_back(folder(kOwn, "-cachedir", &O::cacheDir, "where -incremental keeps its cache", "maps/<map>/lightcache",
                       "lightcache"));
    S fit;
    fit.group = kOwn;
    fit.options = {"-gridfit"};
    fit.kind = SettingKind::Word;
    fit.unit = "q3map2|cube";
    fit.help = "how lump 15's ambient, directed light and direction are made: q3map2's split of the light "
               "arriving at a cell (the default, as shipped grids), or the least-squares fit of the engine's "
               "model to the cell's ambient cube (area, sky and bounced light held exactly; docs/ambient-cubes.md)";
    fit.example = "cube";
    fit.apply = [](O& o, const Args& a) {
        if (iequals(a[0], "q3map2")) o.gridFitCube = false;
        else if (iequals(a[0], "cube")) o.gridFitCube = true;
        else return format("-gridfit takes q3map2 or cube, not \"%s\"", a[0].c_str());
        return std::string();
    };
    fit.show = [](const O& o) { return std::string(o.gridFitCube ? "cube" : "q3map2"); };
    t.push_back(fit);
    S trace;
    trace.group = kOwn;
    trace.options = {"-trace"};
    trace.kind = SettingKind::Word;
    trace.unit = "embree|native";
    trace.help = "ray tracer: Embree, or this project's own BVH";
    trace.example = "native";
    trace.apply = [](O& o, const Args& a) {
        if (iequals(a[0], "embree")) o.trace = TraceBackendKind::Embree;
        else if (iequals(a[0], "native") || iequals(a[0], "bvh")) o.trace = TraceBackendKind::Native;
        else return format("-trace takes embree or native, not \"%s\"", a[0].c_str());
        return std::string();
    };
    trace.show = [](const O& o) { return std::string(o.trace == TraceBackendKind::Embree ? "embree" : "native"); };
    t.push_back(trace);
    t.push_back(custom(kOwn, {"-rnm"},
                       "radiosity normal mapping: three basis lightmaps per bumped surface in the HDR sidecars "
                       "(implies -hdr; docs/rnm.md)",
                       [](O& o) { o.hdr = o.rnm = true; }, [](const O& o) { return o.rnm; }));
}

std::vector<S> buildTable() {
    std::vector<S> t;
    for (auto part : {scaling, quality, sampling, dirt, colour, grid, files, bounce, debugging, own}) part(t);
    return t;
}

}  // namespace

const std::vector<Setting<LightOptions>>& lightSettings() {
    static const std::vector<Setting<LightOptions>> table = buildTable();
    return table;
}

LightOptions lightDefaults(const GameProfile& g) {
    LightOptions o;
    o.wolfLinear = g.wolfLight;
    o.lightmapSize = o.nativeLightmapSize = g.lightmapSize;
    o.shaderDir = g.shaderDir;
    o.gamma = g.gamma;
    o.exposure = g.exposure;
    o.compensate = g.compensate;
    o.gridScale = g.gridScale;
    o.gridAmbientScale = g.gridAmbientScale;
    o.srgbDefaults[0] = g.lightmapsRgb;
    o.srgbDefaults[1] = g.texturesRgb;
    o.srgbDefaults[2] = g.colorsRgb;
    resolveSrgb(o);
    o.lightAngleHL = g.lightAngleHL;
    o.noStyles = g.noStyles;
    o.patchShadows = g.patchShadows;
    o.deluxe = g.deluxe;
    o.deluxeMode = g.deluxeMode;
    return o;
}

LightParseResult parseLightOptions(const std::vector<std::string>& args, Log& log) {
    return parseLightOptions(args, LightOptions{}, log);
}

LightParseResult parseLightOptions(const std::vector<std::string>& args, const LightOptions& start, Log& log) {
    ParseRules rules;
    rules.stage = "light";
    rules.strayWord = "\"%s\" is not a light option: -light takes one map, the last argument";
    SettingsParse<LightOptions> p = parseSettings(lightSettings(), args, rules, start);
    for (const std::string& w : p.warnings) log.warning(w);
    for (const std::string& n : p.notes) log.info(n);
    LightParseResult r{std::move(p.options), std::move(p.errors)};
    r.options.unknown = std::move(p.unknown);
    return r;
}

std::string lightOptionsHelp() {
    return "Light stage: q3map2 [common options] -light [options] <map.bsp|map.map>\n" + settingsHelp(lightSettings()) +
           "\nWorldspawn, entity and shader keys that set the same things: docs/options.md.\n";
}

}  // namespace q3
