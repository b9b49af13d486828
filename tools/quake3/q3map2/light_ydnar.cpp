// Illumination of luxels and vertexes (q3map2's light_ydnar roles): the
// direct light of every light source on each raw lightmap's luxels, with
// supersampling, adaptive refinement and the per-light filter, and on the
// vertexes of vertex-lit surfaces.
#include "light_ydnar.h"

#include <atomic>

#include "adaptive_samples.h"
#include "luxel_mapping.h"
#include "vertex_samples.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "light_filter.h"

namespace q3 {

namespace {

float maxDiff(const glm::vec3& a, const glm::vec3& b) {
    glm::vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

// Lights n x n sub-samples per luxel and returns their averages; luxels
// where no sub-sample maps keep their value in `result`. The sub-samples
// are lit kBatchSamples at a time, so the memory held does not grow with n;
// a batch is a whole number of the illuminator's sample blocks, so every
// sub-sample sits where it would in one call and the light is the same.
constexpr size_t kBatchSamples = size_t(1) << 16;
static_assert(kBatchSamples % SampleBlocks::kSize == 0);

struct SubSampleBatch {
    std::vector<SurfaceSample> subs;
    std::vector<size_t> owner;  // index into the luxel list
    std::vector<SampleLight> lit;

    void flush(const LuxelLightingContext& ctx, const SampleFlags& flags, const std::vector<uint32_t>& lights,
               std::vector<SampleLight>& sum) {
        lit.assign(subs.size(), SampleLight{});
        ctx.illum.illuminate(subs, flags, lights, lit);
        for (size_t j = 0; j < subs.size(); ++j) sum[owner[j]] += lit[j];
        subs.clear();
        owner.clear();
    }
};

void superSample(const RawLightmap& raw, const LuxelLightingContext& ctx, const std::vector<uint32_t>& lights,
                 const std::vector<size_t>& luxels, int n, std::vector<SampleLight>& result, bool darkOutside) {
    SubSampleBatch batch;
    std::vector<uint32_t> perLuxel(luxels.size(), 0);
    std::vector<SampleLight> sum(luxels.size());
    for (size_t k = 0; k < luxels.size(); ++k) {
        size_t i = luxels[k];
        int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
        for (int sy = 0; sy < n; ++sy)
            for (int sx = 0; sx < n; ++sx) {
                float fx = float(x) + (float(sx) + 0.5f) / float(n) - 0.5f;
                float fy = float(y) + (float(sy) + 0.5f) / float(n) - 0.5f;
                SurfaceSample s;
                if (!subSample(raw, ctx.bsp, ctx.tree, int(i), fx, fy, s) || s.cluster < 0) {
                    if (darkOutside) ++perLuxel[k];  // counts as black
                    continue;
                }
                batch.subs.push_back(s);
                batch.owner.push_back(k);
                ++perLuxel[k];
                if (batch.subs.size() == kBatchSamples) batch.flush(ctx, raw.flags, lights, sum);
            }
    }
    batch.flush(ctx, raw.flags, lights, sum);
    for (size_t k = 0; k < luxels.size(); ++k)
        if (perLuxel[k] != 0) result[luxels[k]] = sum[k] / float(perLuxel[k]);
}

}  // namespace

namespace {

// Mapped luxels whose light differs from a mapped neighbour's (4-connected)
// by more than `threshold` in some channel.
std::vector<size_t> differingLuxels(const RawLightmap& raw, const std::vector<size_t>& mapped,
                                    const std::vector<SampleLight>& out, float threshold) {
    std::vector<size_t> redo;
    for (size_t i : mapped) {
        int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
        bool differs = false;
        for (int d = 0; d < 4 && !differs; ++d) {
            int xx = x + (d == 0) - (d == 1), yy = y + (d == 2) - (d == 3);
            if (xx < 0 || yy < 0 || xx >= raw.width || yy >= raw.height) continue;
            size_t j = size_t(yy) * size_t(raw.width) + size_t(xx);
            if (raw.samples[j].cluster < 0) continue;
            differs = maxDiff(out[i].color, out[j].color) > threshold;
        }
        if (differs) redo.push_back(i);
    }
    return redo;
}

}  // namespace

void lightLuxelsDirect(const RawLightmap& raw, LuxelStore& store, const LuxelLightingContext& ctx) {
    const LuxelSettings& opt = ctx.settings;
    store.resize(raw.width, raw.height, opt.deluxe, raw.flags.bumped);
    const bool directional = store.directional();
    const size_t n = raw.luxelCount();
    const std::vector<uint32_t> lights = candidateLights(raw, ctx.illum);

    std::vector<size_t> mapped;
    for (size_t i = 0; i < n; ++i)
        if (raw.samples[i].cluster >= 0) mapped.push_back(i);

    // Lights of one filter radius, lit together into `out`: refined by
    // -samples only when unfiltered, then filtered (light_filter.h).
    auto lightGroup = [&](const std::vector<uint32_t>& group, int radius, std::vector<SampleLight>& out) {
        const bool refine = (opt.samples > 1 || opt.randomSamples) && radius == 0;
        if (opt.superSample > 1) {
            superSample(raw, ctx, group, mapped, opt.superSample, out, opt.dark);
            // With -super as well, luxels that differ from a neighbour are
            // sampled again on a finer grid (all lights of the group).
            if (refine && !group.empty()) {
                const std::vector<size_t> redo = differingLuxels(raw, mapped, out, 4.0f);
                if (!redo.empty()) {
                    std::vector<SampleLight> refined = out;
                    superSample(raw, ctx, group, redo, std::max(opt.samples, opt.superSample), refined, opt.dark);
                    out.swap(refined);
                }
            }
        } else if (refine) {
            illuminateAdaptive(raw, ctx.bsp, ctx.tree, ctx.illum, group, opt.samples, out, opt.searchBox,
                               opt.randomSamples);
        } else {
            ctx.illum.illuminate(raw.samples, raw.flags, group, out);
        }
        filterLight(raw, radius, out);
    };
    std::vector<SampleLight> lit(n);
    {
        // Group the lights by filter radius (light order kept within a group).
        std::vector<std::pair<int, std::vector<uint32_t>>> groups;
        for (uint32_t li : lights) {
            int r = luxelFilterRadius(raw, ctx.illum.lights()[li], opt.filter);
            auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& e) { return e.first == r; });
            if (g == groups.end()) groups.push_back({r, {li}});
            else g->second.push_back(li);
        }
        std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        if (groups.size() <= 1) {
            // One group (the usual case): lit in place.
            lightGroup(lights, groups.empty() ? 0 : groups.front().first, lit);
        } else {
            std::vector<SampleLight> part(n);
            for (const auto& [radius, group] : groups) {
                std::fill(part.begin(), part.end(), SampleLight{});
                lightGroup(group, radius, part);
                for (size_t i : mapped) lit[i] += part[i];
            }
        }
    }

    const bool bumped = store.bumped();
    for (size_t i : mapped) {
        store.direct[i] = lit[i].color;
        if (directional) store.dir[i] = lit[i].dir;
        if (bumped)
            for (int b = 0; b < 3; ++b) store.basis[size_t(b)][i] = lit[i].basis[b];
    }
}

void lightVertexesDirect(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const Illuminator& illum,
                         const BspTree& tree, const VertexLightSettings& opt, ThreadPool& pool, VertexStore& vertexes,
                         VertexLightStats* stats, const Illuminator* unshadowed) {
    std::atomic<size_t> lit{0};
    if (opt.noVertex) return;
    const bool withBasis = !vertexes.basis[0].empty();
    const std::vector<std::vector<int>> clusters = surfaceClusters(bsp);
    pool.forEach(bsp.surfaces.size(), [&](size_t si, unsigned) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (!vertexLightWanted(ss)) return;
        const bool cpma = opt.cpma && unshadowed && ss.lighting == SurfaceLighting::Lightmap;
        if (ss.lighting != SurfaceLighting::Vertex && !cpma) return;
        const std::vector<SampleLight> out = lightSurfaceVertexes(bsp, s, ss, cpma ? *unshadowed : illum, tree,
                                                                  clusters[si], ss.bumped && withBasis, opt.areaVertex);
        for (int k = 0; k < s.numVerts; ++k) vertexes.direct[size_t(s.firstVert + k)] = out[size_t(k)].color;
        if (ss.bumped && withBasis)
            for (int k = 0; k < s.numVerts; ++k)
                for (size_t b = 0; b < 3; ++b) vertexes.basis[b][size_t(s.firstVert + k)] = out[size_t(k)].basis[b];
        lit += size_t(s.numVerts);
    }, 16);
    if (stats) stats->litVertexes = lit;
}

}  // namespace q3
