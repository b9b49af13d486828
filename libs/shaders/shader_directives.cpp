#include "shaders/shader_directives.h"

#include <algorithm>

#include "common/strings.h"

namespace q3 {

std::optional<float> DirectiveArgs::number(size_t i) const {
    if (i >= words.size()) {
        warn(format("%s: missing argument %zu", key.c_str(), i + 1));
        return std::nullopt;
    }
    auto v = parseNumber(words[i]);
    if (!v) warn(format("%s: \"%s\" is not a number", key.c_str(), words[i].c_str()));
    return v ? std::optional<float>(float(*v)) : std::nullopt;
}

namespace {

using A = DirectiveArgs;

void sun(ShaderInfo& si, const A& a) {
    const bool ext = a.key == "q3map_sunext";
    SunParams s;
    auto r = a.number(0), g = a.number(1), b = a.number(2), in = a.number(3), yaw = a.number(4), el = a.number(5);
    if (!r || !g || !b || !in || !yaw || !el) return;
    s.color = {*r, *g, *b};
    s.intensity = *in;
    s.yawDegrees = *yaw;
    s.elevationDegrees = *el;
    if (ext) {
        if (a.words.size() > 6) s.devianceDegrees = a.number(6).value_or(0);
        if (a.words.size() > 7) s.samples = std::max(1, int(a.number(7).value_or(1)));
    }
    s.filterRadius = std::max(0.0f, si.lightFilterRadius.value_or(0.0f));
    s.style = si.lightStyle;
    si.suns.push_back(s);
}

void lightmapAxis(ShaderInfo& si, const A& a) {
    if (a.words.empty()) return;
    const std::string ax = toLower(a.words[0]);
    if (ax == "x") si.lightmapAxis = std::array<float, 3>{1, 0, 0};
    else if (ax == "y") si.lightmapAxis = std::array<float, 3>{0, 1, 0};
    else if (ax == "z") si.lightmapAxis = std::array<float, 3>{0, 0, 1};
    else a.warn(format("q3map_lightmapAxis: \"%s\" is not x, y or z", a.words[0].c_str()));
}

// An image path argument into `field` (normalised as the engine looks it up).
template <std::string ShaderInfo::*field>
void image(ShaderInfo& si, const A& a) {
    if (!a.words.empty()) si.*field = normalizeGamePath(a.words[0]);
}

std::vector<ShaderDirective> lightDirectives() {
    return {
        {{"q3map_sun", "q3map_sunExt"}, "r g b intensity degrees elevation [deviance samples]",
         "a sun; q3map_sunExt adds its jitter (degrees) and sample count", "1 1 1 100 45 60", sun},
        {{"q3map_skyLight"}, "value iterations [horizon_min horizon_max sample_color]",
         "a dome of suns over the sky between two elevations (0 and 90 degrees), coloured by the sky box "
         "in each sun's direction unless sample_color is 0",
         "100 3",
         [](ShaderInfo& si, const A& a) {
             auto v = a.number(0), it = a.number(1);
             if (!v || !it) return;
             SkyLightParams sky;
             sky.value = std::max(0.0f, *v);
             sky.iterations = std::max(2, int(*it));
             if (a.words.size() > 2) sky.horizonMin = std::clamp(int(a.number(2).value_or(0)), -90, 90);
             if (a.words.size() > 3) sky.horizonMax = std::clamp(int(a.number(3).value_or(90)), -90, 90);
             if (a.words.size() > 4) sky.sampleColor = int(a.number(4).value_or(1)) != 0;
             si.skyLights.push_back(sky);
         }},
        {{"q3map_surfacelight", "light"}, "value", "the surface emits area light", "100",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.surfaceLight = *v;
         }},
        {{"q3map_lightRGB"}, "r g b", "the light's colour (else the image's average)", "1 0 0",
         [](ShaderInfo& si, const A& a) {
             auto r = a.number(0), g = a.number(1), b = a.number(2);
             if (r && g && b) si.lightRGB = Color3{*r, *g, *b};
         }},
        {{"q3map_lightImage"}, "image", "the image the light's colour comes from", "textures/x/light",
         image<&ShaderInfo::lightImage>},
        {{"q3map_lightSubdivide"}, "units", "emitter pieces no larger than this", "128",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.lightSubdivide = *v;
         }},
        {{directive::kBacksplash}, "percent distance", "an area light's backsplash", "10 16",
         [](ShaderInfo& si, const A& a) {
             auto p = a.number(0), d = a.number(1);
             if (p) si.backsplashPercent = *p;
             if (d) si.backsplashDistance = *d;
         }},
        {{"q3map_forceSunlight"}, "", "sunlight reaches the surface without shadows", "",
         [](ShaderInfo& si, const A&) { si.forceSunlight = true; }},
    };
}

std::vector<ShaderDirective> lightmapDirectives() {
    return {
        {{"q3map_lightmapAxis"}, "x|y|z", "the lightmap's projection axis", "x", lightmapAxis},
        {{directive::kLightmapSampleSize}, "units", "the lightmap's sample size", "8",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.lightmapSampleSize = std::max(1, int(*v));
         }},
        {{"q3map_lightmapSampleOffset"}, "units", "how far luxels sample off the surface", "4",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.lightmapSampleOffset = *v;
         }},
        {{directive::kLightmapBrightness, "q3map_lightmapGamma"}, "factor", "scales the lightmap as it is stored",
         "2",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.lightmapBrightness = *v;
         }},
        {{directive::kLightmapFilterRadius}, "lightmap light", "filter radius of the lightmap and of the light",
         "8 8",
         [](ShaderInfo& si, const A& a) {
             auto lm = a.number(0), lt = a.number(1);
             if (lm) si.lightmapFilterRadius = *lm;
             if (lt) si.lightFilterRadius = *lt;
         }},
        {{directive::kLightStyle}, "style", "the light style of the shader's lights (0..254; animated by "
         "_style<N>rgbGen)", "1",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.lightStyle = std::clamp(int(*v), 0, 255);
         }},
        {{directive::kStyleMarker, "q3map_styleMarker2"}, "",
         "where the stages of styled lightmaps go (q3map_styleMarker2: with depthFunc equal)", "",
         [](ShaderInfo& si, const A& a) { si.styleMarker = iequals(a.key, "q3map_styleMarker2") ? 2 : 1; }},
        {{directive::kVertexScale}, "factor", "scales the vertex light", "2",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.vertexScale = *v;
         }},
        {{directive::kNoVertexLight}, "", "vertex colours kept as they are", "",
         [](ShaderInfo& si, const A&) { si.noVertexLight = true; }},
        {{directive::kBounceScale}, "factor", "scales the reflectivity", "0.5",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.bounceScale = *v;
         }},
        {{directive::kBouncePatchSize}, "luxels", "radiosity patch side", "2",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.bouncePatchSize = std::max(1, int(*v));
         }},
        {{directive::kNoDirty}, "", "no dirt", "", [](ShaderInfo& si, const A&) { si.noDirty = true; }},
        {{"q3map_normalImage"}, "image", "the normal map", "textures/x/y_n", image<&ShaderInfo::normalImage>},
        {{"q3map_ssbumpImage"}, "image", "a self-shadowed bump map (basis weights)", "textures/x/y_ss",
         image<&ShaderInfo::ssbumpImage>},
        {{"q3map_rnm"}, "0|1", "basis lightmaps with -rnm or not, whatever the images say", "1",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.rnm = *v != 0;
         }},
        {{directive::kShadeAngle}, "degrees", "phong shading angle", "60",
         [](ShaderInfo& si, const A& a) {
             if (auto v = a.number(0)) si.shadeAngleDegrees = *v;
         }},
        {{directive::kPatchShadows}, "", "the shader's patches cast shadows", "",
         [](ShaderInfo& si, const A&) { si.patchShadows = true; }},
        {{"q3map_noClip"}, "", "models are not clipped", "", [](ShaderInfo& si, const A&) { si.noClip = true; }},
    };
}

std::vector<ShaderDirective> engineDirectives() {
    return {
        {{"surfaceparm"}, "name", "a surface parameter (sky, nolightmap, trans, ...)", "nolightmap",
         [](ShaderInfo& si, const A& a) {
             if (a.words.empty()) {
                 a.warn("surfaceparm without a name");
                 return;
             }
             const std::string p = toLower(a.words[0]);
             si.surfaceParmNames.push_back(p);
             si.parms |= surfaceParmFlag(p);
         }},
        {{"qer_editorImage"}, "image", "the editor's image", "textures/x/y", image<&ShaderInfo::editorImage>},
        {{"q3map_implicitMap", "q3map_implicitMask", "q3map_implicitBlend"}, "image|-",
         "the image of an implicit stage (- for the shader's own name)", "textures/x/y",
         [](ShaderInfo& si, const A& a) {
             if (!a.words.empty()) si.implicitImage = a.words[0] == "-" ? si.name : normalizeGamePath(a.words[0]);
         }},
        {{"deformVertexes"}, "kind ...", "autosprite and autosprite2 make the surface a sprite", "autosprite",
         [](ShaderInfo& si, const A& a) {
             if (!a.words.empty() && (iequals(a.words[0], "autosprite") || iequals(a.words[0], "autosprite2")))
                 si.autosprite = true;
         }},
        {{"cull"}, "none|disable|twosided|back|front", "none, disable and twosided draw both sides", "none",
         [](ShaderInfo& si, const A& a) {
             if (!a.words.empty() &&
                 (iequals(a.words[0], "none") || iequals(a.words[0], "disable") || iequals(a.words[0], "twosided")))
                 si.twoSided = true;
         }},
        {{"skyParms"}, "farbox cloudheight nearbox", "the sky box", "env/sky 512 -",
         [](ShaderInfo& si, const A& a) { si.skyParms = a.words; }},
        {{"nopicmip"}, "", "the engine keeps full-size images", "", [](ShaderInfo& si, const A&) { si.noPicmip = true; }},
        {{"nomipmaps"}, "", "no mipmaps (and full-size images)", "",
         [](ShaderInfo& si, const A&) {
             si.noMipmaps = true;
             si.noPicmip = true;
         }},
    };
}

}  // namespace

const std::vector<ShaderDirective>& shaderDirectives() {
    static const std::vector<ShaderDirective> table = [] {
        std::vector<ShaderDirective> t;
        for (auto part : {lightDirectives, lightmapDirectives, engineDirectives}) {
            std::vector<ShaderDirective> p = part();
            t.insert(t.end(), p.begin(), p.end());
        }
        return t;
    }();
    return table;
}

const ShaderDirective* findShaderDirective(std::string_view name) {
    for (const ShaderDirective& d : shaderDirectives())
        for (const char* n : d.names)
            if (iequals(name, n)) return &d;
    return nullptr;
}

}  // namespace q3
