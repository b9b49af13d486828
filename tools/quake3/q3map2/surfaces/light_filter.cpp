#include "light_filter.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace q3 {

int luxelFilterRadius(const RawLightmap& raw, const Light& l, bool filterAll) {
    float radius = l.filterRadius;
    if (raw.shader && raw.shader->lightmapFilterRadius) radius = std::max(radius, *raw.shader->lightmapFilterRadius);
    radius = std::max(0.0f, radius);
    int luxels = raw.sampleSize > 0 ? int(radius / float(raw.sampleSize)) : 0;
    if (luxels == 0 && (radius > 0 || filterAll)) luxels = 1;
    return luxels;
}

void filterLight(const RawLightmap& raw, int radius, std::span<SampleLight> light) {
    if (radius <= 0) return;
    const int w = raw.width, h = raw.height;
    auto mapped = [&](size_t i) { return raw.samples[i].cluster >= 0; };
    // The flat light, and on a bumped surface each basis value the same way.
    auto filterChannel = [&](auto get) {
        std::vector<glm::vec3> src(light.size());
        for (size_t i = 0; i < light.size(); ++i) src[i] = get(light[i]);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * size_t(w) + size_t(x);
                if (!mapped(i)) continue;
                glm::vec3 sum(0);
                float weights = 0;
                for (int sy = std::max(0, y - radius); sy <= std::min(h - 1, y + radius); ++sy)
                    for (int sx = std::max(0, x - radius); sx <= std::min(w - 1, x + radius); ++sx) {
                        const size_t j = size_t(sy) * size_t(w) + size_t(sx);
                        if (!mapped(j)) continue;
                        float k = (std::abs(sx - x) == radius ? 0.5f : 1.0f) * (std::abs(sy - y) == radius ? 0.5f : 1.0f);
                        sum += src[j] * k;
                        weights += k;
                    }
                get(light[i]) = sum / weights;
            }
    };
    filterChannel([](SampleLight& s) -> glm::vec3& { return s.color; });
    if (raw.flags.bumped)
        for (int b = 0; b < 3; ++b) filterChannel([b](SampleLight& s) -> glm::vec3& { return s.basis[b]; });
}

}  // namespace q3
