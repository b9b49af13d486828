// Light envelopes and the polygon form factor shared by every light type.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "form_factor.h"
#include "light_sources.h"

namespace q3 {

namespace {

// The light's cluster, nudging it out of solid as q3map2 does: all 64
// offsets of 0, 0, 2 and -2 units per axis (x slowest) are tried in turn,
// each from the origin as the last open one left it, and the light keeps
// the last one's cluster, in solid or not.
int lightCluster(Light& l, const BspTree& tree) {
    float p[3] = {l.origin.x, l.origin.y, l.origin.z};
    int cluster = tree.clusterForPoint(p, 0.125f);
    if (cluster >= 0) return cluster;
    static const int steps[4] = {0, 0, 1, -1};
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y)
            for (int z = 0; z < 4; ++z) {
                glm::vec3 o = l.origin + glm::vec3(float(steps[x]), float(steps[y]), float(steps[z])) * 2.0f;
                float q[3] = {o.x, o.y, o.z};
                cluster = tree.clusterForPoint(q, 0.125f);
                if (cluster >= 0) l.origin = o;
            }
    return cluster;
}

// How far the light's falloff keeps it above its tolerance (a -fast
// light), or the world for one that never culls: an area light's form
// factor straight in front of it, Source's 1 / (c + l d + q d^2), q3map2's
// linear and inverse square.
float falloffEnvelope(const Light& l) {
    if (l.type == LightType::Area && !l.winding.empty()) {
        if (!l.fast) return kWorldEnvelope;
        const glm::vec3 dir = -l.normal;
        for (float radius = 100.0f; radius < kWorldEnvelope; radius += 10.0f) {
            glm::vec3 o = l.origin + l.normal * radius;
            if (std::fabs(pointToPolygonFormFactor(o, dir, l.winding)) * l.add <= l.falloffTolerance) return radius;
        }
        return kWorldEnvelope;
    }
    if (l.sourceFalloff) {
        // Where photons / (c + l d + q d^2) falls to the tolerance.
        if (!l.fast) return kWorldEnvelope;
        double a = l.quadraticAttn, b = l.linearAttn, c = l.constantAttn - l.photons / l.falloffTolerance;
        double r = -1;
        if (a > 0) r = (-b + std::sqrt(std::max(0.0, b * b - 4 * a * c))) / (2 * a);
        else if (b > 0) r = -c / b;
        return r > 0 ? float(r) : kWorldEnvelope;
    }
    const float intensity = l.photons;
    if (!l.attenDistance) return kWorldEnvelope;
    if (l.fast)
        return l.attenLinear ? (intensity * kLinearScale - l.falloffTolerance) / l.fade
                             : std::sqrt(intensity / l.falloffTolerance) + 0;
    return l.attenLinear ? (intensity * kLinearScale) / l.fade : kWorldEnvelope;
}

// The bounds of the leaves each cluster sees, found once a cluster (lights
// share clusters by the hundred).
class ClusterBounds {
public:
    ClusterBounds(const Bsp& bsp, const BspTree& tree) : bsp_(bsp), tree_(tree) {}
    const std::pair<glm::vec3, glm::vec3>& of(int cluster) {
        if (size_t(cluster) >= bounds_.size()) {
            bounds_.resize(size_t(cluster) + 1);
            found_.resize(size_t(cluster) + 1, 0);
        }
        auto& b = bounds_[size_t(cluster)];
        if (found_[size_t(cluster)]) return b;
        found_[size_t(cluster)] = 1;
        b = {glm::vec3(1e30f), glm::vec3(-1e30f)};
        for (const BspLeaf& leaf : bsp_.leafs) {
            if (leaf.cluster < 0 || !tree_.clusterVisible(cluster, leaf.cluster)) continue;
            b.first = glm::min(b.first, glm::vec3(float(leaf.mins[0]), float(leaf.mins[1]), float(leaf.mins[2])));
            b.second = glm::max(b.second, glm::vec3(float(leaf.maxs[0]), float(leaf.maxs[1]), float(leaf.maxs[2])));
        }
        return b;
    }

private:
    const Bsp& bsp_;
    const BspTree& tree_;
    std::vector<std::pair<glm::vec3, glm::vec3>> bounds_;
    std::vector<uint8_t> found_;
};

// The bounds of every leaf the light's cluster sees, with the light; and
// the radius they allow, reflected about the light.
float pvsBounds(Light& l, ClusterBounds& clusters) {
    const auto& [leafMins, leafMaxs] = clusters.of(l.cluster);
    const glm::vec3 mins = glm::min(leafMins, l.origin);
    const glm::vec3 maxs = glm::max(leafMaxs, l.origin);
    l.pvsMins = mins;
    l.pvsMaxs = maxs;
    const glm::vec3 rmaxs = glm::max(maxs, l.origin * 2.0f - mins);
    return glm::length(rmaxs - l.origin);
}

}  // namespace

void setupEnvelopes(std::vector<Light>& lights, const Bsp& bsp, const BspTree& tree, bool fastFlag, bool noFastPoint,
                    LightCounts* counts) {
    std::vector<Light> kept;
    kept.reserve(lights.size());
    size_t culled = 0;
    ClusterBounds clusters(bsp, tree);
    for (Light& l : lights) {
        if (l.type == LightType::Sun) {
            l.cluster = 0;
            l.envelope = kWorldEnvelope;
            kept.push_back(std::move(l));
            continue;
        }
        l.cluster = lightCluster(l, tree);
        if (l.cluster < 0) {
            ++culled;
            continue;
        }
        l.fast = fastFlag || (!noFastPoint && l.type != LightType::Area);
        l.envelope = falloffEnvelope(l);
        if (l.fadeEnd > 0) l.envelope = std::min(l.envelope, l.fadeEnd);
        l.envelope = std::min(l.envelope, pvsBounds(l, clusters));
        if (l.envelope <= 0) {
            ++culled;
            continue;
        }
        kept.push_back(std::move(l));
    }
    lights.swap(kept);
    if (counts) counts->culled = culled;
}

}  // namespace q3
