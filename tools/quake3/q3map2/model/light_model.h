// The light model: how much light one light source gives one receiver before
// shadows, the direction it comes from, and the ray that decides whether
// something is in the way. One place for every light type (point, spot,
// linear and Source-style falloff, area with its form factor, sun) and every
// receiver: a surface sample (luxel, vertex, and later radiosity patches and
// basis directions) or a point in space with no surface (light grid cells).
//
// The two receivers follow q3map2, which lights them differently: a surface
// has the cosine (angle) terms, back-face and coplanar rejections and
// two-sidedness; a point has none of those, takes an area light's form
// factor facing the light, and is limited to the light's PVS bounds.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vector_relational.hpp>

#include "light_sources.h"
#include "light_visibility.h"
#include "trace/trace_types.h"

namespace q3 {

struct Receiver {
    glm::vec3 origin{0};
    glm::vec3 normal{0, 0, 1};  // surfaces only
    int cluster = -1;
    bool surface = true;        // false: a point in space (no normal, no angle terms)
    bool twoSided = false;      // a surface lit from both sides
    float inhibit = 0;          // shadow-ray hits nearer the origin than this are ignored
};

// What reaches a receiver from one light, before shadows.
struct LightArrival {
    glm::vec3 color{0};      // linear light: the light's colour times `add`
    glm::vec3 dir{0, 0, 1};  // unit vector towards the light
    float add = 0;           // the scalar intensity
    Ray shadow;              // to the light (suns: towards the sky)
    bool sun = false;
    int skyShader = -1;  // suns: the sky their ray must reach (Light::skyShader)
    // The receiver cosine `color` contains (n . dir for most lights, 1 for a
    // light without angle attenuation or a point in space); RNM divides it
    // out to give each basis direction its own cosine.
    float cosine = 1;
};

// Where an area light's form factor is taken: a point pushed off the
// emitter's plane, the orientation of the receiving differential area, and
// the direction to the light.
struct FormFactorQuery {
    glm::vec3 point{0}, normal{0, 0, 1}, dir{0, 0, 1};
    float dist = 0;  // from the receiver to the light's origin, along dir
};

enum class Reach { None, Arrives, NeedsFormFactor };

// q3map2's distance with -extradist, never under 16 units.
inline float q3Distance(const Light& l, float dist);

// Half-Lambert attenuation (Valve's): a cosine above 0.001 becomes
// ((min(cos, 1) + 1) / 2)^2; a grazing or back-facing one gives nothing.
inline float halfLambert(float cosine) {
    if (!(cosine > 0.001f)) return 0;
    const float d = std::min(cosine, 1.0f) * 0.5f + 0.5f;
    return d * d;
}

// Luminance weights q3map2 uses for light directions.
inline float lightGray(const glm::vec3& c) { return c.x * 0.299f + c.y * 0.587f + c.z * 0.114f; }

class LightModel {
public:
    // `halfLambert`: -lightanglehl, the angle term of point, spot and sun
    // lights at surfaces as ((n . l) / 2 + 1/2)^2.
    explicit LightModel(const LightVisibility& visibility, bool halfLambert = false)
        : vis_(visibility), faster_(visibility.faster()), halfLambert_(halfLambert) {}

    // Everything but an area light's form factor: Arrives with `out` filled,
    // None, or (area lights without -faster) NeedsFormFactor with `q` filled;
    // finishArea() then turns the factor into the arrival.
    Reach reach(const Light& l, const Receiver& r, LightArrival& out, FormFactorQuery& q) const {
        return r.surface ? reachAt<true>(l, r, out, q) : reachAt<false>(l, r, out, q);
    }
    // The same for a receiver whose kind the caller knows (`Surface` must
    // equal r.surface): one body, compiled once per kind for the hot loops.
    template <bool Surface>
    Reach reachAt(const Light& l, const Receiver& r, LightArrival& out, FormFactorQuery& q) const;
    // The first rejections of an area light at a surface receiver and its
    // form factor query (reach() for area lights calls this). Without
    // `cutOff` a -fast light's falloff tolerance is not applied (a light
    // tree node's representative stands for more light than its own).
    bool areaQuery(const Light& l, const Receiver& r, FormFactorQuery& q, bool cutOff = true) const;
    // The same for a receiver whose kind the caller knows (r.surface).
    template <bool Surface>
    bool areaQueryAt(const Light& l, const Receiver& r, FormFactorQuery& q, bool cutOff = true) const;
    bool finishArea(const Light& l, const Receiver& r, const FormFactorQuery& q, float factor, LightArrival& out,
                    bool cutOff = true) const;

private:
    // A sun's arrival (the receiver's cosine for a surface).
    template <bool Surface>
    Reach sunArrival(const Light& l, const Receiver& r, LightArrival& out) const;
    // The intensity a point, spot or (-faster) area light gives at distance
    // `dist` along `dir`, before shadows; false when it gives nothing.
    template <bool Surface>
    bool pointIntensity(const Light& l, const Receiver& r, const glm::vec3& dir, float dist, float& add) const;
    // The cut-off, colour and shadow ray every light type shares. With
    // `targetDist` given, the shadow ray runs along `dir` for that length
    // (the caller's own direction to the target), else it is found here.
    bool finish(const Light& l, const Receiver& r, float add, const glm::vec3& dir, const glm::vec3& target,
                LightArrival& out, float targetDist = -1, bool cutOff = true) const;
    const LightVisibility& vis_;
    bool faster_;
    bool halfLambert_;
};

// The definitions are here, inline: they run for every sample and light in
// the passes' innermost loops.


inline float q3Distance(const Light& l, float dist) {
    return std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
}

inline bool LightModel::finish(const Light& l, const Receiver& r, float add, const glm::vec3& dir, const glm::vec3& target,
                        LightArrival& out, float targetDist, bool cutOff) const {
    if (add <= 0 || (cutOff && l.fast && add <= l.falloffTolerance)) return false;
    out.color = l.color * add;
    out.add = add;
    out.dir = dir;
    out.sun = false;
    out.cosine = 1;
    out.shadow = Ray{};
    out.shadow.origin = r.origin;
    out.shadow.tmin = r.inhibit;
    if (targetDist > 0) {
        out.shadow.dir = dir;
        out.shadow.tmax = targetDist;
        return true;
    }
    glm::vec3 seg = target - r.origin;
    float len = glm::length(seg);
    out.shadow.dir = len > 0 ? seg / len : dir;
    out.shadow.tmax = len;
    return true;
}

template <bool Surface>
[[gnu::always_inline]] inline bool LightModel::areaQueryAt(const Light& l, const Receiver& r, FormFactorQuery& q, bool cutOff) const {
    float d = glm::dot(r.origin, l.normal) - l.planeDist;
    glm::vec3 toLight = l.origin - r.origin;
    if constexpr (Surface) {
        // Cheapest rejections first: behind the emitter's plane, coplanar
        // with it, behind the sample, not in its PVS, beyond the envelope.
        if (d < 3.0f) {
            if (behindOneSidedEmitter(l, d)) return false;
            if (d > -3.0f && glm::dot(r.normal, l.normal) > 0.9f) return false;
        }
        if (!r.twoSided && glm::dot(toLight, r.normal) < 0) return false;
        if (!vis_.clusterSees(r.cluster, l.cluster)) return false;
        float dist2 = glm::dot(toLight, toLight);
        if (dist2 <= 0 || dist2 >= l.envelope * l.envelope) return false;
        q.point = pushedOffEmitter(l, r.origin, d);
        if (cutOff && l.fast && l.area > 0) {
            glm::vec3 fromPushed = l.origin - q.point;
            if (areaLightBelowTolerance(l, std::sqrt(glm::dot(fromPushed, fromPushed)))) return false;
        }
        q.dist = std::sqrt(dist2);
        q.dir = toLight / q.dist;
        q.normal = r.normal;
        return true;
    } else {
        // A point in space: the light's cluster and PVS bounds, the envelope,
        // the back of a one-sided emitter; the differential area faces the light.
        if (!vis_.clusterSees(r.cluster, l.cluster) || outsidePvsBounds(l, r.origin)) return false;
        const float dist2 = glm::dot(toLight, toLight);
        if (dist2 > l.envelope * l.envelope || dist2 <= 0 || behindOneSidedEmitter(l, d)) return false;
        const float dist = std::sqrt(dist2);
        q.point = pushedOffEmitter(l, r.origin, d);
        // The form factor's bound already falls short of the cut-off: the light
        // would be dropped after it, so it is not computed.
        if (cutOff && areaLightBelowTolerance(l, glm::length(l.origin - q.point))) return false;
        q.dir = toLight / dist;
        q.dist = dist;
        q.normal = q.dir;
        return true;
    }
}

inline bool LightModel::areaQuery(const Light& l, const Receiver& r, FormFactorQuery& q, bool cutOff) const {
    return r.surface ? areaQueryAt<true>(l, r, q, cutOff) : areaQueryAt<false>(l, r, q, cutOff);
}

inline bool LightModel::finishArea(const Light& l, const Receiver& r, const FormFactorQuery& q, float factor,
                            LightArrival& out, bool cutOff) const {
    glm::vec3 target = l.origin;
    float targetDist = q.dist;
    if (factor <= 0) {
        // The back of a two-sided emitter (or of a two-sided receiving
        // surface) is lit like its front; a surface's shadow ray then ends
        // just behind the emitter.
        if (factor < 0 && (l.twoSided || (r.surface && r.twoSided))) {
            factor = -factor;
            if (r.surface) {
                target = l.origin - l.normal * 2.0f;
                targetDist = -1;
            }
        } else {
            return false;
        }
    }
    if (!finish(l, r, factor * l.add, q.dir, target, out, targetDist, cutOff)) return false;
    // The form factor holds the receiver's cosine over the whole emitter; its
    // centre's direction stands for it (not below 0.1 near a grazing emitter).
    if (r.surface) out.cosine = std::max(0.1f, std::fabs(glm::dot(r.normal, q.dir)));
    return true;
}

template <bool Surface>
inline Reach LightModel::sunArrival(const Light& l, const Receiver& r, LightArrival& out) const {
    float add = l.photons;
    if constexpr (Surface) {
        float angle = l.attenAngle ? glm::dot(r.normal, l.normal) : 1.0f;
        if (r.twoSided && angle < 0) angle = -angle;
        if (l.attenAngle && halfLambert_) angle = halfLambert(angle);
        add = l.photons * angle;
    }
    if (add <= 0) return Reach::None;
    out.color = l.color * add;
    out.add = add;
    out.dir = l.normal;
    out.sun = true;
    out.skyShader = l.skyShader;
    out.cosine = 1;
    if constexpr (Surface)
        if (l.attenAngle) out.cosine = std::fabs(glm::dot(r.normal, l.normal));
    out.shadow = Ray{};
    out.shadow.origin = r.origin;
    out.shadow.dir = l.normal;
    out.shadow.tmin = r.inhibit;
    out.shadow.tmax = kWorldEnvelope;
    return Reach::Arrives;
}

template <bool Surface>
inline bool LightModel::pointIntensity(const Light& l, const Receiver& r, const glm::vec3& dir, float dist,
                                       float& add) const {
    add = 0;
    if (l.type == LightType::Area) {
        // -faster: an area light as a point light with both cosines.
        float dd = q3Distance(l, dist);
        if constexpr (!Surface) {
            add = l.photons / (dd * dd);
        } else {
            float d = glm::dot(r.origin, l.normal) - l.planeDist;
            if (d < 3.0f) {
                if (behindOneSidedEmitter(l, d)) return false;
                if (d > -3.0f && glm::dot(r.normal, l.normal) > 0.9f) return false;
            }
            float angle = glm::dot(r.normal, dir);
            if (r.twoSided && angle < 0) angle = -angle;
            angle *= -glm::dot(l.normal, dir);
            if (angle < 0 && (r.twoSided || l.twoSided)) angle = -angle;
            add = l.photons / (dd * dd) * angle;
        }
    } else {
        float angle = 1.0f;
        if constexpr (Surface) {
            if (l.attenAngle) {
                angle = glm::dot(r.normal, dir);
                if (r.twoSided && angle < 0) angle = -angle;
                if (halfLambert_) angle = halfLambert(angle);
            }
            if (l.angleScale != 0) angle = std::min(1.0f, angle / l.angleScale);
        }
        if (l.attenLinear) {
            add = std::max(0.0f, angle * l.photons * kLinearScale - q3Distance(l, dist) * l.fade);
            if (l.fadeEnd > 0) add *= fadeFactor(dist, l.fadeStart, l.fadeEnd);
        } else if (l.sourceFalloff) {
            add = std::max(0.0f, l.photons * sourceFalloff(l, dist) * angle);
        } else {
            // q3map2's operation order, so its maps come out bit for bit.
            float dd = q3Distance(l, dist);
            add = std::max(0.0f, l.photons / (dd * dd) * angle);
            if (l.fadeEnd > 0) add *= fadeFactor(dist, l.fadeStart, l.fadeEnd);
        }
        if (l.type == LightType::Spot) {
            if (l.sourceCone) {
                add *= sourceConeFactor(l, glm::dot(-dir, l.normal));
            } else {
                float distByNormal = glm::dot(r.origin - l.origin, l.normal);
                if (distByNormal < 0) return false;
                float radiusAtDist = l.radiusByDist * distByNormal;
                float sampleRadius = glm::length(r.origin - (l.origin + l.normal * distByNormal));
                if (sampleRadius >= radiusAtDist) return false;
                // The last 32 units of the cone fade out.
                if (sampleRadius > radiusAtDist - 32.0f) add *= (radiusAtDist - sampleRadius) / 32.0f;
            }
        }
    }
    return true;
}

template <bool Surface>
inline Reach LightModel::reachAt(const Light& l, const Receiver& r, LightArrival& out, FormFactorQuery& q) const {
    if (l.type == LightType::Sun) return sunArrival<Surface>(l, r, out);
    // An area light's form factor is taken after the rejections of
    // areaQuery(), which are the receiver kind's own.
    if (l.type == LightType::Area && !faster_)
        return areaQueryAt<Surface>(l, r, q) ? Reach::NeedsFormFactor : Reach::None;

    if (Surface && !r.twoSided && glm::dot(l.origin - r.origin, r.normal) < 0) return Reach::None;
    if (!vis_.clusterSees(r.cluster, l.cluster)) return Reach::None;
    if (!Surface && outsidePvsBounds(l, r.origin)) return Reach::None;
    glm::vec3 toLight = l.origin - r.origin;
    float dist = glm::length(toLight);
    // (q3map2 keeps a point exactly at the envelope, a surface not.)
    if ((Surface ? dist >= l.envelope : dist > l.envelope) || dist <= 0) return Reach::None;
    glm::vec3 dir = toLight / dist;

    float add = 0;
    if (!pointIntensity<Surface>(l, r, dir, dist, add)) return Reach::None;
    if (!finish(l, r, add, dir, l.origin, out, dist)) return Reach::None;
    if constexpr (Surface)
        if (l.type == LightType::Area || l.attenAngle) out.cosine = std::fabs(glm::dot(r.normal, dir));
    return Reach::Arrives;
}

}  // namespace q3
