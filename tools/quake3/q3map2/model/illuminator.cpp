#include "illuminator.h"

#include "form_factor.h"
#include "rnm_basis.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

namespace q3 {

Illuminator::Illuminator(const TraceScene& scene, const BspTree& tree, const std::vector<Light>& lights,
                         const IlluminationSettings& settings)
    : lights_(lights), settings_(settings), visibility_(tree, &scene, settings.faster), model_(visibility_, settings.halfLambert),
      reach_(lights), gridReach_(lights, LightReachIndex::Receivers::Grid) {
    if (settings.lightTree) lightTree_ = LightTree(lights, settings.faster);
}

std::vector<uint32_t> Illuminator::candidates(const glm::vec3& mins, const glm::vec3& maxs,
                                              const std::vector<int>& clusters) const {
    std::vector<uint32_t> near, out;
    reach_.query(mins, maxs, near);
    for (uint32_t i : near) {
        const Light& l = lights_[i];
        if (l.type != LightType::Sun && (!visibility_.anyClusterSees(clusters, l.cluster) ||
                                         !visibility_.mayReachBox(l, mins, maxs, ReceiverKind::Surface, -1.0f)))
            continue;
        out.push_back(i);
    }
    return out;
}

SampleBlocks::SampleBlocks(std::span<const SurfaceSample> samples) {
    size_t count = (samples.size() + kSize - 1) / kSize;
    mins.assign(count, glm::vec3(1e30f));
    maxs.assign(count, glm::vec3(-1e30f));
    for (size_t i = 0; i < samples.size(); ++i) {
        if (samples[i].cluster < 0) continue;
        mins[i / kSize] = glm::min(mins[i / kSize], samples[i].origin);
        maxs[i / kSize] = glm::max(maxs[i / kSize], samples[i].origin);
    }
}

// One call of illuminate(): the samples, what they receive, and the buffers.
struct Illuminator::SampleRun {
    std::span<const SurfaceSample> samples;
    const SampleFlags& flags;
    std::span<SampleLight> out;
    const SampleBlocks& blocks;
    std::vector<uint32_t>* touched;
    IlluminateScratch& sc;
    bool bumped;

    // False when light `l` can reach no lit sample of run b. A sample's
    // pushed point lies within 16 units of the sample, so the form-factor
    // bound holds for the whole run with that margin.
    bool blockMayReach(const LightVisibility& vis, const Light& l, size_t b) const {
        const glm::vec3 &mn = blocks.mins[b], &mx = blocks.maxs[b];
        if (mn.x > mx.x) return false;  // no lit sample in the run
        return vis.mayReachBox(l, mn, mx, ReceiverKind::Surface, 16.0f);
    }
};

bool Illuminator::chooseCutBlocks(const std::vector<uint32_t>& lights, SampleRun& run) const {
    IlluminateScratch& sc = run.sc;
    const std::vector<uint32_t>& position = lightTree_.position();
    if (lightTree_.empty() || lights.size() < kMinCutLights) return false;
    size_t held = 0;
    for (uint32_t li : lights) held += position[li] != ~0u;
    if (held < kMinCutLights) return false;
    const size_t blocks = run.blocks.mins.size();
    sc.reachCount.assign(blocks, 0);
    for (uint32_t li : lights) {
        if (position[li] == ~0u || lights_[li].fast) continue;
        for (size_t b = 0; b < blocks; ++b) sc.reachCount[b] += run.blockMayReach(visibility_, lights_[li], b);
    }
    bool cuts = false;
    sc.cutBlocks.assign(blocks, 0);
    for (size_t b = 0; b < blocks; ++b) {
        sc.cutBlocks[b] = sc.reachCount[b] >= kMinCutLights;
        cuts |= sc.cutBlocks[b] != 0;
    }
    if (!cuts) return false;
    std::vector<uint32_t>& prefix = sc.cutLights.prefix;
    prefix.assign(lightTree_.order().size() + 1, 0);
    for (uint32_t li : lights)
        if (position[li] != ~0u) prefix[position[li] + 1] = 1;
    for (size_t k = 1; k < prefix.size(); ++k) prefix[k] += prefix[k - 1];
    return true;
}

void Illuminator::gatherArrivals(const Light& l, bool cutHere, SampleRun& run) const {
    IlluminateScratch& sc = run.sc;
    constexpr uint32_t kBlock = SampleBlocks::kSize;
    auto skipBlock = [&](size_t b) { return !run.blockMayReach(visibility_, l, b) || (cutHere && sc.cutBlocks[b]); };
    sc.idx.clear();
    sc.rays.clear();
    sc.colors.clear();
    sc.dirs.clear();
    sc.units.clear();
    sc.cosines.clear();
    const float weight = lightGray(l.color);
    auto keep = [&](uint32_t i, const LightArrival& a) {
        sc.idx.push_back(i);
        sc.rays.push_back(a.shadow);
        sc.colors.push_back(a.color);
        sc.dirs.push_back(a.dir * (a.add * weight));
        if (run.bumped) {
            sc.units.push_back(a.dir);
            sc.cosines.push_back(a.cosine);
        }
    };
    LightArrival a;
    FormFactorQuery q;
    const std::span<const SurfaceSample> samples = run.samples;
    if (l.type == LightType::Area && !settings_.faster) {
        // Form factors in batches: reach, then all factors, then finish.
        sc.cand.clear();
        sc.points.clear();
        sc.normals.clear();
        sc.toLight.clear();
        sc.dists.clear();
        for (uint32_t i = 0; i < samples.size(); ++i) {
            if (i % kBlock == 0 && skipBlock(i / kBlock)) {
                i += kBlock - 1;
                continue;
            }
            const SurfaceSample& s = samples[i];
            if (s.cluster < 0 || !model_.areaQueryAt<true>(l, surfaceReceiver(s, run.flags), q)) continue;
            sc.cand.push_back(i);
            sc.points.push_back(q.point);
            sc.normals.push_back(q.normal);
            sc.toLight.push_back(q.dir);
            sc.dists.push_back(q.dist);
        }
        sc.factors.resize(sc.cand.size());
        pointToPolygonFormFactors(sc.points, sc.normals, l.winding, sc.factors);
        for (size_t k = 0; k < sc.cand.size(); ++k) {
            q.point = sc.points[k];
            q.normal = sc.normals[k];
            q.dir = sc.toLight[k];
            q.dist = sc.dists[k];
            if (model_.finishArea(l, surfaceReceiver(samples[sc.cand[k]], run.flags), q, sc.factors[k], a))
                keep(sc.cand[k], a);
        }
        return;
    }
    for (uint32_t i = 0; i < samples.size(); ++i) {
        if (i % kBlock == 0 && skipBlock(i / kBlock)) {
            i += kBlock - 1;
            continue;
        }
        const SurfaceSample& s = samples[i];
        if (s.cluster < 0) continue;
        if (model_.reachAt<true>(l, surfaceReceiver(s, run.flags), a, q) == Reach::Arrives) keep(i, a);
    }
}

uint64_t Illuminator::traceAndDeposit(const Light& l, SampleRun& run) const {
    IlluminateScratch& sc = run.sc;
    if (sc.idx.empty()) return 0;
    const ShadowTest test = shadowTest(l, run.flags);
    sc.trans.resize(sc.rays.size());
    visibility_.trace(sc.rays, test, sc.trans, sc.occ, l.skyShader);
    for (size_t k = 0; k < sc.idx.size(); ++k) {
        if (sc.trans[k].blocked()) continue;
        const glm::vec3 c = sc.colors[k] * sc.trans[k].color;
        const uint32_t i = sc.idx[k];
        SampleLight& o = run.out[i];
        o.color += c;
        o.dir += sc.dirs[k];
        if (run.bumped) addToBasis(sc.frames[i], run.samples[i].normal, sc.units[k], c, sc.cosines[k], o.basis);
        if (run.touched) run.touched->push_back(i);
    }
    return test != ShadowTest::None ? sc.idx.size() : 0;
}

void Illuminator::lightThroughCuts(SampleRun& run) const {
    IlluminateScratch& sc = run.sc;
    constexpr uint32_t kBlock = SampleBlocks::kSize;
    // A sample's cut starts from the one before it (its neighbour on the
    // lightmap row), in chains of up to 16 samples.
    constexpr uint32_t kChain = 16;
    uint32_t last = ~0u;
    for (uint32_t i = 0; i < run.samples.size(); ++i) {
        if (i % kBlock == 0 && !sc.cutBlocks[i / kBlock]) {
            i += kBlock - 1;
            continue;
        }
        const SurfaceSample& s = run.samples[i];
        if (s.cluster < 0) continue;
        SampleLight& o = run.out[i];
        const bool fromLast = last + 1 == i && i % kChain != 0;
        surfaceCut(s, run.flags, sc.cutLights, lightGray(o.color), fromLast, sc.cut);
        last = i;
        bool gotLight = false;
        for (const CutEntry& e : sc.cut.entries) {
            if (!e.gives()) continue;
            const glm::vec3 c = e.color * e.trans;
            o.color += c;
            o.dir += e.dir * lightGray(e.color);
            if (run.bumped) addToBasis(sc.frames[i], s.normal, e.dir, c, e.cosine, o.basis);
            gotLight = true;
        }
        if (run.touched && gotLight) run.touched->push_back(i);
    }
}

void Illuminator::illuminate(std::span<const SurfaceSample> samples, const SampleFlags& flags,
                             const std::vector<uint32_t>& lights, std::span<SampleLight> out,
                             const SampleBlocks* blocks, std::vector<uint32_t>* touched,
                             IlluminateScratch* scratch) const {
    std::optional<IlluminateScratch> ownScratch;
    if (!scratch) scratch = &ownScratch.emplace();
    std::optional<SampleBlocks> ownBlocks;
    if (!blocks) blocks = &ownBlocks.emplace(samples);
    SampleRun run{samples, flags, out, *blocks, touched, *scratch, flags.bumped};
    if (run.bumped) {
        scratch->frames.resize(samples.size());
        for (size_t i = 0; i < samples.size(); ++i) {
            const glm::vec3& n = samples[i].normal;
            scratch->frames[i] = rnmWorldBasis(n, flags.texS, glm::dot(n, glm::cross(flags.texS, flags.texT)) < 0);
        }
    }
    // Runs of samples that enough of the tree's lights without a falloff
    // cut-off may reach take the tree's lights through one cut per sample
    // (after the others are lit); the rest take them one by one. (Lights
    // with the -fast cut-off reach few luxels each: tracing each costs less
    // than a cut, measured on oa_ctf2, oa_minia and oa_thor.)
    const bool cuts = chooseCutBlocks(lights, run);
    const std::vector<uint32_t>& position = lightTree_.position();
    uint64_t traced = 0;
    for (uint32_t li : lights) {
        const Light& l = lights_[li];
        gatherArrivals(l, cuts && position[li] != ~0u, run);
        traced += traceAndDeposit(l, run);
    }
    rays_.fetch_add(traced, std::memory_order_relaxed);
    if (cuts) lightThroughCuts(run);
}

}  // namespace q3
