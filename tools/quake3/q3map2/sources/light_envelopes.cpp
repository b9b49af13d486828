// Light envelopes and the polygon form factor shared by every light type.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "form_factor.h"
#include "light_sources.h"

namespace q3 {

void setupEnvelopes(std::vector<Light>& lights, const Bsp& bsp, const BspTree& tree, bool fastFlag, bool noFastPoint,
                    LightCounts* counts) {
    std::vector<Light> kept;
    kept.reserve(lights.size());
    size_t culled = 0;
    for (Light& l : lights) {
        if (l.type == LightType::Sun) {
            l.cluster = 0;
            l.envelope = kWorldEnvelope;
            kept.push_back(std::move(l));
            continue;
        }
        float p[3] = {l.origin.x, l.origin.y, l.origin.z};
        l.cluster = tree.clusterForPoint(p, 0.125f);
        if (l.cluster < 0) {
            // q3map2's nudge out of solid: all 64 offsets of 0, 0, 2 and -2
            // units per axis (x slowest) are tried in turn, each from the
            // origin as the last open one left it, and the light keeps the
            // last one's cluster, in solid or not.
            static const int steps[4] = {0, 0, 1, -1};
            for (int x = 0; x < 4; ++x)
                for (int y = 0; y < 4; ++y)
                    for (int z = 0; z < 4; ++z) {
                        glm::vec3 o = l.origin + glm::vec3(float(steps[x]), float(steps[y]), float(steps[z])) * 2.0f;
                        float q[3] = {o.x, o.y, o.z};
                        l.cluster = tree.clusterForPoint(q, 0.125f);
                        if (l.cluster >= 0) l.origin = o;
                    }
        }
        if (l.cluster < 0) {
            ++culled;
            continue;
        }
        l.fast = fastFlag || (!noFastPoint && l.type != LightType::Area);
        l.envelope = 0;
        float radius = 0;
        if (l.type == LightType::Area && !l.winding.empty()) {
            l.envelope = kWorldEnvelope;
            if (l.fast) {
                glm::vec3 dir = -l.normal;
                for (radius = 100.0f; radius < kWorldEnvelope; radius += 10.0f) {
                    glm::vec3 o = l.origin + l.normal * radius;
                    if (std::fabs(pointToPolygonFormFactor(o, dir, l.winding)) * l.add <= l.falloffTolerance) {
                        l.envelope = radius;
                        break;
                    }
                }
            }
        }
        if (l.envelope <= 0 && l.sourceFalloff) {
            // Where photons / (c + l d + q d^2) falls to the tolerance.
            l.envelope = kWorldEnvelope;
            if (l.fast) {
                double a = l.quadraticAttn, b = l.linearAttn, c = l.constantAttn - l.photons / l.falloffTolerance;
                double r = -1;
                if (a > 0) r = (-b + std::sqrt(std::max(0.0, b * b - 4 * a * c))) / (2 * a);
                else if (b > 0) r = -c / b;
                if (r > 0) l.envelope = float(r);
            }
        }
        if (l.envelope <= 0) {
            float intensity = l.photons;
            if (!l.attenDistance) l.envelope = kWorldEnvelope;
            else if (l.fast) {
                l.envelope = l.attenLinear ? (intensity * kLinearScale - l.falloffTolerance) / l.fade
                                           : std::sqrt(intensity / l.falloffTolerance) + 0;
            } else {
                l.envelope = l.attenLinear ? (intensity * kLinearScale) / l.fade : kWorldEnvelope;
            }
        }
        if (l.fadeEnd > 0) l.envelope = std::min(l.envelope, l.fadeEnd);
        // The bounds of every leaf the light's cluster sees; reflected about
        // the light, they bound how far it can reach.
        glm::vec3 mins(1e30f), maxs(-1e30f);
        for (const BspLeaf& leaf : bsp.leafs) {
            if (leaf.cluster < 0 || !tree.clusterVisible(l.cluster, leaf.cluster)) continue;
            mins = glm::min(mins, glm::vec3(float(leaf.mins[0]), float(leaf.mins[1]), float(leaf.mins[2])));
            maxs = glm::max(maxs, glm::vec3(float(leaf.maxs[0]), float(leaf.maxs[1]), float(leaf.maxs[2])));
        }
        mins = glm::min(mins, l.origin);
        maxs = glm::max(maxs, l.origin);
        l.pvsMins = mins;
        l.pvsMaxs = maxs;
        glm::vec3 rmaxs = glm::max(maxs, l.origin * 2.0f - mins);
        float pvsRadius = glm::length(rmaxs - l.origin);
        l.envelope = std::min(l.envelope, pvsRadius);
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
