// Light reaching a point with no surface (light grid cells): every grid
// light's arrival (light_model.h) with its direction, the point's shadow
// rays in one batch.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "form_factor.h"
#include "illuminator.h"

namespace q3 {

void Illuminator::tracePending(const PointPending* pending, size_t count, PointScratch& sc) const {
    sc.trans.assign(count, Transmission{});
    if (settings_.notrace) return;
    // Batches: the other lights' rays to the lights, then the suns' rays to
    // the sky, one batch per sky they must reach (in the order first met).
    std::vector<int>& skies = sc.skies;
    skies.clear();
    for (size_t i = 0; i < count; ++i)
        if (pending[i].arrival.sun && std::find(skies.begin(), skies.end(), pending[i].arrival.skyShader) == skies.end())
            skies.push_back(pending[i].arrival.skyShader);
    for (int batch = -1; batch < int(skies.size()); ++batch) {
        const bool sun = batch >= 0;
        sc.rays.clear();
        sc.which.clear();
        for (size_t i = 0; i < count; ++i)
            if (pending[i].arrival.sun == sun && (!sun || pending[i].arrival.skyShader == skies[size_t(batch)])) {
                sc.rays.push_back(pending[i].arrival.shadow);
                sc.which.push_back(i);
            }
        if (sc.rays.empty()) continue;
        sc.traced.resize(sc.rays.size());
        visibility_.trace(sc.rays, pointShadowTest(sun), sc.traced, sc.occluded, sun ? skies[size_t(batch)] : -1);
        for (size_t k = 0; k < sc.which.size(); ++k) sc.trans[sc.which[k]] = sc.traced[k];
    }
    rays_.fetch_add(count, std::memory_order_relaxed);
}

std::array<float, 6> Illuminator::projectedFaces(const glm::vec3& dir) {
    std::array<float, 6> f{};
    for (int a = 0; a < 3; ++a) f[size_t(2 * a + (dir[a] < 0 ? 1 : 0))] = std::fabs(dir[a]);
    return f;
}

std::array<float, 6> Illuminator::areaFaces(const Light& l, const glm::vec3& p, float factor) {
    std::array<float, 6> f = axisFormFactors(p, l.winding);
    // Behind the emitter's plane (a two-sided one) the factors come out
    // negative: the back is lit like the front.
    const float side = glm::dot(p, l.normal) - l.planeDist < 0 ? -1.0f : 1.0f;
    for (float& x : f) x = factor > 0 ? std::max(0.0f, side * x) / factor : 0.0f;
    return f;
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
    glm::vec3 facPoints[4], facDirs[4];
    FormFactorQuery queries[4];
    float factors[4];
    size_t facOwner[4];
    Receiver receivers[4];
    for (size_t k = 0; k < n; ++k) {
        receivers[k].origin = points[k];
        receivers[k].cluster = clusters[k];
        receivers[k].surface = false;
        sc.pendingCount[k] = 0;
    }
    // The next free slot of point k; it is kept only when the light arrives.
    auto slot = [&](size_t k) -> PointPending& {
        std::vector<PointPending>& v = sc.pendingOf[k];
        if (sc.pendingCount[k] == v.size()) v.resize(v.size() * 2 + 16);
        return v[sc.pendingCount[k]];
    };
    auto accept = [&](size_t k) { ++sc.pendingCount[k]; };
    for (uint32_t li : lightList) {
        const Light& l = lights_[li];
        if (!l.grid) continue;
        size_t needing = 0;
        for (size_t k = 0; k < n; ++k) {
            FormFactorQuery& q = queries[needing];
            Reach step = model_.reachAt<false>(l, receivers[k], slot(k).arrival, q);
            if (step == Reach::Arrives) {
                slot(k).light = ~0u;
                accept(k);
            }
            else if (step == Reach::NeedsFormFactor) {
                facPoints[needing] = q.point;
                facDirs[needing] = q.normal;
                facOwner[needing++] = k;
            }
        }
        if (needing == 0) continue;
        if (needing == 1) factors[0] = pointToPolygonFormFactor(facPoints[0], facDirs[0], l.winding);
        else pointToPolygonFormFactors({facPoints, needing}, {facDirs, needing}, l.winding, {factors, needing});
        for (size_t j = 0; j < needing; ++j) {
            size_t k = facOwner[j];
            PointPending& pending = slot(k);
            if (!model_.finishArea(l, receivers[k], queries[j], factors[j], pending.arrival)) continue;
            pending.light = li;
            pending.point = queries[j].point;
            pending.factor = std::fabs(factors[j]);
            accept(k);
        }
    }
    for (size_t k = 0; k < n; ++k) {
        const PointPending* pending = sc.pendingOf[k].data();
        const size_t count = sc.pendingCount[k];
        tracePending(pending, count, sc);
        out[k].resize(count);
        size_t kept = 0;
        for (size_t i = 0; i < count; ++i)
            if (!sc.trans[i].blocked()) {
                PointContribution& c = out[k][kept++];
                c.color = pending[i].arrival.color * sc.trans[i].color;
                c.dir = pending[i].arrival.dir;
                // (the slot may hold an earlier point's contribution)
                c.face = {};
                if (settings_.cubeFaces)
                    c.face = pending[i].light == ~0u
                                 ? projectedFaces(c.dir)
                                 : areaFaces(lights_[pending[i].light], pending[i].point, pending[i].factor);
            }
        out[k].resize(kept);
    }
}

}  // namespace q3
