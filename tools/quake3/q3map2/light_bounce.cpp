#include "light_bounce.h"

#include <cmath>

#include "common/strings.h"
#include "directions.h"
#include "radiosity_gather.h"
#include "radiosity_transfers.h"

namespace q3 {

std::optional<BounceSettings> BounceSettings::from(const LightOptions& opt) {
    if (!opt.radiosity && opt.bounce <= 0) return std::nullopt;
    BounceSettings b;
    // -radiosity runs to convergence (a -bounce given with it is the limit);
    // -bounce N stops after N bounces.
    b.maxBounces = opt.radiosity ? (opt.bounce > 0 ? opt.bounce : 100) : opt.bounce;
    // Physical reflectivity for -radiosity; q3map2's default scale for -bounce.
    // As q3map2, -bouncescale multiplies: -bounce reflects a quarter of
    // what the textures reflect, -radiosity all of it.
    b.patches.reflectivityScale = (opt.radiosity ? 1.0f : kQ3map2BounceScale) * opt.bounceScale;
    b.patches.colorRatio = std::clamp(opt.bounceColorRatio, 0.0f, 1.0f);
    b.patches.patchSize = std::max(1, opt.bouncePatchSize);
    b.patches.srgbTextures = opt.srgbTextures;
    b.rays = std::max(16, opt.bounceRays);
    b.grid = opt.radiosity || opt.bounceGrid;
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
