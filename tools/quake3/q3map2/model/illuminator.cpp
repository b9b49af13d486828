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
    : lights_(lights), settings_(settings), visibility_(tree, &scene, settings.faster), model_(visibility_),
      reach_(lights) {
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

void Illuminator::illuminate(std::span<const SurfaceSample> samples, const SampleFlags& flags,
                             const std::vector<uint32_t>& lights, std::span<SampleLight> out,
                             const SampleBlocks* blocks, std::vector<uint32_t>* touched,
                             IlluminateScratch* scratch) const {
    std::optional<IlluminateScratch> ownScratch;
    if (!scratch) scratch = &ownScratch.emplace();
    auto& [idx, rays, colors, dirs, occ, trans, cand, points, normals, toLight, factors, dists, units, cosines,
           frames, reachCount, cutBlocks, cutLights, cut] = *scratch;
    const bool bumped = flags.bumped;
    if (bumped) {
        frames.resize(samples.size());
        for (size_t i = 0; i < samples.size(); ++i) {
            const glm::vec3& n = samples[i].normal;
            frames[i] = rnmWorldBasis(n, flags.texS, glm::dot(n, glm::cross(flags.texS, flags.texT)) < 0);
        }
    }
    // Light `c` (after shadows) from arrival k into its sample.
    auto deposit = [&](size_t k, const glm::vec3& c) {
        SampleLight& o = out[idx[k]];
        o.color += c;
        o.dir += dirs[k];
        if (bumped) addToBasis(frames[idx[k]], samples[idx[k]].normal, units[k], c, cosines[k], o.basis);
        if (touched) touched->push_back(idx[k]);
    };
    uint64_t traced = 0;
    std::optional<SampleBlocks> ownBlocks;
    if (!blocks) blocks = &ownBlocks.emplace(samples);
    constexpr uint32_t kBlock = SampleBlocks::kSize;
    const std::vector<glm::vec3>& blockMins = blocks->mins;
    const std::vector<glm::vec3>& blockMaxs = blocks->maxs;
    // A sample's pushed point lies within 16 units of the sample, so the
    // form-factor bound holds for the whole run with that margin.
    auto blockMayReach = [&](const Light& l, size_t b) {
        const glm::vec3 &mn = blockMins[b], &mx = blockMaxs[b];
        if (mn.x > mx.x) return false;  // no lit sample in the run
        return visibility_.mayReachBox(l, mn, mx, ReceiverKind::Surface, 16.0f);
    };
    // Runs of samples that enough of the tree's lights without a falloff
    // cut-off may reach take the tree's lights through one cut per sample
    // (after the others are lit); the rest take them one by one. (Lights
    // with the -fast cut-off reach few luxels each: tracing each costs less
    // than a cut, measured on oa_ctf2, oa_minia and oa_thor.)
    bool cuts = false;
    const std::vector<uint32_t>& position = lightTree_.position();
    if (!lightTree_.empty() && lights.size() >= kMinCutLights) {
        size_t held = 0;
        for (uint32_t li : lights) held += position[li] != ~0u;
        if (held >= kMinCutLights) {
            reachCount.assign(blockMins.size(), 0);
            for (uint32_t li : lights) {
                if (position[li] == ~0u || lights_[li].fast) continue;
                for (size_t b = 0; b < blockMins.size(); ++b) reachCount[b] += blockMayReach(lights_[li], b);
            }
            cutBlocks.assign(blockMins.size(), 0);
            for (size_t b = 0; b < blockMins.size(); ++b) {
                cutBlocks[b] = reachCount[b] >= kMinCutLights;
                cuts |= cutBlocks[b] != 0;
            }
        }
        if (cuts) {
            std::vector<uint32_t>& prefix = cutLights.prefix;
            prefix.assign(lightTree_.order().size() + 1, 0);
            for (uint32_t li : lights)
                if (position[li] != ~0u) prefix[position[li] + 1] = 1;
            for (size_t k = 1; k < prefix.size(); ++k) prefix[k] += prefix[k - 1];
        }
    }
    for (uint32_t li : lights) {
        const Light& l = lights_[li];
        const bool cutHere = cuts && position[li] != ~0u;
        auto skipBlock = [&](size_t b) { return !blockMayReach(l, b) || (cutHere && cutBlocks[b]); };
        idx.clear();
        rays.clear();
        colors.clear();
        dirs.clear();
        units.clear();
        cosines.clear();
        const float weight = lightGray(l.color);
        auto keep = [&](uint32_t i, const LightArrival& a) {
            idx.push_back(i);
            rays.push_back(a.shadow);
            colors.push_back(a.color);
            dirs.push_back(a.dir * (a.add * weight));
            if (bumped) {
                units.push_back(a.dir);
                cosines.push_back(a.cosine);
            }
        };
        LightArrival a;
        FormFactorQuery q;
        if (l.type == LightType::Area && !settings_.faster) {
            // Form factors in batches: reach, then all factors, then finish.
            cand.clear();
            points.clear();
            normals.clear();
            toLight.clear();
            dists.clear();
            for (uint32_t i = 0; i < samples.size(); ++i) {
                if (i % kBlock == 0 && skipBlock(i / kBlock)) {
                    i += kBlock - 1;
                    continue;
                }
                const SurfaceSample& s = samples[i];
                if (s.cluster < 0 || !model_.areaQuery(l, surfaceReceiver(s, flags), q)) continue;
                cand.push_back(i);
                points.push_back(q.point);
                normals.push_back(q.normal);
                toLight.push_back(q.dir);
                dists.push_back(q.dist);
            }
            factors.resize(cand.size());
            pointToPolygonFormFactors(points, normals, l.winding, factors);
            for (size_t k = 0; k < cand.size(); ++k) {
                q.point = points[k];
                q.normal = normals[k];
                q.dir = toLight[k];
                q.dist = dists[k];
                if (model_.finishArea(l, surfaceReceiver(samples[cand[k]], flags), q, factors[k], a)) keep(cand[k], a);
            }
        } else {
            for (uint32_t i = 0; i < samples.size(); ++i) {
                if (i % kBlock == 0 && skipBlock(i / kBlock)) {
                    i += kBlock - 1;
                    continue;
                }
                const SurfaceSample& s = samples[i];
                if (s.cluster < 0) continue;
                if (model_.reachAt<true>(l, surfaceReceiver(s, flags), a, q) == Reach::Arrives) keep(i, a);
            }
        }
        if (idx.empty()) continue;
        const ShadowTest test = shadowTest(l, flags);
        if (test != ShadowTest::None) traced += idx.size();
        trans.resize(rays.size());
        visibility_.trace(rays, test, trans, occ);
        for (size_t k = 0; k < idx.size(); ++k)
            if (!trans[k].blocked()) deposit(k, colors[k] * trans[k].color);
    }
    rays_.fetch_add(traced, std::memory_order_relaxed);
    if (!cuts) return;

    // A sample's cut starts from the one before it (its neighbour on the
    // lightmap row), in chains of up to 16 samples.
    constexpr uint32_t kChain = 16;
    uint32_t last = ~0u;
    for (uint32_t i = 0; i < samples.size(); ++i) {
        if (i % kBlock == 0 && !cutBlocks[i / kBlock]) {
            i += kBlock - 1;
            continue;
        }
        const SurfaceSample& s = samples[i];
        if (s.cluster < 0) continue;
        SampleLight& o = out[i];
        const bool fromLast = last + 1 == i && i % kChain != 0;
        surfaceCut(s, flags, cutLights, lightGray(o.color), fromLast, cut);
        last = i;
        bool gotLight = false;
        for (const CutEntry& e : cut.entries) {
            if (!e.gives()) continue;
            const glm::vec3 c = e.color * e.trans;
            o.color += c;
            o.dir += e.dir * lightGray(e.color);
            if (bumped) addToBasis(frames[i], s.normal, e.dir, c, e.cosine, o.basis);
            gotLight = true;
        }
        if (touched && gotLight) touched->push_back(i);
    }
}

}  // namespace q3
