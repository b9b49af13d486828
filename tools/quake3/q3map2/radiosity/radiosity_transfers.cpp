#include "radiosity_transfers.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "common/progress.h"
#include "form_factor.h"
#include "directions.h"
#include "tangent_frames.h"

namespace q3 {

namespace {

uint32_t hashPatch(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

}  // namespace

void receiverTransfers(const PatchSet& set, const LightmapLayout& layout, const Bsp& bsp, const TraceScene& scene,
                       const std::vector<glm::vec3>& hemisphere, size_t j, std::vector<uint32_t>& senders,
                       std::vector<float>& weights) {
    const TraceGeometry& geometry = scene.geometry();
    thread_local std::vector<Ray> rays;
    thread_local std::vector<Hit> hits;
    thread_local std::vector<uint32_t> seen;
    rays.resize(hemisphere.size());
    hits.resize(hemisphere.size());
    const Patch& p = set.patches[j];
    if (p.area <= 0) return;
    glm::vec3 rt, up;
    tangentFrame(p.normal, rt, up);
    float turn = float(hashPatch(uint32_t(j)) >> 8) / float(1u << 24) * 6.28318530718f;
    float c = std::cos(turn), s = std::sin(turn);
    glm::vec3 origin = p.origin + p.normal * std::max(0.5f, rayEpsilon(p.origin));
    for (size_t k = 0; k < hemisphere.size(); ++k) {
        float x = hemisphere[k].x * c - hemisphere[k].y * s, y = hemisphere[k].x * s + hemisphere[k].y * c;
        Ray& r = rays[k];
        r = Ray{};
        r.origin = origin;
        r.dir = glm::normalize(rt * x + up * y + p.normal * hemisphere[k].z);
        r.tmax = 65536.0f;
    }
    scene.closestHitBatch(rays, TraceSet::Opaque, hits);
    seen.clear();
    for (size_t k = 0; k < hits.size(); ++k) {
        if (!hits[k].hit) continue;
        glm::vec3 at = rays[k].origin + rays[k].dir * hits[k].t;
        int32_t i = patchAt(set, layout, bsp, geometry, hits[k].triangle, at);
        if (i < 0 || size_t(i) == j) continue;
        // Only a sender's front gives light.
        if (glm::dot(rays[k].dir, set.patches[size_t(i)].normal) >= 0) continue;
        seen.push_back(uint32_t(i));
    }
    std::sort(seen.begin(), seen.end());
    const float perRay = 1.0f / float(hemisphere.size());
    std::vector<uint32_t>& out = senders;
    std::vector<float>& w = weights;
    out.clear();
    w.clear();
    float rayTotal = 0, total = 0;
    for (size_t a = 0; a < seen.size();) {
        size_t b = a;
        while (b < seen.size() && seen[b] == seen[a]) ++b;
        const Patch& q = set.patches[seen[a]];
        float wt = float(b - a) * perRay;
        rayTotal += wt;
        // Near senders wholly in front of the receiver (and facing
        // it): the exact form factor of the sender's quad, for the
        // part of it its luxels cover.
        if (q.hasQuad && glm::length(q.origin - p.origin) < 2.0f * (p.size + q.size)) {
            bool front = true;
            for (const glm::vec3& corner : q.corners) front &= glm::dot(corner - origin, p.normal) > 0;
            front &= glm::dot(origin - q.origin, q.normal) > 0;
            if (front) {
                std::vector<glm::vec3> quad(q.corners, q.corners + 4);
                float quadArea = 0.5f * (glm::length(glm::cross(quad[1] - quad[0], quad[2] - quad[0])) +
                                         glm::length(glm::cross(quad[2] - quad[0], quad[3] - quad[0])));
                float exact = pointToPolygonFormFactor(origin, p.normal, quad);
                if (exact > 0 && quadArea > 0) wt = exact * std::min(1.0f, q.area / quadArea);
            }
        }
        out.push_back(seen[a]);
        w.push_back(wt);
        total += wt;
        a = b;
    }
    // The exact factors set the near senders' shares; the total stays
    // what the rays saw, so no light is made or lost.
    if (total > 0 && total != rayTotal)
        for (float& x : w) x *= rayTotal / total;
}

Transfers computeTransfers(const PatchSet& set, const LightmapLayout& layout, const Bsp& bsp, const TraceScene& scene,
                           int raysPerPatch, ThreadPool& pool, Log& log) {
    auto start = std::chrono::steady_clock::now();
    const size_t n = set.patches.size();
    const std::vector<glm::vec3> local = cosineHemisphere(std::max(16, raysPerPatch));
    std::vector<std::vector<uint32_t>> senders(n);
    std::vector<std::vector<float>> weights(n);
    Progress progress(log, "radiosity transfers", n);
    pool.parallelFor(n, 16, [&](size_t begin, size_t end, unsigned) {
        for (size_t j = begin; j < end; ++j)
            receiverTransfers(set, layout, bsp, scene, local, j, senders[j], weights[j]);
        progress.advance(end - begin);
    });
    Transfers t;
    t.first.assign(n + 1, 0);
    for (size_t j = 0; j < n; ++j) t.first[j + 1] = t.first[j] + senders[j].size();
    t.sender.reserve(t.first[n]);
    t.weight.reserve(t.first[n]);
    for (size_t j = 0; j < n; ++j) {
        t.sender.insert(t.sender.end(), senders[j].begin(), senders[j].end());
        t.weight.insert(t.weight.end(), weights[j].begin(), weights[j].end());
        std::vector<uint32_t>().swap(senders[j]);
        std::vector<float>().swap(weights[j]);
    }
    t.rays = uint64_t(n) * local.size();
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return t;
}

}  // namespace q3
