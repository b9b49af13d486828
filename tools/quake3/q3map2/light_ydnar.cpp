#include "light_ydnar.h"

#include "form_factor.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

namespace q3 {

namespace {

float gray(const glm::vec3& c) { return c.x * 0.299f + c.y * 0.587f + c.z * 0.114f; }

float distanceToBox(const glm::vec3& p, const glm::vec3& mins, const glm::vec3& maxs) {
    glm::vec3 d = glm::max(glm::max(mins - p, p - maxs), glm::vec3(0));
    return glm::length(d);
}

}  // namespace

void tangentFrame(const glm::vec3& n, glm::vec3& right, glm::vec3& up) {
    right = std::fabs(n.z) > 0.999f ? glm::vec3(n.z > 0 ? 1 : -1, 0, 0) : glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
    up = glm::normalize(glm::cross(right, n));
}

Illuminator::Illuminator(const TraceScene& scene, const BspTree& tree, const std::vector<Light>& lights,
                         const LightOptions& opt)
    : scene_(scene), tree_(tree), lights_(lights), opt_(opt) {}

std::vector<uint32_t> Illuminator::candidates(const glm::vec3& mins, const glm::vec3& maxs,
                                              const std::vector<int>& clusters) const {
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < lights_.size(); ++i) {
        const Light& l = lights_[i];
        if (!l.surfaces) continue;
        if (l.type != LightType::Sun) {
            if (distanceToBox(l.origin, mins, maxs) >= l.envelope) continue;
            bool visible = false;
            for (int c : clusters)
                if (tree_.clusterVisible(c, l.cluster)) {
                    visible = true;
                    break;
                }
            if (!visible) continue;
            if (l.type == LightType::Area && !l.twoSided) {
                // Entirely behind the emitter's plane?
                glm::vec3 far(l.normal.x > 0 ? maxs.x : mins.x, l.normal.y > 0 ? maxs.y : mins.y,
                              l.normal.z > 0 ? maxs.z : mins.z);
                if (glm::dot(far, l.normal) - l.planeDist < -1) continue;
            }
        }
        out.push_back(i);
    }
    return out;
}

bool Illuminator::areaReach(const Light& l, const SurfaceSample& s, const SampleFlags& f, glm::vec3& pushed,
                            glm::vec3& dir) const {
    // Cheapest rejections first: behind the emitter's plane, behind the
    // sample, not in its PVS, beyond the envelope (squared distances).
    float d = glm::dot(s.origin, l.normal) - l.planeDist;
    if (d < 3.0f) {
        if (!l.twoSided && d < -1.0f) return false;
        if (d > -3.0f && glm::dot(s.normal, l.normal) > 0.9f) return false;  // coplanar with the emitter
    }
    glm::vec3 toLight = l.origin - s.origin;
    if (!f.twoSided && glm::dot(toLight, s.normal) < 0) return false;
    if (!tree_.clusterVisible(s.cluster, l.cluster)) return false;
    float dist2 = glm::dot(toLight, toLight);
    if (dist2 <= 0 || dist2 >= l.envelope * l.envelope) return false;
    pushed = (d > -8.0f && d < 8.0f) ? s.origin + l.normal * (8.0f - d) : s.origin;
    if (l.fast && l.area > 0) {
        // The form factor never exceeds area / (pi d^2) for the nearest
        // possible distance d, so this skips only contributions that the
        // fast cut-off would drop anyway.
        glm::vec3 fromPushed = l.origin - pushed;
        float dmin = std::sqrt(glm::dot(fromPushed, fromPushed)) - l.radius;
        if (dmin > 1.0f && l.add * l.area / (3.14159265f * dmin * dmin) <= l.falloffTolerance) return false;
    }
    dir = toLight / std::sqrt(dist2);
    return true;
}

bool Illuminator::areaFinish(const Light& l, const SurfaceSample& s, const SampleFlags& f, float factor,
                             const glm::vec3& dir, glm::vec3& color, glm::vec3& dirOut, Ray& ray) const {
    glm::vec3 target = l.origin;
    if (factor <= 0) {
        if ((f.twoSided || l.twoSided) && factor < 0) {
            factor = -factor;
            target = l.origin - l.normal * 2.0f;
        } else {
            return false;
        }
    }
    return finishContribution(l, s, factor * l.add, dir, target, color, dirOut, ray);
}

bool Illuminator::finishContribution(const Light& l, const SurfaceSample& s, float add, const glm::vec3& dir,
                                     const glm::vec3& target, glm::vec3& color, glm::vec3& dirOut, Ray& ray) const {
    if (add <= 0 || (l.fast && add <= l.falloffTolerance)) return false;
    color = l.color * add;
    dirOut = dir * (add * gray(l.color));
    glm::vec3 seg = target - s.origin;
    float len = glm::length(seg);
    ray.origin = s.origin;
    ray.dir = len > 0 ? seg / len : dir;
    ray.tmin = 0;
    ray.tmax = len;
    return true;
}

bool Illuminator::contribution(const Light& l, const SurfaceSample& s, const SampleFlags& f, glm::vec3& color,
                               glm::vec3& dirOut, Ray& ray) const {
    float add = 0;
    glm::vec3 toLight;
    float dist;
    bool twoSided = f.twoSided || l.twoSided;
    if (l.type == LightType::Sun) {
        float angle = l.attenAngle ? glm::dot(s.normal, l.normal) : 1.0f;
        if (f.twoSided && angle < 0) angle = -angle;
        add = l.photons * angle;
        if (add <= 0) return false;
        color = l.color * add;
        dirOut = l.normal * (add * gray(l.color));
        ray.origin = s.origin;
        ray.dir = l.normal;
        ray.tmin = 0;
        ray.tmax = kWorldEnvelope;
        return true;
    }
    if (!f.twoSided && glm::dot(l.origin - s.origin, s.normal) < 0) return false;
    if (!tree_.clusterVisible(s.cluster, l.cluster)) return false;
    toLight = l.origin - s.origin;
    dist = glm::length(toLight);
    if (dist >= l.envelope || dist <= 0) return false;
    glm::vec3 dir = toLight / dist;
    glm::vec3 target = l.origin;

    if (l.type == LightType::Area) {
        if (!opt_.faster) {
            glm::vec3 pushed, adir;
            if (!areaReach(l, s, f, pushed, adir)) return false;
            return areaFinish(l, s, f, pointToPolygonFormFactor(pushed, s.normal, l.winding), adir, color, dirOut, ray);
        }
        float d = glm::dot(s.origin, l.normal) - l.planeDist;
        if (d < 3.0f) {
            if (!l.twoSided && d < -1.0f) return false;
            if (d > -3.0f && glm::dot(s.normal, l.normal) > 0.9f) return false;  // coplanar with the emitter
        }
        float angle = glm::dot(s.normal, dir);
        if (f.twoSided && angle < 0) angle = -angle;
        angle *= -glm::dot(l.normal, dir);
        if (angle < 0 && twoSided) angle = -angle;
        float dd = std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
        add = l.photons / (dd * dd) * angle;
    } else {
        float angle = 1.0f;
        if (l.attenAngle) {
            angle = glm::dot(s.normal, dir);
            if (f.twoSided && angle < 0) angle = -angle;
        }
        if (l.angleScale != 0) angle = std::min(1.0f, angle / l.angleScale);
        if (l.attenLinear) {
            float dd = std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
            add = std::max(0.0f, angle * l.photons * kLinearScale - dd * l.fade);
            if (l.fadeEnd > 0) add *= fadeFactor(dist, l.fadeStart, l.fadeEnd);
        } else if (l.sourceFalloff) {
            add = std::max(0.0f, l.photons * distanceFalloff(l, dist) * angle);
        } else {
            // Kept in q3map2's operation order so maps without Source keys
            // come out bit for bit as before they existed.
            float dd = std::max(16.0f, std::sqrt(dist * dist + l.extraDist * l.extraDist));
            add = std::max(0.0f, l.photons / (dd * dd) * angle);
            if (l.fadeEnd > 0) add *= fadeFactor(dist, l.fadeStart, l.fadeEnd);
        }
        if (l.type == LightType::Spot) {
            if (l.sourceCone) {
                add *= sourceConeFactor(l, glm::dot(-dir, l.normal));
            } else {
                float distByNormal = glm::dot(s.origin - l.origin, l.normal);
                if (distByNormal < 0) return false;
                glm::vec3 pointAtDist = l.origin + l.normal * distByNormal;
                float radiusAtDist = l.radiusByDist * distByNormal;
                float sampleRadius = glm::length(s.origin - pointAtDist);
                if (sampleRadius >= radiusAtDist) return false;
                if (sampleRadius > radiusAtDist - 32.0f) add = std::max(0.0f, add * (radiusAtDist - sampleRadius) / 32.0f);
            }
        }
    }
    return finishContribution(l, s, add, dir, target, color, dirOut, ray);
}

SampleBlocks::SampleBlocks(std::span<const SurfaceSample> samples) {
    size_t count = (samples.size() + kSize - 1) / kSize;
    mins.assign(count, glm::vec3(1e30f));
    maxs.assign(count, glm::vec3(-1e30f));
    for (size_t i = 0; i < samples.size(); ++i) {
        if (samples[i].cluster < 0) continue;
        mins[i / kSize] = glm::min(mins[i / kSize], samples[i].origin);
        maxs[i / kSize] = glm::max(maxs[i / kSize], samples[i].origin);
    }
}

void Illuminator::illuminate(std::span<const SurfaceSample> samples, const SampleFlags& flags,
                             const std::vector<uint32_t>& lights, std::span<SampleLight> out,
                             const SampleBlocks* blocks, std::vector<uint32_t>* touched,
                             IlluminateScratch* scratch) const {
    std::optional<IlluminateScratch> ownScratch;
    if (!scratch) scratch = &ownScratch.emplace();
    auto& [idx, rays, colors, dirs, occ, trans, cand, points, normals, toLight, factors] = *scratch;
    bool trace = !opt_.notrace && flags.receiveShadows;
    uint64_t traced = 0;
    std::optional<SampleBlocks> ownBlocks;
    if (!blocks) blocks = &ownBlocks.emplace(samples);
    constexpr uint32_t kBlock = SampleBlocks::kSize;
    const std::vector<glm::vec3>& blockMins = blocks->mins;
    const std::vector<glm::vec3>& blockMaxs = blocks->maxs;
    auto blockMayReach = [&](const Light& l, size_t b) {
        const glm::vec3 &mn = blockMins[b], &mx = blockMaxs[b];
        if (mn.x > mx.x) return false;  // no lit sample in the run
        if (l.type == LightType::Sun) return true;
        if (l.envelope < kWorldEnvelope) {
            glm::vec3 nearest = glm::clamp(l.origin, mn, mx);
            glm::vec3 d = l.origin - nearest;
            if (glm::dot(d, d) >= l.envelope * l.envelope) return false;
        }
        if (l.type == LightType::Area && !l.twoSided) {
            glm::vec3 far(l.normal.x > 0 ? mx.x : mn.x, l.normal.y > 0 ? mx.y : mn.y, l.normal.z > 0 ? mx.z : mn.z);
            if (glm::dot(far, l.normal) - l.planeDist < -1.0f) return false;
        }
        if (l.type == LightType::Area && l.fast && l.area > 0 && !opt_.faster) {
            // areaReach's form-factor bound for the whole run: a sample's
            // pushed point lies within 16 units of the sample, so no sample
            // of the run is nearer the emitter than this.
            glm::vec3 d = l.origin - glm::clamp(l.origin, mn, mx);
            float dmin = std::sqrt(glm::dot(d, d)) - 16.0f - l.radius;
            if (dmin > 1.0f && l.add * l.area / (3.14159265f * dmin * dmin) <= l.falloffTolerance) return false;
        }
        return true;
    };
    for (uint32_t li : lights) {
        const Light& l = lights_[li];
        idx.clear();
        rays.clear();
        colors.clear();
        dirs.clear();
        if (l.type == LightType::Area && !opt_.faster) {
            // Form factors in batches: reach, then all factors, then finish.
            cand.clear();
            points.clear();
            normals.clear();
            toLight.clear();
            for (uint32_t i = 0; i < samples.size(); ++i) {
                if (i % kBlock == 0 && !blockMayReach(l, i / kBlock)) {
                    i += kBlock - 1;
                    continue;
                }
                const SurfaceSample& s = samples[i];
                glm::vec3 pushed, dir;
                if (s.cluster < 0 || !areaReach(l, s, flags, pushed, dir)) continue;
                cand.push_back(i);
                points.push_back(pushed);
                normals.push_back(s.normal);
                toLight.push_back(dir);
            }
            factors.resize(cand.size());
            pointToPolygonFormFactors(points, normals, l.winding, factors);
            for (size_t k = 0; k < cand.size(); ++k) {
                glm::vec3 c, d;
                Ray r;
                if (!areaFinish(l, samples[cand[k]], flags, factors[k], toLight[k], c, d, r)) continue;
                idx.push_back(cand[k]);
                rays.push_back(r);
                colors.push_back(c);
                dirs.push_back(d);
            }
        } else {
            for (uint32_t i = 0; i < samples.size(); ++i) {
                if (i % kBlock == 0 && !blockMayReach(l, i / kBlock)) {
                    i += kBlock - 1;
                    continue;
                }
                const SurfaceSample& s = samples[i];
                if (s.cluster < 0) continue;
                glm::vec3 c, d;
                Ray r;
                if (!contribution(l, s, flags, c, d, r)) continue;
                idx.push_back(i);
                rays.push_back(r);
                colors.push_back(c);
                dirs.push_back(d);
            }
        }
        if (idx.empty()) continue;
        bool isSun = l.type == LightType::Sun;
        if (!trace || (isSun && flags.forceSunlight)) {
            for (size_t k = 0; k < idx.size(); ++k) {
                out[idx[k]].color += colors[k];
                out[idx[k]].dir += dirs[k];
                if (touched) touched->push_back(idx[k]);
            }
            continue;
        }
        traced += idx.size();
        if (!isSun && !scene_.hasSpecial()) {
            occ.resize(rays.size());
            scene_.occludedBatch(rays, occ);
            for (size_t k = 0; k < idx.size(); ++k)
                if (!occ[k]) {
                    out[idx[k]].color += colors[k];
                    out[idx[k]].dir += dirs[k];
                    if (touched) touched->push_back(idx[k]);
                }
            continue;
        }
        trans.resize(rays.size());
        if (isSun) scene_.toSkyBatch(rays, l.skyShader, trans);
        else scene_.transmissionBatch(rays, trans);
        for (size_t k = 0; k < idx.size(); ++k) {
            if (trans[k].blocked()) continue;
            out[idx[k]].color += colors[k] * trans[k].color;
            out[idx[k]].dir += dirs[k];
            if (touched) touched->push_back(idx[k]);
        }
    }
    rays_.fetch_add(traced, std::memory_order_relaxed);
}

std::vector<std::vector<uint32_t>> Illuminator::gridLightsByCluster(int clusterCount) const {
    std::vector<std::vector<uint32_t>> out(size_t(std::max(1, clusterCount)));
    for (size_t c = 0; c < out.size(); ++c)
        for (uint32_t i = 0; i < lights_.size(); ++i) {
            const Light& l = lights_[i];
            if (!l.grid) continue;
            if (l.type == LightType::Sun || tree_.clusterVisible(int(c), l.cluster)) out[c].push_back(i);
        }
    return out;
}

}  // namespace q3
