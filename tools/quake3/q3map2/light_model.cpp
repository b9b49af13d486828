#include "light_model.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

namespace q3 {

float q3Distance(const Light& l, float dist) {
    return std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
}

bool areaLightBelowTolerance(const Light& l, float distToCentre) {
    if (!l.fast || l.area <= 0) return false;
    float dmin = distToCentre - l.radius;
    return dmin > 1.0f && l.add * l.area / (3.14159265f * dmin * dmin) <= l.falloffTolerance;
}

bool areaLightMayReachBox(const Light& l, const glm::vec3& mins, const glm::vec3& maxs, float margin, bool faster) {
    if (!l.twoSided) {
        glm::vec3 far(l.normal.x > 0 ? maxs.x : mins.x, l.normal.y > 0 ? maxs.y : mins.y,
                      l.normal.z > 0 ? maxs.z : mins.z);
        if (glm::dot(far, l.normal) - l.planeDist < -1.0f) return false;
    }
    if (margin >= 0 && !faster) {
        glm::vec3 d = l.origin - glm::clamp(l.origin, mins, maxs);
        if (areaLightBelowTolerance(l, std::sqrt(glm::dot(d, d)) - margin)) return false;
    }
    return true;
}

bool LightModel::finish(const Light& l, const Receiver& r, float add, const glm::vec3& dir, const glm::vec3& target,
                        LightArrival& out) const {
    if (add <= 0 || (l.fast && add <= l.falloffTolerance)) return false;
    out.color = l.color * add;
    out.add = add;
    out.dir = dir;
    out.sun = false;
    glm::vec3 seg = target - r.origin;
    float len = glm::length(seg);
    out.shadow = Ray{};
    out.shadow.origin = r.origin;
    out.shadow.dir = len > 0 ? seg / len : dir;
    out.shadow.tmin = 0;
    out.shadow.tmax = len;
    return true;
}

bool LightModel::areaQuery(const Light& l, const Receiver& r, FormFactorQuery& q) const {
    float d = glm::dot(r.origin, l.normal) - l.planeDist;
    glm::vec3 toLight = l.origin - r.origin;
    if (r.surface) {
        // Cheapest rejections first: behind the emitter's plane, coplanar
        // with it, behind the sample, not in its PVS, beyond the envelope.
        if (d < 3.0f) {
            if (!l.twoSided && d < -1.0f) return false;
            if (d > -3.0f && glm::dot(r.normal, l.normal) > 0.9f) return false;
        }
        if (!r.twoSided && glm::dot(toLight, r.normal) < 0) return false;
        if (!tree_.clusterVisible(r.cluster, l.cluster)) return false;
        float dist2 = glm::dot(toLight, toLight);
        if (dist2 <= 0 || dist2 >= l.envelope * l.envelope) return false;
        q.point = (d > -8.0f && d < 8.0f) ? r.origin + l.normal * (8.0f - d) : r.origin;
        if (l.fast && l.area > 0) {
            glm::vec3 fromPushed = l.origin - q.point;
            if (areaLightBelowTolerance(l, std::sqrt(glm::dot(fromPushed, fromPushed)))) return false;
        }
        q.dir = toLight / std::sqrt(dist2);
        q.normal = r.normal;
        return true;
    }
    // A point in space: the differential area faces the light.
    if (!l.twoSided && d < -1.0f) return false;
    q.point = (d > -8.0f && d < 8.0f) ? r.origin + l.normal * (8.0f - d) : r.origin;
    float dist = glm::length(toLight);
    q.dir = toLight / dist;
    q.normal = q.dir;
    return true;
}

bool LightModel::finishArea(const Light& l, const Receiver& r, const FormFactorQuery& q, float factor,
                            LightArrival& out) const {
    glm::vec3 target = l.origin;
    if (factor <= 0) {
        // The back of a two-sided emitter (or of a two-sided receiving
        // surface) is lit like its front; a surface's shadow ray then ends
        // just behind the emitter.
        if (factor < 0 && (l.twoSided || (r.surface && r.twoSided))) {
            factor = -factor;
            if (r.surface) target = l.origin - l.normal * 2.0f;
        } else {
            return false;
        }
    }
    return finish(l, r, factor * l.add, q.dir, target, out);
}

Reach LightModel::reach(const Light& l, const Receiver& r, LightArrival& out, FormFactorQuery& q) const {
    if (l.type == LightType::Sun) {
        float add = l.photons;
        if (r.surface) {
            float angle = l.attenAngle ? glm::dot(r.normal, l.normal) : 1.0f;
            if (r.twoSided && angle < 0) angle = -angle;
            add = l.photons * angle;
        }
        if (add <= 0) return Reach::None;
        out.color = l.color * add;
        out.add = add;
        out.dir = l.normal;
        out.sun = true;
        out.shadow = Ray{};
        out.shadow.origin = r.origin;
        out.shadow.dir = l.normal;
        out.shadow.tmin = 0;
        out.shadow.tmax = kWorldEnvelope;
        return Reach::Arrives;
    }
    // A surface takes an area light's form factor after the rejections of
    // areaQuery() alone; a point after the common ones below.
    const bool formFactor = l.type == LightType::Area && !faster_;
    if (formFactor && r.surface) return areaQuery(l, r, q) ? Reach::NeedsFormFactor : Reach::None;

    if (r.surface && !r.twoSided && glm::dot(l.origin - r.origin, r.normal) < 0) return Reach::None;
    if (!tree_.clusterVisible(r.cluster, l.cluster)) return Reach::None;
    if (!r.surface && (glm::any(glm::lessThan(r.origin, l.pvsMins)) || glm::any(glm::greaterThan(r.origin, l.pvsMaxs))))
        return Reach::None;
    glm::vec3 toLight = l.origin - r.origin;
    float dist = glm::length(toLight);
    // (q3map2 keeps a point exactly at the envelope, a surface not.)
    if ((r.surface ? dist >= l.envelope : dist > l.envelope) || dist <= 0) return Reach::None;
    glm::vec3 dir = toLight / dist;
    if (formFactor) return areaQuery(l, r, q) ? Reach::NeedsFormFactor : Reach::None;

    float add = 0;
    if (l.type == LightType::Area) {
        // -faster: an area light as a point light with both cosines.
        float dd = q3Distance(l, dist);
        if (!r.surface) {
            add = l.photons / (dd * dd);
        } else {
            float d = glm::dot(r.origin, l.normal) - l.planeDist;
            if (d < 3.0f) {
                if (!l.twoSided && d < -1.0f) return Reach::None;
                if (d > -3.0f && glm::dot(r.normal, l.normal) > 0.9f) return Reach::None;
            }
            float angle = glm::dot(r.normal, dir);
            if (r.twoSided && angle < 0) angle = -angle;
            angle *= -glm::dot(l.normal, dir);
            if (angle < 0 && (r.twoSided || l.twoSided)) angle = -angle;
            add = l.photons / (dd * dd) * angle;
        }
    } else {
        float angle = 1.0f;
        if (r.surface) {
            if (l.attenAngle) {
                angle = glm::dot(r.normal, dir);
                if (r.twoSided && angle < 0) angle = -angle;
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
                if (distByNormal < 0) return Reach::None;
                float radiusAtDist = l.radiusByDist * distByNormal;
                float sampleRadius = glm::length(r.origin - (l.origin + l.normal * distByNormal));
                if (sampleRadius >= radiusAtDist) return Reach::None;
                // The last 32 units of the cone fade out.
                if (sampleRadius > radiusAtDist - 32.0f) add *= (radiusAtDist - sampleRadius) / 32.0f;
            }
        }
    }
    return finish(l, r, add, dir, l.origin, out) ? Reach::Arrives : Reach::None;
}

}  // namespace q3
