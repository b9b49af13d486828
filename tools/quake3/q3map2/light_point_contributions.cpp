// Light reaching a point with no surface (light grid cells): every light's
// contribution with its direction, the point's shadow rays in one batch.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "form_factor.h"
#include "light_ydnar.h"

namespace q3 {

Illuminator::PointStep Illuminator::pointLight(const Light& l, const glm::vec3& p, int cluster, PointPending& pend,
                                               glm::vec3& pushed) const {
    if (!l.grid) return PointStep::Reject;
    float add = 0;
    pend = PointPending{};
    pend.ray.origin = p;
    if (l.type == LightType::Sun) {
        add = l.photons;
        if (add <= 0) return PointStep::Reject;
        pend.dir = l.normal;
        pend.ray.dir = l.normal;
        pend.ray.tmax = kWorldEnvelope;
        pend.color = l.color * add;
        pend.skyShader = l.skyShader;
        pend.sun = true;
        return PointStep::Accept;
    }
    if (!tree_.clusterVisible(cluster, l.cluster)) return PointStep::Reject;
    if (glm::any(glm::lessThan(p, l.pvsMins)) || glm::any(glm::greaterThan(p, l.pvsMaxs))) return PointStep::Reject;
    glm::vec3 toLight = l.origin - p;
    float dist = glm::length(toLight);
    if (dist > l.envelope || dist <= 0) return PointStep::Reject;
    glm::vec3 dir = toLight / dist;
    pend.dir = dir;
    if (l.type == LightType::Area) {
        if (opt_.faster) {
            float dd = std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
            add = l.photons / (dd * dd);
        } else {
            float d = glm::dot(p, l.normal) - l.planeDist;
            if (!l.twoSided && d < -1.0f) return PointStep::Reject;
            pushed = (d > -8.0f && d < 8.0f) ? p + l.normal * (8.0f - d) : p;
            return PointStep::NeedsFactor;
        }
    } else {
        if (l.attenLinear) {
            float dd = std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
            add = std::max(0.0f, l.photons * kLinearScale - dd * l.fade);
            if (l.fadeEnd > 0) add *= fadeFactor(dist, l.fadeStart, l.fadeEnd);
        } else if (l.sourceFalloff) {
            add = l.photons * distanceFalloff(l, dist);
        } else {
            float dd = std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
            add = l.photons / (dd * dd);
            if (l.fadeEnd > 0) add *= fadeFactor(dist, l.fadeStart, l.fadeEnd);
        }
        if (l.type == LightType::Spot) {
            if (l.sourceCone) {
                add *= sourceConeFactor(l, glm::dot(-dir, l.normal));
            } else {
                float distByNormal = glm::dot(p - l.origin, l.normal);
                if (distByNormal < 0) return PointStep::Reject;
                float radiusAtDist = l.radiusByDist * distByNormal;
                float sampleRadius = glm::length(p - (l.origin + l.normal * distByNormal));
                if (sampleRadius >= radiusAtDist) return PointStep::Reject;
                if (sampleRadius > radiusAtDist - 32.0f) add *= (radiusAtDist - sampleRadius) / 32.0f;
            }
        }
    }
    return finishPoint(l, p, add, pend);
}

Illuminator::PointStep Illuminator::pointAreaFinish(const Light& l, const glm::vec3& p, float factor,
                                                    PointPending& pend) const {
    if (factor == 0) return PointStep::Reject;
    if (factor < 0) {
        if (!l.twoSided) return PointStep::Reject;
        factor = -factor;
    }
    return finishPoint(l, p, factor * l.add, pend);
}

Illuminator::PointStep Illuminator::finishPoint(const Light& l, const glm::vec3& p, float add, PointPending& pend) const {
    if (add <= 0 || (l.fast && add <= l.falloffTolerance)) return PointStep::Reject;
    glm::vec3 seg = l.origin - p;
    pend.ray.tmax = glm::length(seg);
    pend.ray.dir = pend.ray.tmax > 0 ? seg / pend.ray.tmax : pend.dir;
    pend.color = l.color * add;
    return PointStep::Accept;
}

void Illuminator::tracePending(PointScratch& sc) const {
    sc.trans.assign(sc.pending.size(), Transmission{});
    if (opt_.notrace) return;
    sc.rays.clear();
    sc.which.clear();
    for (size_t i = 0; i < sc.pending.size(); ++i)
        if (!sc.pending[i].sun) {
            sc.rays.push_back(sc.pending[i].ray);
            sc.which.push_back(i);
        }
    sc.traced.assign(sc.rays.size(), Transmission{});
    scene_.transmissionBatch(sc.rays, sc.traced);
    for (size_t k = 0; k < sc.which.size(); ++k) sc.trans[sc.which[k]] = sc.traced[k];
    for (size_t i = 0; i < sc.pending.size(); ++i)
        if (sc.pending[i].sun) sc.trans[i] = scene_.toSky(sc.pending[i].ray, sc.pending[i].skyShader);
    rays_.fetch_add(sc.pending.size(), std::memory_order_relaxed);
}

void Illuminator::pointContributions(const glm::vec3& p, int cluster, std::vector<PointContribution>& out) const {
    std::vector<uint32_t> all(lights_.size());
    for (uint32_t i = 0; i < lights_.size(); ++i) all[i] = i;
    PointScratch scratch;
    pointContributions4({&p, 1}, {&cluster, 1}, all, {&out, 1}, scratch);
}

void Illuminator::pointContributions4(std::span<const glm::vec3> points, std::span<const int> clusters,
                                      const std::vector<uint32_t>& lightList,
                                      std::span<std::vector<PointContribution>> out, PointScratch& sc) const {
    const size_t n = std::min<size_t>(points.size(), 4);
    for (size_t k = 0; k < n; ++k) sc.pendingOf[k].clear();
    PointPending pend[4];
    glm::vec3 pushed[4], facPoints[4], facDirs[4];
    float factors[4];
    size_t facOwner[4];
    for (uint32_t li : lightList) {
        const Light& l = lights_[li];
        size_t needing = 0;
        for (size_t k = 0; k < n; ++k) {
            PointStep step = pointLight(l, points[k], clusters[k], pend[k], pushed[k]);
            if (step == PointStep::Accept) sc.pendingOf[k].push_back(pend[k]);
            else if (step == PointStep::NeedsFactor) {
                facPoints[needing] = pushed[k];
                facDirs[needing] = pend[k].dir;
                facOwner[needing++] = k;
            }
        }
        if (needing == 0) continue;
        if (needing == 1) factors[0] = pointToPolygonFormFactor(facPoints[0], facDirs[0], l.winding);
        else pointToPolygonFormFactors({facPoints, needing}, {facDirs, needing}, l.winding, {factors, needing});
        for (size_t j = 0; j < needing; ++j) {
            size_t k = facOwner[j];
            if (pointAreaFinish(l, points[k], factors[j], pend[k]) == PointStep::Accept)
                sc.pendingOf[k].push_back(pend[k]);
        }
    }
    for (size_t k = 0; k < n; ++k) {
        out[k].clear();
        sc.pending.swap(sc.pendingOf[k]);
        tracePending(sc);
        for (size_t i = 0; i < sc.pending.size(); ++i)
            if (!sc.trans[i].blocked()) out[k].push_back({sc.pending[i].color * sc.trans[i].color, sc.pending[i].dir});
        sc.pending.swap(sc.pendingOf[k]);
    }
}

}  // namespace q3
