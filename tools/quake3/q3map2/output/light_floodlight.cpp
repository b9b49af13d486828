#include "light_floodlight.h"

#include "image/srgb.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "common/strings.h"
#include "directions.h"
#include "sample_cone.h"

namespace q3 {

std::optional<Floodlight> floodlightSettings(const WorldSettings& world, bool option, bool srgbColors) {
    Floodlight f;
    bool enabled = option;
    if (world.floodlight) {
        double n[5] = {0, 0, 0, 0, 0};
        for (size_t i = 0; i < world.floodlight->size() && i < 5; ++i) n[i] = (*world.floodlight)[i];
        if (n[0] > 0 || n[1] > 0 || n[2] > 0) f.color = {float(n[0]), float(n[1]), float(n[2])};
        f.distance = n[3] >= 1 ? float(n[3]) : 1024.0f;
        f.intensity = n[4] >= 1 ? float(n[4]) : 128.0f;
        enabled = true;
    }
    if (!enabled) return std::nullopt;
    if (srgbColors) f.color = srgbToLinear(f.color);
    float m = std::max({f.color.x, f.color.y, f.color.z});
    if (m > 0) f.color /= m;
    return f;
}

std::vector<glm::vec3> floodlightForSamples(const std::vector<SurfaceSample>& samples, const TraceScene& scene,
                                            const Floodlight& f) {
    static const std::vector<glm::vec3> dirs = coneDirections(16, 4, 88.0f);
    std::vector<glm::vec3> out(samples.size(), glm::vec3(0));
    SampleCone cone;
    for (size_t i = 0; i < samples.size(); ++i) {
        const SurfaceSample& s = samples[i];
        if (s.cluster < 0) continue;
        float gather = 0;
        for (const Hit& h : cone.trace(scene, s, dirs, false, f.distance))
            gather += h.hit ? std::min(1.0f, h.t / f.distance) : 1.0f;
        out[i] = f.color * (f.intensity * std::min(1.0f, gather / float(dirs.size())));
    }
    return out;
}

}  // namespace q3
