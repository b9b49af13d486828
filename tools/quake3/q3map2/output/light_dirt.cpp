#include "light_dirt.h"

#include "common/hash_unit.h"

#include "luxel_neighbours.h"
#include "directions.h"
#include "sample_cone.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace q3 {

namespace {

constexpr int kAngleSteps = 16, kElevationSteps = 3;
constexpr float kConeDegrees = 88.0f;

float unit(uint64_t& state) {
    state = splitMix64(state);
    return float(state >> 40) / float(1ull << 24);
}

}  // namespace

std::vector<float> dirtForSamples(const std::vector<SurfaceSample>& samples, const TraceScene& scene,
                                  const DirtSettings& opt, uint64_t seed) {
    static const std::vector<glm::vec3> ordered = coneDirections(kAngleSteps, kElevationSteps, kConeDegrees);
    std::vector<float> out(samples.size(), 1.0f);
    const float depth = opt.depth > 0 ? opt.depth : 128.0f;
    const float coneRadians = kConeDegrees * 3.14159265358979323846f / 180.0f;
    SampleCone cone;
    std::vector<glm::vec3> randomDirs;
    for (size_t i = 0; i < samples.size(); ++i) {
        const SurfaceSample& s = samples[i];
        if (s.cluster < 0) continue;
        std::span<const glm::vec3> local = ordered;
        if (opt.mode == 1) {
            uint64_t state = splitMix64(seed ^ (uint64_t(i) * 0x100000001b3ull));
            randomDirs.resize(ordered.size());
            for (glm::vec3& t : randomDirs) {
                float a = unit(state) * 6.28318530718f, e = unit(state) * coneRadians;
                t = {std::sin(e) * std::cos(a), std::sin(e) * std::sin(a), std::cos(e)};
            }
            local = randomDirs;
        }
        std::span<const Hit> hits = cone.trace(scene, s, local, true, depth);
        float gather = 0;
        for (const Hit& h : hits)
            if (h.hit) gather += 1.0f - h.t / depth;
        float dirt = gather / float(hits.size());
        dirt = std::pow(std::max(0.0f, dirt), opt.gain > 0 ? opt.gain : 1.0f) * opt.scale;
        out[i] = 1.0f - std::clamp(dirt, 0.0f, 1.0f);
    }
    return out;
}

void filterDirt(std::vector<float>& dirt, int width, int height, const std::vector<SurfaceSample>& samples) {
    // In place and in raster order, as q3map2 does: a luxel averages itself
    // with its mapped neighbours that are not fully occluded (factor above
    // 0), earlier ones already filtered.
    for (size_t i = 0; i < dirt.size(); ++i) {
        if (samples[i].cluster < 0) continue;
        float sum = dirt[i];
        int n = 1;
        forEachNeighbour(width, height, i, [&](size_t j, int, int) {
            if (j == i || samples[j].cluster < 0 || dirt[j] <= 0.0f) return;
            sum += dirt[j];
            ++n;
        });
        dirt[i] = sum / float(n);
    }
}

}  // namespace q3
