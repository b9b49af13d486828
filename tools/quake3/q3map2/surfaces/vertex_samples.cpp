#include "vertex_samples.h"

#include "bsp/surface_triangles.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace q3 {

namespace {

// q3map2's vertex rule: a point up to this far inside a brush still counts
// as open, a dark vertex is retried on a lattice of this spacing, and shadow
// hits within the inhibit radius of the sample do not count.
constexpr float kVertexEpsilon = -0.125f;
constexpr float kVertexNudge = 4.0f;
constexpr float kVertexInhibit = 1.5f;

bool brighterThanNothing(const SampleLight& l) { return l.color.x > 0 || l.color.y > 0 || l.color.z > 0; }

// Lattice step k (0..124) of the retry around a dark vertex: x slowest, z
// fastest, each axis through 0, 1, -1, 2, -2.
glm::vec3 latticeStep(int k) {
    static constexpr float kSteps[5] = {0, 1, -1, 2, -2};
    return glm::vec3(kSteps[k / 25], kSteps[(k / 5) % 5], kSteps[k % 5]) * kVertexNudge;
}

// One surface's vertex-lit vertices.
class SurfaceVertexLighter {
public:
    SurfaceVertexLighter(const Bsp& bsp, const BspSurface& s, const SurfaceSettings& ss, const Illuminator& illum,
                         const BspTree& tree, const std::vector<int>& clusters, bool bumped)
        : s_(s), ss_(ss), illum_(illum), tree_(tree), clusters_(clusters), dv_(&bsp.drawVerts[size_t(s.firstVert)]),
          bsp_(bsp) {
        flags_.receiveShadows = ss.receiveShadows;
        flags_.twoSided = ss.shader && ss.shader->twoSided;
        flags_.forceSunlight = ss.shader && ss.shader->forceSunlight;
        flags_.bumped = bumped;
        flags_.texS = ss.texS;
        flags_.texT = ss.texT;
    }

    glm::vec3 position(int k) const { return glm::vec3(dv_[k].xyz.x, dv_[k].xyz.y, dv_[k].xyz.z); }
    glm::vec3 normal(int k) const {
        glm::vec3 n(dv_[k].normal.x, dv_[k].normal.y, dv_[k].normal.z);
        if (glm::length(n) < 0.5f) n = ss_.planeNormal;
        return glm::normalize(n);
    }

    // q3map2 takes a vertex's point only in a cluster of the surface's
    // leaves or one they see (else as if in solid), so a lattice point
    // behind a wall, in a part of the map the surface cannot see, gives it
    // no light.
    int seenFromSurface(int cluster) const { return tree_.seenFrom(cluster, clusters_); }

    // The lights that may reach any of the samples (those in solid aside).
    std::vector<uint32_t> candidatesFor(const std::vector<SurfaceSample>& samples) const {
        glm::vec3 mins(1e30f), maxs(-1e30f);
        std::vector<int> clusters;
        for (const SurfaceSample& smp : samples)
            if (smp.cluster >= 0) {
                mins = glm::min(mins, smp.origin);
                maxs = glm::max(maxs, smp.origin);
                clusters.push_back(smp.cluster);
            }
        if (clusters.empty()) return {};
        std::sort(clusters.begin(), clusters.end());
        clusters.erase(std::unique(clusters.begin(), clusters.end()), clusters.end());
        return illum_.candidates(mins, maxs, clusters);
    }

    // The light at each sample from the given lights (samples with cluster
    // -1 get none).
    std::vector<SampleLight> light(const std::vector<SurfaceSample>& samples, const std::vector<uint32_t>& lights) const {
        std::vector<SampleLight> out(samples.size());
        if (!lights.empty()) illum_.illuminate(samples, flags_, lights, out);
        return out;
    }

    // q3map2's rule: each vertex where it lies; one that comes out with no
    // light again at the points of a 4-unit lattice around it, in order,
    // until one has some (the last point tried is kept); one whose every
    // point is in solid gets the mean of the surface's vertices that have
    // light. Each round of retries lights every unfinished vertex's next 1,
    // 2, 4, ... lattice points, the first with light winning: the same
    // result as one by one, in a few calls.
    std::vector<SampleLight> onePoint() {
        flags_.inhibitRadius = kVertexInhibit;
        const int n = s_.numVerts;
        std::vector<SampleLight> out(static_cast<size_t>(n));
        std::vector<uint8_t> placed(size_t(n), 0), done(size_t(n), 0);
        std::vector<SurfaceSample> samples;
        std::vector<int> owner;
        auto sampleAt = [&](int k, const glm::vec3& at) {
            SurfaceSample smp;
            smp.origin = at;
            smp.normal = normal(k);
            const float p[3] = {at.x, at.y, at.z};
            smp.cluster = seenFromSurface(tree_.clusterForPoint(p, kVertexEpsilon));
            return smp;
        };
        for (int k = 0; k < n; ++k) {
            SurfaceSample smp = sampleAt(k, position(k));
            if (smp.cluster < 0) continue;
            samples.push_back(smp);
            owner.push_back(k);
        }
        std::vector<SampleLight> lit = light(samples, candidatesFor(samples));
        for (size_t j = 0; j < samples.size(); ++j) {
            const int k = owner[j];
            out[size_t(k)] = lit[j];
            placed[size_t(k)] = 1;
            done[size_t(k)] = brighterThanNothing(lit[j]);
        }
        // The lattice around every vertex still without light (step 0, the
        // vertex itself, was tried), in q3map2's order.
        std::vector<int> step(size_t(n), 1);
        for (size_t chunk = 1;; chunk = std::min<size_t>(chunk * 2, 128)) {
            samples.clear();
            owner.clear();
            for (int k = 0; k < n; ++k)
                for (size_t c = 0; c < chunk && !done[size_t(k)] && step[size_t(k)] < 125;) {
                    SurfaceSample smp = sampleAt(k, position(k) + latticeStep(step[size_t(k)]++));
                    if (smp.cluster < 0) continue;
                    samples.push_back(smp);
                    owner.push_back(k);
                    placed[size_t(k)] = 1;
                    ++c;
                }
            if (samples.empty()) break;
            lit = light(samples, candidatesFor(samples));
            for (size_t j = 0; j < samples.size(); ++j) {
                if (done[size_t(owner[j])]) continue;
                out[size_t(owner[j])] = lit[j];
                done[size_t(owner[j])] = brighterThanNothing(lit[j]);
            }
        }
        SampleLight mean;
        int withLight = 0;
        for (int k = 0; k < n; ++k)
            if (placed[size_t(k)] && brighterThanNothing(out[size_t(k)])) {
                mean += out[size_t(k)];
                ++withLight;
            }
        if (withLight > 0) mean = mean / float(withLight);
        for (int k = 0; k < n; ++k)
            if (!placed[size_t(k)]) out[size_t(k)] = mean;
        return out;
    }

    // -areavertex: each vertex stands for the part of its triangles nearer
    // to it than to their other corners; it is sampled at the middle of that
    // part (barycentric 11/18, 7/36, 7/36) of its largest two triangles, with
    // the normal interpolated there, pushed off the surface, and the samples
    // are averaged by triangle area (a vertex in no triangle is sampled at
    // itself, pushed). Shadow hits within q3map2's vertex inhibit radius of
    // a sample do not count, as for the one-point rule, so the model's own
    // triangles and a wall it touches do not shadow it.
    std::vector<SampleLight> overArea() {
        struct Tri {
            int k[3];
            float area;
        };
        const int n = s_.numVerts;
        std::vector<std::vector<Tri>> around(static_cast<size_t>(n));
        forEachIndexedTriangle(bsp_, s_, [&](const SurfaceTriangle& t) {
            const int* idx = t.index;
            float area = 0.5f * glm::length(glm::cross(position(idx[1]) - position(idx[0]),
                                                       position(idx[2]) - position(idx[0])));
            if (!(area > 1e-4f)) return;
            for (int c = 0; c < 3; ++c)
                around[size_t(idx[c])].push_back(Tri{{idx[c], idx[(c + 1) % 3], idx[(c + 2) % 3]}, area});
        });
        auto pushed = [&](const glm::vec3& at, const glm::vec3& nrm) {
            SurfaceSample smp;
            smp.normal = nrm;
            for (float push : {1.0f, 2.0f, 4.0f, 8.0f}) {
                smp.origin = at + nrm * push;
                const float p[3] = {smp.origin.x, smp.origin.y, smp.origin.z};
                smp.cluster = tree_.clusterForPoint(p, 0.125f);
                if (smp.cluster >= 0) break;
            }
            return smp;
        };
        std::vector<SurfaceSample> samples;
        std::vector<std::pair<int, float>> owner;  // per sample: its vertex and weight
        for (int k = 0; k < n; ++k) {
            std::vector<Tri>& tris = around[size_t(k)];
            std::sort(tris.begin(), tris.end(), [](const Tri& a, const Tri& b) { return a.area > b.area; });
            int placed = 0;
            for (size_t t = 0; t < tris.size() && t < 2; ++t) {
                const Tri& tr = tris[t];
                const float w[3] = {11.0f / 18.0f, 7.0f / 36.0f, 7.0f / 36.0f};
                glm::vec3 at(0), nrm(0);
                for (int c = 0; c < 3; ++c) {
                    at += position(tr.k[c]) * w[c];
                    nrm += normal(tr.k[c]) * w[c];
                }
                SurfaceSample smp = pushed(at, glm::length(nrm) > 1e-6f ? glm::normalize(nrm) : normal(k));
                if (smp.cluster < 0) continue;
                samples.push_back(smp);
                owner.emplace_back(k, tr.area);
                ++placed;
            }
            if (placed == 0) {
                samples.push_back(pushed(position(k), normal(k)));
                owner.emplace_back(k, 1.0f);
            }
        }
        flags_.inhibitRadius = kVertexInhibit;
        std::vector<SampleLight> lit = light(samples, candidatesFor(samples));
        std::vector<SampleLight> out(static_cast<size_t>(n));
        std::vector<float> weight(size_t(n), 0.0f);
        for (size_t j = 0; j < samples.size(); ++j) {
            const auto [k, w] = owner[j];
            out[size_t(k)] += lit[j] * w;
            weight[size_t(k)] += w;
        }
        for (int k = 0; k < n; ++k)
            if (weight[size_t(k)] > 0) out[size_t(k)] = out[size_t(k)] / weight[size_t(k)];
        return out;
    }

private:
    const BspSurface& s_;
    const SurfaceSettings& ss_;
    const Illuminator& illum_;
    const BspTree& tree_;
    const std::vector<int>& clusters_;  // of the leaves that hold the surface
    const BspDrawVert* dv_;
    const Bsp& bsp_;
    SampleFlags flags_;
};

}  // namespace

std::vector<SampleLight> lightSurfaceVertexes(const Bsp& bsp, const BspSurface& s, const SurfaceSettings& ss,
                                              const Illuminator& illum, const BspTree& tree,
                                              const std::vector<int>& clusters, bool bumped, bool areaVertex) {
    SurfaceVertexLighter lighter(bsp, s, ss, illum, tree, clusters, bumped);
    return areaVertex ? lighter.overArea() : lighter.onePoint();
}

}  // namespace q3
