#include "raw_lightmap.h"

#include "illuminator.h"

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

}  // namespace

glm::vec2 RawLightmap::vertexLuxel(const Bsp& bsp, uint32_t surface, int vert) const {
    const BspSurface& s = bsp.surfaces[surface];
    if (patch) {
        int i = vert % s.patchWidth, j = vert / s.patchWidth;
        return {float(i) / float(s.patchWidth - 1) * float(width - 1), float(j) / float(s.patchHeight - 1) * float(height - 1)};
    }
    const Vec3f& p = bsp.drawVerts[size_t(s.firstVert + vert)].xyz;
    return pointLuxel(gv(p));
}

glm::vec2 RawLightmap::pointLuxel(const glm::vec3& p) const {
    return {float(double(p[sAxis]) / sampleSize - baseS), float(double(p[tAxis]) / sampleSize - baseT)};
}

std::vector<uint32_t> candidateLights(const RawLightmap& raw, const Illuminator& illum) {
    if (raw.clusters.empty() || raw.collisionOnly) return {};
    return illum.candidates(raw.mins - glm::vec3(1), raw.maxs + glm::vec3(1), raw.clusters);
}

}  // namespace q3
