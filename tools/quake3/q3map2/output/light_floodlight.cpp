#include "light_floodlight.h"

#include "image/srgb.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "common/strings.h"
#include "directions.h"
#include "sample_cone.h"
#include "tangent_frames.h"

namespace q3 {

std::optional<Floodlight> floodlightSettings(const WorldSettings& world, bool option, bool srgbColors,
                                             bool lowQuality) {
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
    // q3map2's low-quality floodlight traces nothing and adds nothing.
    if (!enabled || lowQuality) return std::nullopt;
    if (srgbColors) f.color = srgbToLinear(f.color);
    float m = std::max({f.color.x, f.color.y, f.color.z});
    if (m > 0) f.color /= m;
    return f;
}

namespace {

constexpr int kMaxSteps = 16;      // hits walked along one ray
constexpr float kBehind = 0.25f;   // how far past a hit the solid test looks

// One ray's share as q3map2's trace gives it: the first entry into solid
// along the whole ray wins over any surface met before it.
float openness(const TraceScene& scene, Ray ray, const Floodlight& f, const SolidTest& solidAt) {
    float firstOpaque = -1, firstSpecial = -1;
    const TraceGeometry& g = scene.geometry();
    for (int step = 0; step < kMaxSteps; ++step) {
        const Hit h = scene.closestHitAll(ray);
        if (!h.hit) break;
        if (solidAt && solidAt(ray.origin + ray.dir * (h.t + kBehind))) return std::min(1.0f, h.t / f.distance);
        const bool opaque = g.materials[g.triangles[h.triangle].material].kind == TraceMaterialKind::Opaque;
        if (opaque && firstOpaque < 0) firstOpaque = h.t;
        if (!opaque && firstSpecial < 0) firstSpecial = h.t;
        if (!solidAt) break;
        ray.tmin = h.t + kBehind;
        if (ray.tmin >= ray.tmax) break;
    }
    if (firstOpaque < 0 || (firstSpecial >= 0 && firstSpecial < firstOpaque)) return 1.0f;
    return std::min(1.0f, firstOpaque / f.distance);
}

}  // namespace

std::vector<glm::vec3> floodlightForSamples(const std::vector<SurfaceSample>& samples, const TraceScene& scene,
                                            const Floodlight& f, const SolidTest& solidAt) {
    static const std::vector<glm::vec3> dirs = coneDirections(16, 4, 88.0f);
    std::vector<glm::vec3> out(samples.size(), glm::vec3(0));
    std::vector<glm::vec3> world(dirs.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        const SurfaceSample& s = samples[i];
        if (s.cluster < 0) continue;
        glm::vec3 rt, up;
        tangentFrame(s.normal, rt, up);
        float gather = 0;
        for (const glm::vec3& d : dirs) {
            Ray r;
            r.origin = s.origin;
            r.dir = glm::normalize(rt * d.x + up * d.y + s.normal * d.z);
            r.tmax = f.distance;
            gather += openness(scene, r, f, solidAt);
        }
        out[i] = f.color * (f.intensity * std::min(1.0f, gather / float(dirs.size())));
    }
    return out;
}

}  // namespace q3
