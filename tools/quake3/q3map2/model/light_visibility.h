// What can reach what, for every receiver kind and the light tree's cuts:
// whether two PVS clusters see each other, how far a light reaches (its
// envelope, its PVS bounds for points in space, the back of a one-sided
// emitter, an area light's -fast bound), where a receiver stands when an
// area light's form factor is taken (the push off the emitter's plane),
// and the shadow rays that decide the rest.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vector_relational.hpp>

#include "bsp/bsp_tree.h"
#include "light_sources.h"
#include "trace/trace_scene.h"

namespace q3 {

// The two kinds of receiver q3map2 lights differently: a surface sample
// (cosine terms, the light's cluster) and a point in space (grid cells: the
// light's PVS bounds, no cosines).
enum class ReceiverKind { Surface, Point };

// What a shadow ray has to find out: nothing (-notrace, a surface that
// receives no shadows, sunlight a shader forces), whether anything opaque
// is in the way (a scene without alpha-shadow, filter or sky surfaces),
// what the way lets through, or whether a sun's ray reaches the sky.
enum class ShadowTest { None, Opaque, Transmission, Sky };

// The point an area light's form factor is taken at: one within 8 units of
// the emitter's plane (d, signed, along its facing) is pushed to 8 units in
// front of it, as q3map2 pushes samples that sit against an emitter.
inline glm::vec3 pushedOffEmitter(const Light& l, const glm::vec3& p, float d) {
    return (d > -8.0f && d < 8.0f) ? p + l.normal * (8.0f - d) : p;
}

// An area light gives nothing to a point more than a unit behind its plane
// unless it emits from both faces.
inline bool behindOneSidedEmitter(const Light& l, float d) { return !l.twoSided && d < -1.0f; }

// A point in space outside the light's PVS bounds gets nothing from it.
inline bool outsidePvsBounds(const Light& l, const glm::vec3& p) {
    return glm::any(glm::lessThan(p, l.pvsMins)) || glm::any(glm::greaterThan(p, l.pvsMaxs));
}

// The fast cut-off bound of an area light: its form factor at distance d
// from the emitter's centre never exceeds area / (pi (d - radius)^2), so a
// light that cannot beat its falloff tolerance there is skipped.
inline bool areaLightBelowTolerance(const Light& l, float distToCentre) {
    if (!l.fast || l.area <= 0) return false;
    float dmin = distToCentre - l.radius;
    return dmin > 1.0f && l.add * l.area / (3.14159265f * dmin * dmin) <= l.falloffTolerance;
}

class LightVisibility {
public:
    // `scene` may be null for a caller that never traces (bounds, tests).
    LightVisibility(const BspTree& tree, const TraceScene* scene, bool faster) : tree_(tree), scene_(scene), faster_(faster) {}

    const BspTree& tree() const { return tree_; }
    const TraceScene& scene() const { return *scene_; }
    bool faster() const { return faster_; }

    bool clusterSees(int receiver, int light) const { return tree_.clusterVisible(receiver, light); }
    bool anyClusterSees(const std::vector<int>& receivers, int light) const {
        for (int c : receivers)
            if (tree_.clusterVisible(c, light)) return true;
        return false;
    }
    // Running counts of the lights (by cluster, in a fixed order) `cluster`
    // sees: prefix[k] lights among the first k.
    void visibleCounts(int cluster, std::span<const int> lightClusters, std::vector<uint32_t>& prefix) const;

    // False when no receiver of `kind` inside [mins, maxs] can get anything
    // from `l`: the box is beyond its envelope or (points) outside its PVS
    // bounds, or (area lights) wholly behind a one-sided emitter or so far
    // that the -fast bound, from a receiver pushed up to `pushMargin` units
    // (negative: no bound test), is under the cut-off. PVS clusters are the
    // caller's test.
    bool mayReachBox(const Light& l, const glm::vec3& mins, const glm::vec3& maxs, ReceiverKind kind,
                     float pushMargin) const;

    // The test a light's shadow rays need at a receiver: `trace` false
    // for -notrace or a surface that receives no shadows.
    ShadowTest shadowTest(bool sun, bool trace, bool forceSunlight) const {
        if (!trace || (sun && forceSunlight)) return ShadowTest::None;
        if (sun) return ShadowTest::Sky;
        return scene_->hasSpecial() ? ShadowTest::Transmission : ShadowTest::Opaque;
    }
    // What each ray lets through (colour 1 when nothing is in the way, 0
    // when something opaque is). Sky rays must reach a sky surface of
    // `skyShader` (passing through other skies), or any sky when it is -1.
    void trace(std::span<const Ray> rays, ShadowTest test, std::span<Transmission> out,
               std::vector<uint8_t>& scratch, int skyShader = -1) const;

private:
    const BspTree& tree_;
    const TraceScene* scene_;
    bool faster_;
};

inline bool LightVisibility::mayReachBox(const Light& l, const glm::vec3& mins, const glm::vec3& maxs,
                                         ReceiverKind kind, float pushMargin) const {
    if (l.type == LightType::Sun) return true;
    const bool point = kind == ReceiverKind::Point;
    if (point && (glm::any(glm::lessThan(maxs, l.pvsMins)) || glm::any(glm::greaterThan(mins, l.pvsMaxs))))
        return false;
    const glm::vec3 gap = l.origin - glm::clamp(l.origin, mins, maxs);
    const float nearest = glm::length(gap);
    // (q3map2 keeps a point exactly at the envelope, a surface not.)
    if (point ? nearest > l.envelope : nearest >= l.envelope) return false;
    if (l.type != LightType::Area) return true;
    // -faster lights a point in space from an area light as from a point,
    // with no plane to be behind.
    if (point && faster_) return true;
    if (!l.twoSided) {
        glm::vec3 far(l.normal.x > 0 ? maxs.x : mins.x, l.normal.y > 0 ? maxs.y : mins.y,
                      l.normal.z > 0 ? maxs.z : mins.z);
        if (glm::dot(far, l.normal) - l.planeDist < -1.0f) return false;
    }
    return pushMargin < 0 || faster_ || !areaLightBelowTolerance(l, nearest - pushMargin);
}

}  // namespace q3
