#include "light_bounce.h"

#include <cmath>
#include <fstream>
#include <optional>

#include "common/strings.h"
#include "directions.h"
#include "luxel_pieces.h"
#include "radiosity_gather.h"
#include "radiosity_transfers.h"

namespace q3 {

std::optional<Q3map2BounceSettings> Q3map2BounceSettings::from(const LightOptions& opt) {
    if (opt.radiosity || opt.bounce <= 0) return std::nullopt;
    Q3map2BounceSettings b;
    b.bounces = opt.bounce;
    b.lights.scale = kQ3map2BounceScale * opt.bounceScale;
    b.lights.colorRatio = std::clamp(opt.bounceColorRatio, 0.0f, 1.0f);
    b.lights.srgbTextures = opt.srgbTextures;
    b.lights.falloffTolerance = SourceSettings::from(opt).falloffTolerance;
    b.fast = opt.fastBounce;
    b.noFastPoint = opt.noFastPoint;
    b.grid = opt.bounceGrid;
    b.deluxe = opt.deluxe;
    b.dump = opt.dumpBounceLights;
    b.illumination = IlluminationSettings::from(opt);
    b.luxels = LuxelSettings::from(opt);
    b.vertexes = VertexLightSettings::from(opt);
    b.vertexes.cpma = false;
    return b;
}

namespace {

// q3map2 adds a bounce's light direction to the deluxe map at a quarter.
constexpr float kBounceDeluxeScale = 0.25f;

// One bounce pass on the luxels: each raw lightmap lit by `illum`, added to
// its bounced light; returns the pass's light as the next pass reads it.
// With `pieces` (-incremental), a raw lightmap's pass light is taken from
// the cache when the bounce lights that may reach it are those it was made
// from.
std::vector<std::vector<glm::vec3>> bounceLuxels(const LightInputs& in, const LightmapLayout& layout,
                                                 std::vector<LuxelStore>& stores, const BspTree& tree,
                                                 const Illuminator& illum, const Q3map2BounceSettings& bs,
                                                 ThreadPool& pool, LuxelPieces* pieces) {
    std::vector<std::vector<glm::vec3>> next(layout.raws.size());
    LuxelLightingContext ctx{in.bsp, tree, illum, bs.luxels};
    pool.forEach(layout.raws.size(), [&](size_t i, unsigned) {
        const RawLightmap& raw = layout.raws[i];
        LuxelStore pass;
        auto light = [&](LuxelStore& st) { lightLuxelsDirect(raw, st, ctx); };
        if (pieces) pieces->fill(raw, uint32_t(i), bs.luxels.deluxe, pass, light);
        else light(pass);
        LuxelStore& st = stores[i];
        if (st.indirect.size() != st.size()) st.indirect.assign(st.size(), glm::vec3(0));
        for (size_t k = 0; k < st.size() && k < pass.direct.size(); ++k) st.indirect[k] += pass.direct[k];
        if (st.directional() && pass.directional())
            for (size_t k = 0; k < st.size(); ++k) st.dir[k] += pass.dir[k] * kBounceDeluxeScale;
        if (st.bumped() && pass.bumped())
            for (int b = 0; b < 3; ++b) {
                if (st.basisIndirect[b].size() != st.size()) st.basisIndirect[b].assign(st.size(), glm::vec3(0));
                for (size_t k = 0; k < st.size(); ++k) st.basisIndirect[b][k] += pass.basis[b][k];
            }
        next[i] = passLuxels(raw, pass.direct);
    }, 1);
    return next;
}

// One bounce pass on the vertexes of vertex-lit surfaces.
std::vector<glm::vec3> bounceVertexes(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                                      VertexStore& vertexes, const BspTree& tree, const Illuminator& illum,
                                      const Q3map2BounceSettings& bs, ThreadPool& pool) {
    VertexStore pass;
    pass.resize(in.bsp.drawVerts.size(), !vertexes.basis[0].empty());
    lightVertexesDirect(in.bsp, settings, illum, tree, bs.vertexes, pool, pass, nullptr);
    if (vertexes.indirect.size() != vertexes.direct.size()) vertexes.indirect.assign(vertexes.direct.size(), glm::vec3(0));
    for (size_t k = 0; k < vertexes.indirect.size() && k < pass.direct.size(); ++k)
        vertexes.indirect[k] += pass.direct[k];
    for (int b = 0; b < 3; ++b) {
        if (pass.basis[b].empty()) continue;
        if (vertexes.basisIndirect[b].size() != pass.basis[b].size())
            vertexes.basisIndirect[b].assign(pass.basis[b].size(), glm::vec3(0));
        for (size_t k = 0; k < pass.basis[b].size(); ++k) vertexes.basisIndirect[b][k] += pass.basis[b][k];
    }
    return pass.direct;
}

}  // namespace

bool dumpBounceLights(const std::vector<Light>& lights, const std::filesystem::path& path) {
    std::ofstream f(path, std::ios::binary);
    if (!f) return false;
    for (const Light& l : lights)
        f << format("{\n\"classname\" \"light\"\n\"light\" \"%d\"\n\"origin\" \"%.0f %.0f %.0f\"\n"
                    "\"_color\" \"%.3f %.3f %.3f\"\n}\n",
                    int(l.add), double(l.origin.x), double(l.origin.y), double(l.origin.z), double(l.color.x),
                    double(l.color.y), double(l.color.z));
    return bool(f);
}

Q3map2BounceStats q3map2Bounce(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                               const LightmapLayout& layout, std::vector<LuxelStore>& stores, VertexStore& vertexes,
                               const TraceScene& scene, const BspTree& tree, PassLight source,
                               const Q3map2BounceSettings& bs, ThreadPool& pool, Log& log,
                               std::vector<Light>* gridLights, IncrementalRun* inc) {
    Q3map2BounceStats stats;
    for (int b = 1; b <= bs.bounces; ++b) {
        std::vector<Light> lights = createBounceLights(in, settings, layout, source, bs.lights, pool);
        if (lights.empty()) {
            log.info(format("bounce %d of %d: no light left to bounce, ending the bounces", b, bs.bounces));
            break;
        }
        if (bs.dump) {
            std::filesystem::path out = in.paths.bsp;
            out.replace_extension();
            out += format("_bounce_%03d.map", b - 1);
            if (dumpBounceLights(lights, out)) log.info("wrote " + out.string());
            else log.warning("could not write " + out.string());
        }
        setupEnvelopes(lights, in.bsp, tree, bs.fast, bs.noFastPoint, nullptr);
        if (gridLights && bs.grid) gridLights->insert(gridLights->end(), lights.begin(), lights.end());
        Illuminator illum(scene, tree, lights, bs.illumination);
        std::optional<LuxelPieces> pieces;
        if (inc) pieces.emplace(*inc, illum, layout.raws.size(), uint32_t(b));
        source.luxels = bounceLuxels(in, layout, stores, tree, illum, bs, pool, pieces ? &*pieces : nullptr);
        if (pieces) {
            const size_t reused = pieces->commit();
            inc->bounceReused += reused;
            inc->bounceLit += layout.raws.size() - reused;
        }
        source.vertexes = bounceVertexes(in, settings, vertexes, tree, illum, bs, pool);
        log.info(format("bounce %d of %d: %zu area lights from the last pass's light", b, bs.bounces, lights.size()));
        stats.bounces = b;
        stats.lights += lights.size();
        stats.rays += illum.raysTraced();
    }
    return stats;
}

std::optional<BounceSettings> BounceSettings::from(const LightOptions& opt) {
    if (!opt.radiosity) return std::nullopt;
    BounceSettings b;
    // -radiosity runs to convergence (a -bounce given with it is the limit),
    // reflecting what the textures reflect times -bouncescale.
    b.maxBounces = opt.bounce > 0 ? opt.bounce : 100;
    b.patches.reflectivityScale = opt.bounceScale;
    b.patches.colorRatio = std::clamp(opt.bounceColorRatio, 0.0f, 1.0f);
    b.patches.patchSize = std::max(1, opt.bouncePatchSize);
    b.patches.srgbTextures = opt.srgbTextures;
    b.rays = std::max(16, opt.bounceRays);
    b.grid = true;
    return b;
}

GridBounceSample BouncedLight::atPoint(const glm::vec3& point, const LightmapLayout& layout, const Bsp& bsp,
                                const TraceScene& scene) const {
    const std::vector<glm::vec3>& directions = uniformSphere162();
    GridBounceSample out;
    out.mean = gatherAtPoint(set, exitance, layout, bsp, scene, directions, point, &out.cube);
    return out;
}

std::unique_ptr<BouncedLight> bouncePass(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                                         const LightmapLayout& layout, std::vector<LuxelStore>& stores,
                                         VertexStore& vertexes, const TraceScene& scene, const BounceSettings& bs,
                                         ThreadPool& pool, Log& log, BounceStats* stats) {
    auto out = std::make_unique<BouncedLight>();
    out->set = buildPatches(in, settings, layout, stores, vertexes, scene.geometry(), bs.patches);
    const PatchSet& set = out->set;
    Transfers t = computeTransfers(set, layout, in.bsp, scene, bs.rays, pool, log);
    BounceLog blog;
    std::vector<glm::vec3> indirect = solveRadiosity(set, t, bs.maxBounces, bs.threshold, pool, log, &blog);
    log.info(
        format("bounced light: %zu patches, %zu transfers (%.1f MB, %.1f "
               "per patch), %d bounce%s%s, %.2f M "
               "rays in %.2f s",
               set.patches.size(), t.sender.size(), double(t.bytes()) / 1e6,
               set.patches.empty() ? 0.0 : double(t.sender.size()) / double(set.patches.size()), blog.bounces,
               blog.bounces == 1 ? "" : "s", blog.converged ? " (converged)" : "", double(t.rays) / 1e6, t.seconds));
    gatherToLuxels(set, indirect, layout, stores);
    gatherToVertexes(set, indirect, in.bsp, settings, vertexes);
    out->exitance.resize(set.patches.size());
    for (size_t i = 0; i < set.patches.size(); ++i)
        out->exitance[i] = set.patches[i].reflectivity * (set.patches[i].direct + indirect[i]);
    gatherBasisToLuxels(set, t, indirect, out->exitance, layout, stores);
    if (stats) {
        stats->patches = set.patches.size();
        stats->transfers = t.sender.size();
        stats->transferBytes = t.bytes();
        stats->rays = t.rays;
        stats->transferSeconds = t.seconds;
        stats->log = blog;
    }
    return out;
}

}  // namespace q3
