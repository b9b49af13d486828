// The light stage: entry point, entity lights, and the pass order
// (inputs -> lights -> trace scene -> grid -> luxels -> vertexes -> output).
#include "light.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "bsp/bsp_file.h"
#include "common/progress.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "hdr/hdr_files.h"
#include "hdr/rgbe.h"
#include "image/tga_write.h"
#include "light_grid.h"
#include "light_inputs.h"
#include "light_phong.h"
#include "light_floodlight.h"
#include "light_options.h"
#include "light_trace.h"
#include "fixaas.h"
#include "light_bounce.h"
#include "light_finish.h"
#include "light_vertex.h"
#include "lightmaps_ydnar.h"
#include "luxel_lighting.h"
#include "world_settings.h"

namespace q3 {

namespace {

glm::vec3 vecKey(const Entity& e, const char* key, glm::vec3 fallback) {
    auto v = e.vector3(key);
    return v ? glm::vec3(float((*v)[0]), float((*v)[1]), float((*v)[2])) : fallback;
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

float firstNumber(const Entity& e, std::initializer_list<const char*> keys, float fallback) {
    for (const char* k : keys)
        if (auto v = e.number(k)) return float(*v);
    return fallback;
}

// Source's "r g b brightness" form of _light / _ambient.
bool sourceColor(const Entity& e, const char* key, glm::vec3& color, float& brightness) {
    const std::string* v = e.find(key);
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
    if (auto a = e.vector3("angles")) {
        pitch = -float((*a)[0]);
        yaw = float((*a)[1]);
    }
    if (auto y = e.number("angle")) {
        if (*y == -1) return {0, 0, 1};
        if (*y == -2) return {0, 0, -1};
        yaw = float(*y);
    }
    if (auto p = e.number("pitch")) pitch = float(*p);
    float pr = glm::radians(pitch), yr = glm::radians(yaw);
    return {std::cos(pr) * std::cos(yr), std::cos(pr) * std::sin(yr), std::sin(pr)};
}

// Directions over the upper hemisphere with a cosine-weighted density, the
// same every run (a Fibonacci spiral).
std::vector<glm::vec3> skyDirections(int n) {
    std::vector<glm::vec3> out;
    const float golden = 2.39996322972865332f;
    for (int i = 0; i < n; ++i) {
        float u = (float(i) + 0.5f) / float(n);
        float r = std::sqrt(u), phi = golden * float(i);
        out.push_back({r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1 - u))});
    }
    return out;
}

void addEnvironmentLights(const Entity& e, size_t index, const LightOptions& opt, std::vector<Light>& out) {
    glm::vec3 color(1);
    float brightness = 0;
    if (!sourceColor(e, "_light", color, brightness)) {
        brightness = float(e.number("_light").value_or(e.number("light").value_or(200)));
        color = glm::vec3(1);
    }
    glm::vec3 toSun = -sourceDirection(e);
    float spread = float(e.number("SunSpreadAngle").value_or(0));
    int samples = spread > 0 ? 16 : 1;
    std::mt19937 rng(uint32_t(0x70000 + index));
    float dev = glm::radians(spread) * 0.5f;
    for (int k = 0; k < samples; ++k) {
        glm::vec3 d = k > 0 ? jitteredDirection(toSun, dev, rng) : toSun;
        Light sun;
        sun.type = LightType::Sun;
        sun.normal = glm::normalize(d);
        sun.origin = sun.normal * kWorldEnvelope;
        sun.color = color;
        sun.photons = brightness / float(samples) * opt.skyScale * opt.scale;
        out.push_back(sun);
    }
    // Sky ambient: the cosine-weighted visible fraction of the sky.
    glm::vec3 ambColor = color;
    float ambBrightness = brightness * 0.5f;
    sourceColor(e, "_ambient", ambColor, ambBrightness);
    if (ambBrightness <= 0) return;
    std::vector<glm::vec3> dirs = skyDirections(opt.fast ? 162 : 162);
    float cosSum = 0;
    for (const glm::vec3& d : dirs) cosSum += d.z;
    for (const glm::vec3& d : dirs) {
        Light sky;
        sky.type = LightType::Sun;
        sky.normal = d;
        sky.origin = d * kWorldEnvelope;
        sky.color = ambColor;
        sky.photons = ambBrightness / cosSum * opt.skyScale * opt.scale;
        out.push_back(sky);
    }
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

// The brushes that light cannot pass: solid contents, no translucent side.
std::vector<bool> opaqueBrushes(const LightInputs& in) {
    const Bsp& b = in.bsp;
    std::vector<bool> out(b.brushes.size(), false);
    for (size_t i = 0; i < b.brushes.size(); ++i) {
        const BspBrush& br = b.brushes[i];
        if (!(b.shaders[size_t(br.shaderNum)].contentFlags & 1)) continue;
        bool opaque = true;
        for (int s = 0; s < br.numSides && opaque; ++s) {
            int sh = b.brushSides[size_t(br.firstSide + s)].shaderNum;
            if (sh < 0) continue;
            const ShaderInfo& si = in.surfaceShaders[size_t(sh)];
            if (si.has(ParmTrans) || si.has(ParmNonSolid) || si.has(ParmFog) || si.has(ParmAlphaShadow) ||
                si.has(ParmLightFilter))
                opaque = false;
        }
        out[i] = opaque;
    }
    return out;
}

}  // namespace

namespace {

// q3map2's attenuation flags from spawnflags (1 linear, 2 no angle; -wolf
// swaps the defaults), 16 not in the grid, and a lightJunior's grid-only.
Light entityLightBase(const Entity& e, bool junior, const LightOptions& opt) {
    int spawnflags = int(e.number("spawnflags").value_or(0));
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
        l.fade = float(e.number("fade").value_or(0));
        if (l.fade == 0) l.fade = 1;
    }
    l.angleScale = float(e.number("_anglescale").value_or(0));
    if (l.angleScale != 0) l.attenAngle = true;
    l.origin = vecKey(e, "origin", glm::vec3(0));
    if (e.has("_color")) {
        l.color = vecKey(e, "_color", glm::vec3(1));
        if (!(spawnflags & 32)) l.color = normalizeColor(l.color);
    }
    l.extraDist = float(e.number("_extradist").value_or(opt.extraDist));
    l.filterRadius = std::max(0.0f, firstNumber(e, {"_filterradius", "_filteradius", "_filter_radius"}, 0));
    l.type = LightType::Point;
    return l;
}

// A light with Source keys ("r g b brightness" _light, constant / linear /
// quadratic or fitted falloff, a cone): fills `l` and returns true; false
// when the entity has none of them.
bool sourceEntityLight(const Entity& e, const std::string& cls, const std::vector<Entity>& entities, float intensity,
                       int samples, const LightOptions& opt, Log& log, Light& l) {
    glm::vec3 srcColor;
    float srcBrightness;
    bool srcLight = sourceColor(e, "_light", srcColor, srcBrightness);
    bool srcFalloff = parseSourceFalloff(e, l, log);
    bool srcCone = iequals(cls, "light_spot") || e.has("_cone") || e.has("_inner_cone");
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
    float inner = float(e.number("_inner_cone").value_or(0));
    if (inner == 0) inner = 10;
    float outer = float(e.number("_cone").value_or(0));
    if (outer == 0 || outer < inner) outer = std::max(outer, inner);
    if (inner >= 180 && outer >= 180) return true;
    inner = std::min(inner, 90.0f);
    outer = std::min(outer, 90.0f);
    l.type = LightType::Spot;
    l.sourceCone = true;
    l.coneInnerCos = std::cos(glm::radians(inner));
    l.coneOuterCos = std::cos(glm::radians(outer));
    l.coneExponent = float(e.number("_exponent").value_or(0));
    std::string target = e.value("target");
    const Entity* t = target.empty() ? nullptr : findTarget(entities, target);
    if (t) {
        glm::vec3 d = vecKey(*t, "origin", glm::vec3(0)) - l.origin;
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
                float deviance, const LightOptions& opt, Log& log, Light& l, bool& becameSun, std::vector<Light>& out) {
    becameSun = false;
    const Entity* t = findTarget(entities, e.value("target"));
    if (!t) {
        log.warning(format("light at (%d %d %d) has missing target \"%s\"", int(l.origin.x), int(l.origin.y),
                           int(l.origin.z), e.value("target").c_str()));
        return false;
    }
    glm::vec3 d = vecKey(*t, "origin", glm::vec3(0)) - l.origin;
    float dist = glm::length(d);
    l.normal = dist > 0 ? d / dist : glm::vec3(0, 0, -1);
    float radius = float(e.number("radius").value_or(0));
    if (radius == 0) radius = 64;
    if (dist == 0) dist = 64;
    l.radiusByDist = (radius + 16) / dist;
    l.type = LightType::Spot;
    l.attenLinear = false;
    l.attenAngle = true;
    l.fade = 1;
    if (e.number("_sun").value_or(0) == 0) return true;
    // A spot with _sun is a sun shining along the spot's axis.
    Light sun;
    sun.type = LightType::Sun;
    sun.color = l.color;
    std::mt19937 rng(uint32_t(0x50000 + ei));
    float dev = deviance * 3.14159265358979323846f / 180.0f;
    glm::vec3 base = -l.normal;
    for (int k = 0; k < samples; ++k) {
        glm::vec3 dir = k > 0 && dev > 0 ? jitteredDirection(base, dev, rng) : base;
        sun.normal = glm::normalize(dir);
        sun.origin = sun.normal * kWorldEnvelope;
        sun.photons = intensity * opt.skyScale * opt.scale;
        out.push_back(sun);
    }
    becameSun = true;
    return true;
}

}  // namespace

std::vector<Light> createEntityLights(const std::vector<Entity>& entities, const LightOptions& opt, Log& log) {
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
        float intensity = firstNumber(e, {"_light", "light"}, 300);
        if (intensity == 0) intensity = 300;
        if (float sc = float(e.number("scale").value_or(0)); sc != 0) intensity *= sc;
        float deviance = std::max(0.0f, firstNumber(e, {"_deviance", "_deviation", "_jitter"}, 0));
        int samples = std::max(1, int(e.number("_samples").value_or(1)));
        intensity /= float(samples);
        l.photons = intensity;
        l.falloffTolerance = kFalloffTolerance / float(samples);
        if (sourceEntityLight(e, cls, entities, intensity, samples, opt, log, l)) {
            addWithJitter(out, l, samples, deviance, uint32_t(0x10000 + ei));
            continue;
        }
        bool becameSun = false;
        if (!e.value("target").empty() &&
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

namespace {

// Times the stages of a run into its summary.
class StageClock {
public:
    explicit StageClock(RunSummary& s) : summary_(s), start_(std::chrono::steady_clock::now()) {}
    void end(const char* name) {
        auto now = std::chrono::steady_clock::now();
        summary_.addStage(name, std::chrono::duration<double>(now - start_).count());
        start_ = now;
    }

private:
    RunSummary& summary_;
    std::chrono::steady_clock::time_point start_;
};

// Surface settings, lightmap layout and the sample point of every luxel.
void layoutPass(const LightInputs& in, const LightOptions& opt, const WorldSettings& world, const BspTree& tree,
                ThreadPool& pool, Log& log, LightRun& run) {
    run.settings = resolveSurfaceSettings(in, opt, world.sampleSize, log);
    if (opt.rnm) {
        size_t bumped = 0, vertexBumped = 0;
        for (const SurfaceSettings& ss : run.settings) {
            bumped += ss.bumped;
            vertexBumped += ss.bumped && ss.lighting == SurfaceLighting::Vertex;
        }
        log.info(format("rnm: %zu bumped surfaces (%zu vertex lit) get basis light", bumped, vertexBumped));
        run.summary.addCount("bumped surfaces", bumped);
    }
    std::vector<Vec3f> shadingNormals = smoothNormals(in.bsp, run.settings);
    run.layout = layoutLightmaps(in.bsp, run.settings, opt, log, &shadingNormals);
    LightmapLayout& layout = run.layout;
    if (layout.grownSurfaces)
        log.warning(format("%zu surfaces were too large for their sample size and %d lightmaps: sample size grown "
                           "(-debugsamplesize lists them)",
                           layout.grownSurfaces, opt.lightmapSize));
    {
        Progress progress(log, "mapping luxels", layout.raws.size());
        pool.forEach(layout.raws.size(), [&](size_t i, unsigned) {
            mapLuxels(layout.raws[i], in.bsp, tree);
            progress.advance();
        }, 4);
    }
    size_t luxels = 0, mapped = 0, solid = 0;
    for (const RawLightmap& r : layout.raws) {
        luxels += r.luxelCount();
        for (size_t i = 0; i < r.luxelCount(); ++i) {
            if (r.luxelTri[i] < 0) continue;
            ++mapped;
            solid += r.samples[i].cluster < 0;
        }
    }
    log.info(format("%zu raw lightmaps, %zu luxels, %zu mapped, %zu in solid", layout.raws.size(), luxels, mapped,
                    solid));
    run.summary.addCount("raw lightmaps", layout.raws.size());
    run.summary.addCount("luxels", luxels);
}

// Light from every light source on luxels.
void directPass(const LightInputs& in, const LightOptions& opt, const BspTree& tree, const Illuminator& illum,
                ThreadPool& pool, Log& log, LightRun& run) {
    const LightmapLayout& layout = run.layout;
    run.stores.resize(layout.raws.size());
    size_t luxels = 0;
    for (const RawLightmap& r : layout.raws) luxels += r.luxelCount();
    if (!opt.noLightmaps) {
        LuxelLightingContext ctx{in.bsp, tree, illum, opt};
        Progress progress(log, "illuminating luxels", luxels);
        pool.forEach(layout.raws.size(), [&](size_t i, unsigned) {
            lightLuxelsDirect(layout.raws[i], run.stores[i], ctx);
            progress.advance(layout.raws[i].luxelCount());
        }, 1);
    } else {
        for (size_t i = 0; i < layout.raws.size(); ++i)
            run.stores[i].resize(layout.raws[i].width, layout.raws[i].height, opt.deluxe);
    }
}

// Light from every light source on the vertices of vertex-lit surfaces.
void vertexPass(const LightInputs& in, const LightOptions& opt, const BspTree& tree, const Illuminator& illum,
                ThreadPool& pool, LightRun& run) {
    run.vertexes.resize(in.bsp.drawVerts.size(), opt.rnm);
    VertexLightStats stats;
    lightVertexesDirect(in.bsp, run.settings, illum, tree, opt, pool, run.vertexes, &stats);
    run.summary.addCount("vertexes lit", stats.litVertexes);
}

// Ambient, floodlight, dirt, minimum light and seams, once, after all light.
void finishPass(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const WorldSettings& world,
                ThreadPool& pool, LightRun& run) {
    std::optional<Floodlight> flood = floodlightSettings(world, opt.floodlight);
    FinishContext ctx{scene, opt, world.ambient, world.minLight, flood ? &*flood : nullptr, opt.keepLightStages,
                      opt.bounceOnly};
    pool.forEach(run.layout.raws.size(), [&](size_t i, unsigned) {
        finishLuxels(run.layout.raws[i], i, run.stores[i], ctx);
    }, 1);
    finishVertexes(in.bsp, run.settings, run.layout, run.stores, run.vertexes, world.ambient, world.minVertex, opt);
    // q3map2's colour for the smallest lightmaps (-nocollapse keeps their luxels).
    if (!opt.noCollapse) flattenSmallLightmaps(run.layout, run.stores);
}

// The light grid (lump 15) from its own copy of the lights, whose envelopes
// follow -fastgrid rather than -fast. Returns the rays it traced.
uint64_t gridPass(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                  std::vector<Light> gridLights, const WorldSettings& world, const BouncedLight* bounced,
                  ThreadPool& pool, Log& log, LightRun& run) {
    if (opt.noGrid || in.bsp.models.empty()) return 0;
    GridLayout grid = layoutGrid(in.bsp, world.gridSize);
    if (grid.sizeChanged && !run.entities.empty()) {
        run.entities[0].set("gridsize",
                            format("%.0f %.0f %.0f", double(grid.size.x), double(grid.size.y), double(grid.size.z)));
        log.info(format("grid size grown to %s to stay under %zu points", run.entities[0].value("gridsize").c_str(),
                        kMaxGridPoints));
    }
    setupEnvelopes(gridLights, in.bsp, tree, opt.fastGrid, opt, nullptr);
    Illuminator gridIllum(scene, tree, gridLights, opt);
    GridBounce bounce;
    if (bounced)
        bounce = [&](const glm::vec3& p) { return bounced->atPoint(p, run.layout, in.bsp, scene); };
    run.grid = computeGrid(grid, gridIllum, tree, world.ambient, world.minGrid, opt, pool, log, bounce);
    run.summary.addCount("grid points", run.grid.size());
    return gridIllum.raysTraced();
}

// Bytes from the float stores: lightmap pages (lump 14 or external), vertex
// colours, the grid lump, and the entity lump when it changed.
void encodePass(const LightInputs& in, const LightOptions& opt, ThreadPool& pool, LightRun& run) {
    ColorConversion cc = ColorConversion::fromOptions(opt);
    Bsp& out = run.bsp;
    // As q3map2: -external, and any page size but the engine's 128, keep the
    // lightmaps out of lump 14 (maps/<map>/lm_NNNN.tga instead).
    run.external_ = opt.external || opt.lightmapSize != kLightmapPageSize;
    run.stored = storeLightmaps(out, run.layout, run.stores, opt, cc, &pool);
    out.lightmaps.clear();
    if (!run.external())
        for (size_t p = 0; p < run.stored.pages.size(); ++p) {
            out.lightmaps.insert(out.lightmaps.end(), run.stored.pages[p].begin(), run.stored.pages[p].end());
            if (opt.deluxe)
                out.lightmaps.insert(out.lightmaps.end(), run.stored.deluxePages[p].begin(), run.stored.deluxePages[p].end());
        }
    encodeVertexColors(out, run.settings, run.layout, run.vertexes, opt, cc);
    if (!run.grid.empty() || (!opt.noGrid && !in.bsp.models.empty())) out.lightGrid = encodeGrid(run.grid, opt, cc);
    if (unparseEntities(run.entities) != unparseEntities(in.entities)) out.setEntityText(unparseEntities(run.entities));
    run.summary.addCount("lightmap pages", run.stored.pages.size());
}

}  // namespace

// The passes, in the order later passes rely on: layout; direct light on
// luxels and vertexes; (bounce); finishing terms; grid; encoders.
LightRun runLight(const LightInputs& in, const LightOptions& opt, ThreadPool& pool, Log& log) {
    LightRun run;
    StageClock clock(run.summary);
    const WorldSettings world = readWorldSettings(in.entities);

    BspTree tree(in.bsp);
    tree.setOpaqueBrushes(opaqueBrushes(in));
    std::vector<Light> lights = createEntityLights(in.lights.entities, opt, log);
    std::vector<Light> shaderLights = createSurfaceLights(in, opt, log);
    lights.insert(lights.end(), shaderLights.begin(), shaderLights.end());
    LightCounts counts;
    for (const Light& l : lights) {
        counts.point += l.type == LightType::Point;
        counts.spot += l.type == LightType::Spot;
        counts.area += l.type == LightType::Area;
        counts.sun += l.type == LightType::Sun;
    }
    log.info(format("lights: %zu point, %zu spot, %zu area, %zu sun/sky (entity lights from %s)", counts.point,
                    counts.spot, counts.area, counts.sun, in.lights.lightSource.c_str()));
    std::unique_ptr<TraceScene> scene = buildLightTraceScene(in, opt, log);
    const std::vector<Light> gridLights = lights;
    clock.end("lights and trace scene");
    run.bsp = in.bsp;
    run.entities = in.entities;

    layoutPass(in, opt, world, tree, pool, log, run);
    clock.end("lightmap layout");

    setupEnvelopes(lights, in.bsp, tree, opt.fast, opt, &counts);
    Illuminator illum(*scene, tree, lights, opt);
    directPass(in, opt, tree, illum, pool, log, run);
    clock.end("direct light");
    vertexPass(in, opt, tree, illum, pool, run);
    clock.end("vertex light");

    std::unique_ptr<BouncedLight> bounced;
    if (std::optional<BounceSettings> bs = BounceSettings::from(opt)) {
        BounceStats stats;
        bounced = bouncePass(in, run.settings, run.layout, run.stores, run.vertexes, *scene, *bs, pool, log, &stats);
        run.summary.addCount("radiosity patches", stats.patches);
        run.summary.addCount("radiosity transfers", stats.transfers);
        run.summary.addCount("radiosity bounces", uint64_t(stats.log.bounces));
        run.summary.addCount("radiosity rays", stats.rays);
        clock.end("bounced light");
        if (!bs->grid) bounced.reset();
    }

    finishPass(in, opt, *scene, world, pool, run);
    clock.end("finishing");

    uint64_t rays = gridPass(in, opt, *scene, tree, gridLights, world, bounced.get(), pool, log, run);
    clock.end("light grid");

    encodePass(in, opt, pool, run);
    clock.end("encode");
    rays += illum.raysTraced();
    run.summary.addCount("lights", lights.size());
    run.summary.addCount("lights culled", counts.culled);
    run.summary.addCount("rays traced", rays);
    return run;
}

int lightMain(const CommandLine& cl, Log& log) {
    if (cl.files.size() != 1) {
        log.error(cl.files.empty() ? "-light needs a map (name.bsp or name.map)"
                                   : "-light takes one map; several were given");
        return 2;
    }
    LightParseResult parsed = parseLightOptions(cl.stageArgs, log);
    for (const std::string& e : parsed.errors) log.error(e);
    if (!parsed.errors.empty()) return 2;
    const LightOptions& opt = parsed.options;

    auto t0 = std::chrono::steady_clock::now();
    LightInputs in;
    try {
        in = loadLightInputs(cl.files.front(), cl.common, log);
    } catch (const std::exception& e) {
        log.error(e.what());
        return 1;
    }
    BspCheck check = checkBsp(in.bsp, in.paths.bsp.string(), 3);
    if (check.warningCount)
        log.warning(format("%s: %zu tolerated quirks, first: %s", in.paths.bsp.string().c_str(), check.warningCount,
                           check.warnings.front().c_str()));
    double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Every output must be writable before the lighting starts, not after.
    try {
        checkWritable(in.paths.bsp, cl.common.force);
        std::filesystem::path sidecars = in.paths.bsp.parent_path() / in.paths.name;
        if (opt.hdr) checkWritable(sidecars / "lightmaps.rgbe");
        if (opt.external || opt.lightmapSize != 128)
            checkWritable((opt.lightmapDir.empty() ? sidecars : std::filesystem::path(opt.lightmapDir)) / "lm_0000.tga");
    } catch (const std::exception& e) {
        log.error(e.what());
        return 1;
    }

    ThreadPool pool(unsigned(std::max(0, cl.common.threads)));
    log.info(format("%s: %zu surfaces, %zu shaders, %u threads", in.paths.bsp.string().c_str(), in.bsp.surfaces.size(),
                    in.bsp.shaders.size(), pool.size()));
    LightRun run;
    try {
        run = runLight(in, opt, pool, log);
    } catch (const std::exception& e) {
        log.error(e.what());
        return 1;
    }
    auto t1 = std::chrono::steady_clock::now();
    try {
        writeLightOutputs(run, in, opt);
    } catch (const std::exception& e) {
        log.error(e.what());
        return 1;
    }
    run.summary.addStage("load", loadSeconds);
    run.summary.addStage("write", std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    log.info(format("wrote %s: %zu lightmap pages (%.1f%% of texels used; %zu uniform collapsed, %zu shared)%s",
                    in.paths.bsp.string().c_str(), run.stored.pages.size(), 100.0 * run.stored.packingRatio(),
                    run.stored.collapsedUniform, run.stored.shared, run.external() ? ", external" : ""));
    if (opt.hdr) {
        const std::filesystem::path dir = in.paths.bsp.parent_path() / in.paths.name;
        log.info(format("HDR sidecars in %s%s", dir.string().c_str(),
                        opt.ioq3Hdr ? "; ioquake3 opengl2 (r_hdr 1) reads its lm_NNNN.hdr, lightgrid.raw and vertlight.raw "
                                      "there only as loose files (not from a pk3)"
                                    : ""));
    }
    log.info(run.summary.text());
    noteStaleAas(in.paths.bsp, log);
    return 0;
}

void noteStaleAas(const std::filesystem::path& bsp, Log& log) {
    std::vector<std::filesystem::path> aas = aasFilesFor(bsp);
    if (aas.empty()) return;
    std::ifstream f(bsp, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
    for (const std::filesystem::path& a : aas) {
        std::ifstream g(a, std::ios::binary);
        std::vector<uint8_t> head((std::istreambuf_iterator<char>(g)), {});
        if (!aasMatches(head, bytes))
            log.info(format("note: %s was made for the BSP before this relight, and bots refuse it (\"aas file is out "
                            "of date\"): run q3map2 -fixaas %s",
                            a.string().c_str(), bsp.string().c_str()));
    }
}

void writeLightOutputs(const LightRun& run, const LightInputs& in, const LightOptions& opt) {
    AtomicFileSet files(WriteFaults{});
    if (run.external()) {
        std::filesystem::path dir = opt.lightmapDir.empty() ? in.paths.bsp.parent_path() / in.paths.name
                                                            : std::filesystem::path(opt.lightmapDir);
        int index = 0;
        for (size_t p = 0; p < run.stored.pages.size(); ++p) {
            files.add(dir / format("lm_%04d.tga", index++),
                      encodeTga24(run.stored.pages[p], run.stored.pageSize, run.stored.pageSize));
            if (opt.deluxe)
                files.add(dir / format("lm_%04d.tga", index++),
                          encodeTga24(run.stored.deluxePages[p], run.stored.pageSize, run.stored.pageSize));
        }
    }
    if (opt.hdr) {
        for (const auto& [name, bytes] : hdrSidecars(run, opt)) files.add(in.paths.bsp.parent_path() / in.paths.name / name, bytes);
    }
    files.add(in.paths.bsp, serializeBsp(run.bsp));
    files.commit();
}

namespace {

std::vector<uint8_t> rawFloats(const std::vector<float>& v) {
    std::vector<uint8_t> out(v.size() * 4);
    for (size_t i = 0; i < v.size(); ++i) {
        uint32_t u;
        std::memcpy(&u, &v[i], 4);
        for (int b = 0; b < 4; ++b) out[i * 4 + size_t(b)] = uint8_t(u >> (8 * b));
    }
    return out;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<uint8_t>>> hdrSidecars(const LightRun& run, const LightOptions& opt) {
    std::vector<std::pair<std::string, std::vector<uint8_t>>> out;
    const StoredLightmaps& st = run.stored;
    const int P = st.pageSize;
    RgbeSet rgbe;
    rgbe.pageSize = P;
    rgbe.layers = {"light"};
    if (opt.rnm) rgbe.layers = {"light", "rnm0", "rnm1", "rnm2"};
    const size_t texels = size_t(P) * size_t(P);
    auto appendRgbe = [&](std::vector<uint8_t>& page, const std::vector<float>& rgb) {
        size_t at = page.size();
        page.resize(at + texels * 4);
        for (size_t i = 0; i < texels; ++i) {
            auto v = encodeRgbe(rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]);
            std::memcpy(&page[at + i * 4], v.data(), 4);
        }
    };
    for (size_t k = 0; k < st.hdrPages.size(); ++k) {
        int lumpPage = int(opt.deluxe ? 2 * k : k);
        std::vector<HdrLayer> layers = {{"", st.hdrPages[k]}};
        if (opt.deluxe) layers.push_back({"deluxe", st.hdrDeluxePages[k]});
        if (opt.rnm)
            for (size_t b = 0; b < 3; ++b) layers.push_back({format("rnm%zu", b), st.hdrBasisPages[b][k]});
        out.emplace_back(format("lm_%04d.exr", lumpPage), encodeExr(P, P, layers));
        std::vector<uint8_t> page;
        appendRgbe(page, st.hdrPages[k]);
        if (opt.rnm)
            for (size_t b = 0; b < 3; ++b) appendRgbe(page, st.hdrBasisPages[b][k]);
        rgbe.pages.push_back(std::move(page));
        if (opt.ioq3Hdr && P == 128) {
            std::vector<float> scaled = st.hdrPages[k];
            for (float& f : scaled) f *= 255.0f;
            out.emplace_back(format("lm_%04d.hdr", lumpPage), encodeIoq3Hdr(scaled, P));
        }
    }
    out.emplace_back("lightmaps.rgbe", encodeRgbeSet(rgbe));
    std::vector<float> verts;
    verts.reserve(run.vertexes.light.size() * 3);
    for (const glm::vec3& v : run.vertexes.light)
        for (int c = 0; c < 3; ++c) verts.push_back(v[c] / 255.0f);
    out.emplace_back("vertexlight.q3lf", encodeFloatSidecar("VERT", 3, verts));
    if (opt.rnm) {
        // Per drawvert the three basis colours: a bumped vertex-lit surface's
        // own, every other vertex's flat light in all three.
        std::vector<uint8_t> own(run.vertexes.light.size(), 0);
        for (size_t si = 0; si < run.bsp.surfaces.size() && si < run.settings.size(); ++si) {
            const SurfaceSettings& ss = run.settings[si];
            if (!ss.bumped || ss.lighting != SurfaceLighting::Vertex || run.vertexes.basis[0].empty()) continue;
            const BspSurface& s = run.bsp.surfaces[si];
            for (int k = 0; k < s.numVerts; ++k) own[size_t(s.firstVert + k)] = 1;
        }
        std::vector<float> rnm;
        rnm.reserve(run.vertexes.light.size() * 9);
        for (size_t v = 0; v < run.vertexes.light.size(); ++v)
            for (size_t b = 0; b < 3; ++b) {
                const glm::vec3& c = own[v] ? run.vertexes.basis[b][v] : run.vertexes.light[v];
                for (int k = 0; k < 3; ++k) rnm.push_back(c[k] / 255.0f);
            }
        out.emplace_back("vertexrnm.q3lf", encodeFloatSidecar("VRNM", 9, rnm));
    }
    std::vector<float> grid;
    grid.reserve(run.grid.size() * 10);
    for (const GridSample& g : run.grid) {
        for (int c = 0; c < 3; ++c) grid.push_back(g.ambient[c] / 255.0f);
        for (int c = 0; c < 3; ++c) grid.push_back(g.directed[c] / 255.0f);
        for (int c = 0; c < 3; ++c) grid.push_back(g.dir[c]);
        grid.push_back(g.valid ? 1.0f : 0.0f);
    }
    out.emplace_back("lightgrid.q3lf", encodeFloatSidecar("GRID", 10, grid));
    // The ambient cubes: six RGB faces per grid point, then 1 for a point
    // lit where it stands or 0 for one in solid (its cube from neighbours).
    std::vector<float> cubes;
    cubes.reserve(run.grid.size() * 19);
    for (const GridSample& g : run.grid) {
        for (const glm::vec3& f : g.cube)
            for (int c = 0; c < 3; ++c) cubes.push_back(f[c] / 255.0f);
        cubes.push_back(g.valid ? 1.0f : 0.0f);
    }
    out.emplace_back("lightgrid_cube.q3lf", encodeFloatSidecar("CUBE", 19, cubes));
    if (opt.ioq3Hdr) {
        // ioquake3 opengl2 (r_hdr 1): raw little-endian floats on the byte
        // scale, sized exactly as its loader demands.
        std::vector<float> gridRaw(run.grid.size() * 6, 0.0f);
        for (size_t i = 0; i < run.grid.size(); ++i) {
            const GridSample& g = run.grid[i];
            if (!g.valid) continue;
            for (int c = 0; c < 3; ++c) {
                gridRaw[i * 6 + size_t(c)] = g.ambient[c] * opt.gridScale * opt.gridAmbientScale;
                gridRaw[i * 6 + 3 + size_t(c)] = g.directed[c] * opt.gridScale;
            }
        }
        out.emplace_back("lightgrid.raw", rawFloats(gridRaw));
        std::vector<float> vertRaw(run.vertexes.light.size() * 3, 0.0f);
        for (size_t si = 0; si < run.bsp.surfaces.size(); ++si) {
            const BspSurface& s = run.bsp.surfaces[si];
            const SurfaceSettings* ss = si < run.settings.size() ? &run.settings[si] : nullptr;
            const float scale = (ss && ss->shader ? ss->shader->vertexScale : 1.0f) * opt.vertexScale;
            for (int k = 0; k < s.numVerts; ++k) {
                const size_t v = size_t(s.firstVert + k);
                if (v >= run.vertexes.light.size()) continue;
                for (int c = 0; c < 3; ++c) vertRaw[v * 3 + size_t(c)] = run.vertexes.light[v][c] * scale;
            }
        }
        out.emplace_back("vertlight.raw", rawFloats(vertRaw));
    }
    return out;
}

}  // namespace q3
