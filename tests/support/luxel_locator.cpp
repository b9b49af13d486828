#include "luxel_locator.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace q3 {

uint64_t LuxelLocator::key(int x, int y, int z) const {
    auto u = [](int v) { return uint64_t(uint32_t(v + (1 << 20))) & 0x1fffff; };
    return u(x) | u(y) << 21 | u(z) << 42;
}

LuxelLocator::LuxelLocator(const LightmapLayout& layout, float cellSize) : cell_(cellSize) {
    for (uint32_t r = 0; r < layout.raws.size(); ++r) {
        const RawLightmap& raw = layout.raws[r];
        for (uint32_t i = 0; i < raw.luxelCount(); ++i) {
            const SurfaceSample& s = raw.samples[i];
            if (raw.luxelTri[i] < 0 || s.cluster < 0) continue;
            glm::vec3 p = s.origin - s.normal * raw.sampleOffset;
            uint32_t e = uint32_t(entries_.size());
            entries_.push_back({p, s.normal, r, i});
            cells_[key(int(std::floor(p.x / cell_)), int(std::floor(p.y / cell_)), int(std::floor(p.z / cell_)))]
                .push_back(e);
        }
    }
}

std::optional<LuxelRef> LuxelLocator::find(const glm::vec3& point, const glm::vec3& normal, float maxDistance) const {
    std::optional<LuxelRef> best;
    const int cx = int(std::floor(point.x / cell_)), cy = int(std::floor(point.y / cell_)),
              cz = int(std::floor(point.z / cell_));
    const int reach = int(std::ceil(maxDistance / cell_));
    // Rings of cells outwards; a ring k cells out holds nothing nearer than
    // (k - 1) cells, so the search stops once the best is nearer than that.
    for (int ring = 0; ring <= reach; ++ring) {
        if (best && best->distance < float(ring - 1) * cell_) break;
        for (int dz = -ring; dz <= ring; ++dz)
            for (int dy = -ring; dy <= ring; ++dy)
                for (int dx = -ring; dx <= ring; ++dx) {
                    if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
                    auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
                    if (it == cells_.end()) continue;
                    for (uint32_t e : it->second) {
                        const Entry& en = entries_[e];
                        if (glm::dot(en.normal, normal) < 0.9f) continue;
                        float d = glm::length(en.point - point);
                        if (d > maxDistance) continue;
                        bool better = !best || d < best->distance ||
                                      (d == best->distance &&
                                       (en.raw < best->raw || (en.raw == best->raw && en.luxel < best->luxel)));
                        if (better) best = LuxelRef{en.raw, en.luxel, d};
                    }
                }
    }
    return best;
}

}  // namespace q3
