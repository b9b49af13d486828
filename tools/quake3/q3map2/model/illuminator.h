// Illumination: how much of each light reaches a surface sample (luxel or
// vertex) or a point in space (grid), with q3map2's light model, traced
// through the shared scene. Used by lightmaps, vertex light and the grid.
#pragma once

#include <array>
#include <atomic>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_tree.h"
#include "light_cuts.h"
#include "light_reach_index.h"
#include "light_model.h"
#include "light_options.h"
#include "light_sources.h"
#include "light_visibility.h"
#include "surface_samples.h"
#include "trace/trace_scene.h"

namespace q3 {

// Bounds of each run of SampleBlocks::kSize consecutive samples, so a light
// that can reach none of a run (beyond its envelope, or the run wholly
// behind an emitter) skips it in one test. Computed once per sample set when
// it is lit light by light.
struct SampleBlocks {
    static constexpr uint32_t kSize = 64;
    std::vector<glm::vec3> mins, maxs;
    explicit SampleBlocks(std::span<const SurfaceSample> samples);
};

// Working buffers of Illuminator::illuminate, kept by a caller that lights
// the same samples many times so they are not allocated on every call.
struct IlluminateScratch {
    std::vector<uint32_t> idx;
    std::vector<Ray> rays;
    std::vector<glm::vec3> colors, dirs;
    std::vector<uint8_t> occ;
    std::vector<Transmission> trans;
    std::vector<uint32_t> cand;
    std::vector<glm::vec3> points, normals, toLight;
    std::vector<float> factors, dists;
    std::vector<glm::vec3> units;  // bumped samples: unit directions to the light
    std::vector<float> cosines;    // and the receiver cosine each colour holds
    std::vector<std::array<glm::vec3, 3>> frames;  // each sample's RNM basis
    // Per run of samples: how many of the tree's lights may reach it, and
    // whether it takes them through cuts.
    std::vector<uint32_t> reachCount;
    std::vector<uint8_t> cutBlocks;
    CutCandidates cutLights;
    CutScratch cut;
};

// What illumination reads of the options.
struct IlluminationSettings {
    bool faster = false;          // -faster: area lights as points
    bool notrace = false;         // -notrace: no shadows
    bool lightTree = true;        // -nolighttree turns the cuts off
    float lightTreeError = 0.01f; // -lighttreeerror
    bool halfLambert = false;     // -lightanglehl
    // The grid's ambient-cube faces (PointContribution::face), only where
    // something reads the cubes (-hdr's sidecars, -gridfit cube): an area
    // light's six clipped form factors are most of a grid point's cost.
    bool cubeFaces = true;
    static IlluminationSettings from(const LightOptions& opt) {
        return {opt.faster, opt.notrace, opt.lightTree, opt.lightTreeError, opt.lightAngleHL};
    }
};

class Illuminator {
public:
    Illuminator(const TraceScene& scene, const BspTree& tree, const std::vector<Light>& lights,
                const IlluminationSettings& settings);

    // Indices of the lights that may reach samples inside [mins, maxs] in any
    // of `clusters` (envelope, PVS and plane culling).
    std::vector<uint32_t> candidates(const glm::vec3& mins, const glm::vec3& maxs, const std::vector<int>& clusters) const;
    // The grid lights whose envelope may reach [mins, maxs] (suns and
    // unbounded lights too), in index order: a superset for the grid's exact
    // tests, without a pass over every light.
    void gridLightsNear(const glm::vec3& mins, const glm::vec3& maxs, std::vector<uint32_t>& out) const {
        gridReach_.query(mins, maxs, out);
    }

    // Adds every candidate light's contribution to out[i] for samples[i].
    // Lights are taken in index order, so results do not depend on threads.
    // Where many of them held by the light tree may reach a run of samples,
    // those go through one cut per sample (light_cuts.h) after the others.
    // `touched` (optional) receives the indices that got light, in order.
    void illuminate(std::span<const SurfaceSample> samples, const SampleFlags& flags,
                    const std::vector<uint32_t>& lights, std::span<SampleLight> out,
                    const SampleBlocks* blocks = nullptr, std::vector<uint32_t>* touched = nullptr,
                    IlluminateScratch* scratch = nullptr) const;

    // Contributions of every grid light to a point in space (no surface
    // normal), each with its direction; for the light grid. `color` is
    // q3map2's point model of the light there (an area light's form factor
    // taken for an element facing it); `face` weighs it onto the six faces
    // of an ambient cube (+X, -X, +Y, -Y, +Z, -Z): the irradiance each face
    // gets is color * face. For light from one direction that is the
    // direction's projection; for an area light each face's own form factor
    // (over the part of the emitter in front of it) over the point model's.
    struct PointContribution {
        glm::vec3 color, dir;
        std::array<float, 6> face{};
    };
    // The projection weights of light arriving along `dir`.
    static std::array<float, 6> projectedFaces(const glm::vec3& dir);
    // An area light's face weights at point p, its point-model factor there
    // `factor` (> 0); the faces see the emitter's front, or with a
    // two-sided emitter whichever side faces p.
    static std::array<float, 6> areaFaces(const Light& l, const glm::vec3& p, float factor);
    void pointContributions(const glm::vec3& p, int cluster, std::vector<PointContribution>& out) const;
    // Buffers a worker reuses from point to point (defined below).
    struct PointScratch;
    // The same for up to four points over a light list they share (the
    // lights their cluster can see), with the area-light form factors taken
    // four at a time; each point's result does not depend on the others.
    void pointContributions4(std::span<const glm::vec3> points, std::span<const int> clusters,
                             const std::vector<uint32_t>& lights, std::span<std::vector<PointContribution>> out,
                             PointScratch& scratch) const;

    // The hierarchy of the area lights (empty with -nolighttree or none).
    const LightTree& lightTree() const { return lightTree_; }
    // The light a point in space gets from the tree's candidate lights
    // through a cut (light_cuts.h), appended to `out` with directions;
    // `known` is the luminance it already has from the other lights, which
    // counts towards the whole its error bound is a fraction of. With
    // `fromLast` the cut starts from the one the scratch's last point ended
    // with (a neighbour's, so fewer nodes are visited on the way down).
    void pointCut(const glm::vec3& p, const CutCandidates& cand, float known, bool fromLast,
                  std::vector<PointContribution>& out, CutScratch& scratch) const;

    // The same for a surface sample; the cut's nodes are left in
    // scratch.entries (CutEntry::gives() those that light it).
    void surfaceCut(const SurfaceSample& s, const SampleFlags& flags, const CutCandidates& cand, float known,
                    bool fromLast, CutScratch& scratch) const;
    // Fewest tree-held lights that may reach a run of samples for which
    // illuminate() takes cuts there. Below a few hundred, tracing each light
    // (four form factors at a time) is as fast as a cut: measured without
    // -fast, oa_minia (684 lights) took 15% longer through cuts from 32
    // lights on, the same from 512; oa_ctf2 (1,148) and oa_thor (36,536)
    // gain as much from 512 as from 32.
    static constexpr size_t kMinCutLights = 512;

    uint64_t raysTraced() const { return rays_.load(); }
    const std::vector<Light>& lights() const { return lights_; }
    const LightVisibility& visibility() const { return visibility_; }

private:
    // A grid point's pending light: what arrives and how to trace it.
    // A light that reaches a point, before its shadow test. The light
    // model writes straight into these slots (a copy through the stack of
    // what it has just written costs a store-forwarding stall per light).
    struct PointPending {
        LightArrival arrival;
        uint32_t light = ~0u;  // an area light's index (~0u: another kind)
        glm::vec3 point{0};    // where its form factor was taken
        float factor = 0;      // the point model's form factor
    };
    // Shadow tests of `count` pending lights into scratch.trans.
    void tracePending(const PointPending* pending, size_t count, PointScratch& scratch) const;

public:
    struct PointScratch {
        std::vector<PointPending> pendingOf[4];  // per point, the first pendingCount[k] in use
        size_t pendingCount[4] = {0, 0, 0, 0};
        std::vector<Transmission> trans, traced;
        std::vector<Ray> rays;
        std::vector<size_t> which;
        std::vector<uint8_t> occluded;
        std::vector<int> skies;  // the sky shaders of a point's suns, in the order met
    };

private:
    struct SampleRun;
    // illuminate()'s steps: which runs of samples take the tree's lights
    // through cuts (false: none); one light's arrivals at the samples it may
    // reach, before shadows; their shadow rays and what gets through into
    // the samples (returns the rays traced); the cuts.
    bool chooseCutBlocks(const std::vector<uint32_t>& lights, SampleRun& run) const;
    void gatherArrivals(const Light& l, bool cutHere, SampleRun& run) const;
    uint64_t traceAndDeposit(const Light& l, SampleRun& run) const;
    void lightThroughCuts(SampleRun& run) const;

    // The shadow test of a light at a surface sample, of the tree's area
    // lights at one, and of a non-sun light at a point in space.
    ShadowTest shadowTest(const Light& l, const SampleFlags& flags) const {
        return visibility_.shadowTest(l.type == LightType::Sun, !settings_.notrace && flags.receiveShadows,
                                      flags.forceSunlight);
    }
    ShadowTest surfaceShadowTest(const SampleFlags& flags) const {
        return visibility_.shadowTest(false, !settings_.notrace && flags.receiveShadows, false);
    }
    ShadowTest pointShadowTest(bool sun = false) const { return visibility_.shadowTest(sun, !settings_.notrace, false); }

    const std::vector<Light>& lights_;
    IlluminationSettings settings_;
    LightVisibility visibility_;
    LightModel model_;
    LightReachIndex reach_, gridReach_;
    LightTree lightTree_;
    mutable std::atomic<uint64_t> rays_{0};
};

}  // namespace q3
