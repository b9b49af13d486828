// The light stage's passes in the order each relies on the last: inputs ->
// light sources and trace scene -> lightmap layout -> direct light on luxels
// and vertexes -> bounced light -> finishing terms -> light grid -> encoders.
#include "light.h"

#include "grid_blocks.h"
#include "luxel_pieces.h"

#include <chrono>
#include <stdexcept>

#include "common/memory_limit.h"
#include "common/progress.h"
#include "common/strings.h"
#include "grid_encode.h"
#include "light_bounce.h"
#include "light_finish.h"
#include "light_floodlight.h"
#include "light_grid.h"
#include "light_phong.h"
#include "light_styles.h"
#include "styled_lights.h"
#include "light_trace.h"
#include "light_ydnar.h"
#include "lightmaps_ydnar.h"
#include "luxel_mapping.h"
#include "luxel_memory.h"
#include "raven_styles.h"
#include "vertex_approx.h"
#include "vertex_colors.h"
#include "world_settings.h"

namespace q3 {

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
void layoutPass(const LightInputs& in, const LightOptions& opt, const WorldSettings& world, const ModelEntities& models,
                const ShadowCasting& casting, const BspTree& tree, ThreadPool& pool, Log& log, LightRun& run) {
    run.settings = resolveSurfaceSettings(in, SurfaceRules::from(opt, world), models, casting, log);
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
    run.layout = layoutLightmaps(in.bsp, run.settings, LayoutSettings::from(opt), log, &shadingNormals);
    LightmapLayout& layout = run.layout;
    if (layout.grownSurfaces)
        log.warning(format("%zu surfaces were too large for their sample size and %d lightmaps: sample size grown "
                           "(-debugsamplesize lists them)",
                           layout.grownSurfaces, opt.lightmapSize));
    if (std::string problem = luxelMemoryProblem(layout, {opt.deluxe, opt.hdr},
                                                     memoryLimit(uint64_t(opt.maxMemoryMiB * 1048576.0), "-maxmemory"));
        !problem.empty())
        throw std::runtime_error(in.paths.bsp.string() + ": " + problem);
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

// The stores one set of lights fills: static light (style 0, the run's
// own stores) or one light style's.
struct LightLayer {
    std::vector<LuxelStore>& stores;
    VertexStore& vertexes;
    int style = 0;
};

// Light from every light source of the layer on luxels; with `inc`, each
// raw lightmap's taken from the cache when its key is there.
void directPass(const LightInputs& in, const LightOptions& opt, const BspTree& tree, const Illuminator& illum,
                ThreadPool& pool, Log& log, const LightmapLayout& layout, LightLayer layer,
                IncrementalRun* inc = nullptr) {
    layer.stores.resize(layout.raws.size());
    size_t luxels = 0;
    for (const RawLightmap& r : layout.raws) luxels += r.luxelCount();
    if (!opt.noLightmaps) {
        LuxelLightingContext ctx{in.bsp, tree, illum, LuxelSettings::from(opt)};
        Progress progress(log, layer.style ? format("illuminating luxels, style %d", layer.style) : "illuminating luxels",
                          luxels);
        std::optional<LuxelPieces> pieces;
        if (inc) pieces.emplace(*inc, illum, layout.raws.size(), 0);
        pool.forEach(layout.raws.size(), [&](size_t i, unsigned) {
            const RawLightmap& raw = layout.raws[i];
            auto light = [&](LuxelStore& st) { lightLuxelsDirect(raw, st, ctx); };
            if (pieces) pieces->fill(raw, uint32_t(i), opt.deluxe, layer.stores[i], light);
            else light(layer.stores[i]);
            progress.advance(raw.luxelCount());
        }, 1);
        if (pieces) {
            const size_t reused = pieces->commit();
            inc->reused += reused;
            inc->computed += layout.raws.size() - reused;
        }
    } else {
        for (size_t i = 0; i < layout.raws.size(); ++i)
            layer.stores[i].resize(layout.raws[i].width, layout.raws[i].height, opt.deluxe);
    }
}

// Light from every light source of the layer on the vertices of vertex-lit
// surfaces. Returns the vertexes lit.
size_t vertexPass(const LightInputs& in, const LightOptions& opt, const BspTree& tree, const Illuminator& illum,
                  const Illuminator* unshadowed, ThreadPool& pool, const std::vector<SurfaceSettings>& settings,
                  LightLayer layer) {
    layer.vertexes.resize(in.bsp.drawVerts.size(), opt.rnm);
    VertexLightStats stats;
    lightVertexesDirect(in.bsp, settings, illum, tree, VertexLightSettings::from(opt), pool, layer.vertexes, &stats,
                        unshadowed);
    return stats.litVertexes;
}

// The finishing terms on a set of stores (the run's, or a copy).
struct FinishInputs {
    glm::vec3 minLight{0}, minVertex{0};
    bool bounceOnly = false;
    bool styled = false;  // a light style's stores: no ambient, floodlight or minimum light, as q3map2's
};
void finishStores(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                  const WorldSettings& world, const FinishInputs& fi, const std::vector<SurfaceSettings>& surfaces,
                  const LightmapLayout& layout, std::vector<LuxelStore>& stores, VertexStore& vertexes,
                  ThreadPool& pool, SampleTerms* terms) {
    std::optional<Floodlight> flood = floodlightSettings(world, opt.floodlight, opt.srgbColors, opt.floodlightLowQuality);
    if (fi.styled) flood.reset();
    FinishSettings settings = FinishSettings::from(opt);
    settings.bounceOnly = fi.bounceOnly;
    if (fi.styled) settings.debug = {};
    const glm::vec3 ambient = fi.styled ? glm::vec3(0) : world.ambient;
    FinishContext ctx{scene, settings, ambient, fi.minLight, flood ? &*flood : nullptr, {}, opt.keepLightStages, terms};
    ctx.solidAt = [&](const glm::vec3& p) {
        const float q[3] = {p.x, p.y, p.z};
        const int leaf = tree.leafForPoint(q);
        return leaf < 0 || size_t(leaf) >= in.bsp.leafs.size() || in.bsp.leafs[size_t(leaf)].cluster < 0;
    };
    pool.forEach(layout.raws.size(), [&](size_t i, unsigned) { finishLuxels(layout.raws[i], i, stores[i], ctx); }, 1);
    finishVertexes(in.bsp, surfaces, layout, stores, vertexes, ambient, fi.minVertex, settings);
}

// Ambient, floodlight, dirt, minimum light and seams, once, after all light
// (a light style's layer: dirt and seams only).
void finishPass(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                const WorldSettings& world, ThreadPool& pool, LightRun& run, LightLayer layer, SampleTerms* terms) {
    FinishInputs fi{world.minLight, world.minVertex, opt.bounceOnly};
    if (layer.style) fi = {glm::vec3(0), glm::vec3(0), opt.bounceOnly, true};
    finishStores(in, opt, scene, tree, world, fi, run.settings, run.layout, layer.stores, layer.vertexes, pool, terms);
    // q3map2's colour for the smallest lightmaps (-nocollapse, and any
    // styled light in the map, keep their luxels).
    if (!opt.noCollapse && run.styles.empty() && !layer.style) flattenSmallLightmaps(run.layout, layer.stores);
}

// What q3map2's first bounce reflects: the direct light with ambient,
// floodlight and dirt (not minimum light, which q3map2 applies as it writes
// the lightmaps), finished on a copy of the stores.
PassLight firstPassLight(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                         const WorldSettings& world, ThreadPool& pool, const LightRun& run, LightLayer layer,
                         SampleTerms* terms) {
    std::vector<LuxelStore> stores = layer.stores;
    VertexStore vertexes = layer.vertexes;
    FinishInputs fi;
    fi.styled = layer.style != 0;
    finishStores(in, opt, scene, tree, world, fi, run.settings, run.layout, stores, vertexes, pool, terms);
    PassLight p;
    p.luxels.resize(stores.size());
    for (size_t i = 0; i < stores.size(); ++i) p.luxels[i] = passLuxels(run.layout.raws[i], stores[i].light);
    p.vertexes = std::move(vertexes.light);
    return p;
}

// Bounced light: q3map2's bounce passes (-bounce N) or patch radiosity
// (-radiosity); returns the solution the grid gathers from (radiosity of
// static light only). A light style's light bounces on its own, into its
// own layer: its bounce is never static light, and the grid has none of it.
std::unique_ptr<BouncedLight> bounceStage(const LightInputs& in, const LightOptions& opt, const TraceScene& scene,
                                          const BspTree& tree, const WorldSettings& world, ThreadPool& pool, Log& log,
                                          std::vector<Light>& gridLights, LightRun& run, LightLayer layer,
                                          SampleTerms* terms, IncrementalRun* inc = nullptr) {
    if (opt.sunOnly) return nullptr;
    if (std::optional<Q3map2BounceSettings> qb = Q3map2BounceSettings::from(opt)) {
        PassLight first = firstPassLight(in, opt, scene, tree, world, pool, run, layer, terms);
        Q3map2BounceStats st = q3map2Bounce(in, run.settings, run.layout, layer.stores, layer.vertexes, scene, tree,
                                            std::move(first), *qb, pool, log, layer.style ? nullptr : &gridLights,
                                            layer.style ? nullptr : inc);
        if (layer.style) return nullptr;
        run.summary.addCount("bounces", uint64_t(st.bounces));
        run.summary.addCount("bounce lights", st.lights);
        run.summary.addCount("bounce rays", st.rays);
        return nullptr;
    }
    std::optional<BounceSettings> bs = BounceSettings::from(opt);
    if (!bs) return nullptr;
    BounceStats stats;
    std::unique_ptr<BouncedLight> bounced =
        bouncePass(in, run.settings, run.layout, layer.stores, layer.vertexes, scene, *bs, pool, log, &stats);
    if (layer.style) return nullptr;
    run.summary.addCount("radiosity patches", stats.patches);
    run.summary.addCount("radiosity transfers", stats.transfers);
    run.summary.addCount("radiosity bounces", uint64_t(stats.log.bounces));
    run.summary.addCount("radiosity rays", stats.rays);
    if (!bs->grid) bounced.reset();
    return bounced;
}

// The light grid (lump 15) from its own copy of the lights, whose envelopes
// follow -fastgrid rather than -fast. Returns the rays it traced.
uint64_t gridPass(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                  std::vector<Light> gridLights, const WorldSettings& world, const BouncedLight* bounced,
                  ThreadPool& pool, Log& log, LightRun& run, IncrementalRun* inc) {
    if (opt.noGrid || in.bsp.models.empty()) return 0;
    GridLayout grid = layoutGrid(in.bsp, world.gridSize);
    if (grid.sizeChanged && !run.entities.empty()) {
        run.entities[0].set("gridsize",
                            format("%.0f %.0f %.0f", double(grid.size.x), double(grid.size.y), double(grid.size.z)));
        log.info(format("grid size grown to %s to stay under %zu points", run.entities[0].value("gridsize").c_str(),
                        kMaxGridPoints));
    }
    setupEnvelopes(gridLights, in.bsp, tree, opt.fastGrid, opt.noFastPoint, nullptr);
    // With -fastgrid (and -fast) the envelopes already drop what the cuts
    // would bound away, and tracing every light in reach is quicker than the
    // cuts (oa_ctf2 0.62 s against 1.05 s, wrackdm17 6.1 s against 10.0 s).
    IlluminationSettings gridSettings = IlluminationSettings::from(opt);
    if (opt.fastGrid) gridSettings.lightTree = false;
    gridSettings.cubeFaces = opt.hdr || opt.gridFitCube;
    Illuminator gridIllum(scene, tree, gridLights, gridSettings);
    GridBounce bounce;
    if (bounced)
        bounce = [&](const glm::vec3& p) { return bounced->atPoint(p, run.layout, in.bsp, scene); };
    const GridSettings gs{opt.gridDirectionality, opt.gridAmbientDirectionality, world.ambient, world.minGrid,
                          opt.gridFitCube};
    std::optional<CachedGridBlocks> blocks;
    if (inc && !bounced) blocks.emplace(*inc, gridLights);
    run.grid = computeGrid(grid, gridIllum, gs, pool, log, bounce, blocks ? &*blocks : nullptr);
    if (blocks) {
        blocks->finish();
        inc->gridReused = blocks->reused();
        inc->gridLit = blocks->lit();
    }
    run.summary.addCount("grid points", run.grid.size());
    return gridIllum.raysTraced();
}

// Each light style's layer (in style order) and its direct light on luxels;
// returns the layers' illuminators, which their vertex pass uses too.
std::vector<std::unique_ptr<Illuminator>> styledDirectPass(const LightInputs& in, const LightOptions& opt,
                                                           const TraceScene& scene, const BspTree& tree,
                                                           std::map<int, std::vector<Light>>& styled, ThreadPool& pool,
                                                           Log& log, LightCounts& counts, LightRun& run) {
    std::vector<std::unique_ptr<Illuminator>> illum;
    for (auto& [style, group] : styled) {
        log.info(format("light style %d: %zu lights", style, group.size()));
        run.styles.push_back(StyleLight{style, {}, {}});
        setupEnvelopes(group, in.bsp, tree, opt.fast, opt.noFastPoint, &counts);
        illum.push_back(std::make_unique<Illuminator>(scene, tree, group, IlluminationSettings::from(opt)));
        StyleLight& sl = run.styles.back();
        directPass(in, opt, tree, *illum.back(), pool, log, run.layout, {sl.stores, sl.vertexes, style});
    }
    return illum;
}

// Each light style's own grid (no ambient or minimum light, no bounce):
// the Raven formats' grid styles and the ambient cubes of -hdr's sidecars.
// Lump 15 of a Quake 3 BSP holds static light only, as q3map2's does.
uint64_t styleGridPass(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                       std::map<int, std::vector<Light>> styled, const WorldSettings& world, ThreadPool& pool,
                       Log& log, LightRun& run) {
    if (opt.noGrid || in.bsp.models.empty() || run.styles.empty() || !(isRaven(in.bsp.format) || opt.hdr)) return 0;
    GridLayout grid = layoutGrid(in.bsp, world.gridSize);
    IlluminationSettings gridSettings = IlluminationSettings::from(opt);
    if (opt.fastGrid) gridSettings.lightTree = false;
    const GridSettings gs{opt.gridDirectionality, opt.gridAmbientDirectionality, glm::vec3(0), glm::vec3(0),
                          opt.gridFitCube};
    uint64_t rays = 0;
    for (StyleLight& sl : run.styles) {
        std::vector<Light>& lights = styled[sl.style];
        setupEnvelopes(lights, in.bsp, tree, opt.fastGrid, opt.noFastPoint, nullptr);
        Illuminator illum(scene, tree, lights, gridSettings);
        run.styleGrids.push_back(computeGrid(grid, illum, gs, pool, log, {}));
        rays += illum.raysTraced();
    }
    return rays;
}

// Bytes from the float stores: lightmap pages (lump 14 or external), vertex
// colours, the grid lump, and the entity lump when it changed.
void encodePass(const LightInputs& in, const LightOptions& opt, const WorldSettings& world, ThreadPool& pool, Log& log,
                LightRun& run) {
    ColorConversion cc = ColorConversion::fromOptions(opt);
    Bsp& out = run.bsp;
    // As q3map2: -external, and any page size but the engine's 128, keep the
    // lightmaps out of lump 14 (maps/<map>/lm_NNNN.tga instead).
    run.external_ = opt.external || opt.lightmapSize != opt.nativeLightmapSize;
    // -approx: lightmaps the vertex colours already give are dropped.
    // Light styles: the styled lightmaps each raw lightmap keeps; a lightmap
    // with styles is never approximated by vertex light (q3map2's rule).
    const std::vector<std::vector<StyleSlot>> slots = assignStyleSlots(run.layout, run.styles, log);
    std::vector<std::vector<StyledStore>> styled(run.layout.raws.size());
    size_t styledCount = 0;
    for (size_t r = 0; r < slots.size(); ++r)
        for (const StyleSlot& s : slots[r]) {
            styled[r].push_back({s.style, &run.styles[s.layer].stores[r]});
            ++styledCount;
        }
    std::vector<uint8_t> byVertex =
        approximatedLightmaps(in.bsp, run.settings, run.layout, run.stores, run.vertexes, opt.approx, cc);
    for (size_t r = 0; r < byVertex.size() && r < styled.size(); ++r)
        if (!styled[r].empty()) byVertex[r] = 0;
    const size_t approximated = size_t(std::count(byVertex.begin(), byVertex.end(), uint8_t(1)));
    if (opt.approx > 0) run.summary.addCount("lightmaps approximated by vertex light", approximated);
    run.stored = storeLightmaps(out, run.layout, run.stores, StoreSettings::from(opt), cc, &pool, &byVertex, &styled);
    CustomShaders custom(in.paths.name);
    std::vector<uint8_t> styledSurfaces;
    // The Raven formats keep styles natively: no shaders, no page images.
    const bool raven = isRaven(out.format);
    if (raven) run.stored.stylePages.clear();
    if (styledCount && !raven) {
        const Entity none;
        const StyleShaderSettings ss{in.paths.name, run.entities.empty() ? none : run.entities[0], run.external_,
                                     opt.deluxe};
        styledSurfaces = addStyleShaders(out, run.settings, run.layout, run.stored, ss, custom);
        run.summary.addCount("styled lightmaps", styledCount);
        log.info(format("%zu styled lightmaps on %zu pages, %zu styled surfaces", styledCount,
                        run.stored.stylePages.size(),
                        size_t(std::count(styledSurfaces.begin(), styledSurfaces.end(), uint8_t(1)))));
    }
    // -extlmhacksize: unless -external or -lightmapdir ask for the native
    // external pages, as in q3map2.
    std::set<int> hackPages;
    if (opt.extLightmapHack && run.external_ && !opt.external && opt.lightmapDir.empty())
        referencePagesByShaders(out, run.settings, in.paths.name, custom, hackPages, styledSurfaces);
    if (!custom.empty()) run.customShaderScript = custom.script();
    out.lightmaps.clear();
    if (!run.external())
        for (size_t p = 0; p < run.stored.pages.size(); ++p) {
            out.lightmaps.insert(out.lightmaps.end(), run.stored.pages[p].begin(), run.stored.pages[p].end());
            if (opt.deluxe)
                out.lightmaps.insert(out.lightmaps.end(), run.stored.deluxePages[p].begin(), run.stored.deluxePages[p].end());
        }
    encodeVertexColors(out, run.settings, run.layout, run.vertexes, VertexColorSettings::from(opt), cc);
    writeStaticSurfaceStyles(out);
    if (raven && !run.styles.empty()) {
        writeStyledSurfaces(out, {run.settings, run.layout, run.stored, run.styles, cc, opt.deluxe, opt.vertexScale,
                                  opt.noVertex});
        run.summary.addCount("styled lightmaps", styledCount);
    }
    if (!run.grid.empty() || (!opt.noGrid && !in.bsp.models.empty())) {
        out.lightGrid = encodeGrid(run.grid, opt.gridScale, opt.gridAmbientScale, cc);
        writeStaticGridStyles(out, colorToBytes(glm::max(world.ambient, world.minGrid),
                                                opt.gridScale * opt.gridAmbientScale, cc));
        writeStyledGrid(out, run.styles, run.styleGrids, opt.gridScale, opt.gridAmbientScale, cc);
    }
    if (unparseEntities(run.entities) != unparseEntities(in.entities)) out.setEntityText(unparseEntities(run.entities));
    // Movers' vertices back relative to their origins, as they were read
    // (their lightmap coordinates came from where they stand).
    restoreModelPlacement(out, in.placement);
    if (!hackPages.empty()) run.customShaderScript += addNomipmapSurfaces(out, in.paths.name, hackPages);
    run.summary.addCount("lightmap pages", run.stored.pages.size());
}

// Vertex light of static light and of each light style's layer (with
// -cpma, lightmapped surfaces' vertexes unshadowed).
void vertexPasses(const LightInputs& in, const LightOptions& opt, const TraceScene& scene, const BspTree& tree,
                  const std::vector<Light>& lights, const Illuminator& illum,
                  const std::vector<std::unique_ptr<Illuminator>>& styleIllum, ThreadPool& pool, LightRun& run) {
    std::unique_ptr<Illuminator> unshadowed;
    if (opt.cpma) {
        IlluminationSettings flat = IlluminationSettings::from(opt);
        flat.notrace = true;
        unshadowed = std::make_unique<Illuminator>(scene, tree, lights, flat);
    }
    const LightLayer staticLayer{run.stores, run.vertexes, 0};
    run.summary.addCount("vertexes lit", vertexPass(in, opt, tree, illum, unshadowed.get(), pool, run.settings, staticLayer));
    for (size_t k = 0; k < run.styles.size(); ++k)
        vertexPass(in, opt, tree, *styleIllum[k], nullptr, pool, run.settings,
                   {run.styles[k].stores, run.styles[k].vertexes, run.styles[k].style});
}

}  // namespace

// The passes, in the order later passes rely on: layout; direct light on
// luxels and vertexes; (bounce); finishing terms; grid; encoders.
LightRun runLight(const LightInputs& in, const LightOptions& opt, ThreadPool& pool, Log& log,
                  IncrementalRun* incremental) {
    LightRun run;
    StageClock clock(run.summary);
    const WorldSettings world = readWorldSettings(in.entities, opt.srgbColors);

    const ModelEntities models = modelEntities(in.bsp, in.entities);
    const ShadowCasting casting = decideShadowCasting(in, models, opt.patchShadows);
    BspTree tree(in.bsp);
    tree.setOpaqueBrushes(casting.solidForPoints);
    const SourceSettings sources = SourceSettings::from(opt);
    std::vector<Light> lights = createEntityLights(in.lights.entities, sources, log);
    std::vector<Light> shaderLights = createSurfaceLights(in, sources, world.noShaderSun, log);
    lights.insert(lights.end(), shaderLights.begin(), shaderLights.end());
    if (opt.sunOnly)  // -sunonly: the suns alone (they are still counted as made)
        std::erase_if(lights, [](const Light& l) { return l.type != LightType::Sun; });
    LightCounts counts;
    for (const Light& l : lights) {
        counts.point += l.type == LightType::Point;
        counts.spot += l.type == LightType::Spot;
        counts.area += l.type == LightType::Area;
        counts.sun += l.type == LightType::Sun;
    }
    log.info(format("lights: %zu point, %zu spot, %zu area, %zu sun/sky (entity lights from %s)", counts.point,
                    counts.spot, counts.area, counts.sun, in.lights.lightSource.c_str()));
    std::unique_ptr<TraceScene> scene = buildLightTraceScene(in, casting, opt.trace, log);
    std::vector<Light> gridLights = lights;  // -bouncegrid adds q3map2's bounce lights
    clock.end("lights and trace scene");
    run.bsp = in.bsp;  // in world space until encoded (inputs/model_placement.h)
    run.entities = in.entities;

    layoutPass(in, opt, world, models, casting, tree, pool, log, run);
    clock.end("lightmap layout");

    // Static light (style 0) in the run's stores; every other style's
    // lights in a layer of their own, lit, bounced and finished the same way.
    std::map<int, std::vector<Light>> styled = splitLightStyles(lights, gridLights);
    const std::map<int, std::vector<Light>> styledGridLights = styled;  // envelopes of their own
    const LightLayer staticLayer{run.stores, run.vertexes, 0};
    setupEnvelopes(lights, in.bsp, tree, opt.fast, opt.noFastPoint, &counts);
    Illuminator illum(*scene, tree, lights, IlluminationSettings::from(opt));
    directPass(in, opt, tree, illum, pool, log, run.layout, staticLayer, incremental);
    std::vector<std::unique_ptr<Illuminator>> styleIllum =
        styledDirectPass(in, opt, *scene, tree, styled, pool, log, counts, run);
    clock.end("direct light");
    vertexPasses(in, opt, *scene, tree, lights, illum, styleIllum, pool, run);
    clock.end("vertex light");

    // Dirt and floodlight, made once and read by every finishing below.
    SampleTerms terms(run.layout.raws.size());
    if (incremental) takeSampleTerms(*incremental, terms);
    std::unique_ptr<BouncedLight> bounced =
        bounceStage(in, opt, *scene, tree, world, pool, log, gridLights, run, staticLayer, &terms, incremental);
    for (StyleLight& sl : run.styles)
        bounceStage(in, opt, *scene, tree, world, pool, log, gridLights, run, {sl.stores, sl.vertexes, sl.style},
                    &terms);
    if (opt.radiosity || opt.bounce > 0) clock.end("bounced light");

    finishPass(in, opt, *scene, tree, world, pool, run, staticLayer, &terms);
    for (StyleLight& sl : run.styles)
        finishPass(in, opt, *scene, tree, world, pool, run, {sl.stores, sl.vertexes, sl.style}, &terms);
    if (incremental) keepSampleTerms(*incremental, terms);
    clock.end("finishing");

    uint64_t rays = gridPass(in, opt, *scene, tree, gridLights, world, bounced.get(), pool, log, run, incremental);
    rays += styleGridPass(in, opt, *scene, tree, styledGridLights, world, pool, log, run);
    clock.end("light grid");

    encodePass(in, opt, world, pool, log, run);
    clock.end("encode");
    rays += illum.raysTraced();
    for (const auto& si : styleIllum) rays += si->raysTraced();
    run.summary.addCount("lights", lights.size());
    run.summary.addCount("lights culled", counts.culled);
    run.summary.addCount("rays traced", rays);
    return run;
}

}  // namespace q3
