#include "debug_colours.h"

#include <algorithm>
#include <array>

namespace q3 {

const glm::vec3& debugColour(size_t index) {
    static const std::array<glm::vec3, 12> colours = {
        glm::vec3(255, 0, 0),     glm::vec3(192, 128, 128), glm::vec3(255, 255, 0), glm::vec3(192, 192, 128),
        glm::vec3(0, 255, 255),   glm::vec3(128, 192, 192), glm::vec3(0, 0, 255),   glm::vec3(128, 128, 192),
        glm::vec3(255, 0, 255),   glm::vec3(192, 128, 192), glm::vec3(0, 255, 0),   glm::vec3(128, 192, 128)};
    return colours[index % colours.size()];
}

namespace {

glm::vec3 originColour(const glm::vec3& mins, const glm::vec3& maxs, const glm::vec3& p) {
    return mins + (maxs - mins) / 255.0f * (p - mins);
}

}  // namespace

glm::vec3 debugFillColour(DebugFill fill, const RawLightmap& raw, size_t rawIndex, size_t i) {
    const SurfaceSample& s = raw.samples[i];
    switch (fill) {
    case DebugFill::Surfaces: return debugColour(rawIndex);
    case DebugFill::Axis: {
        glm::vec3 axis(0);
        if (!raw.patch) axis[raw.axis] = 1;
        return (axis + 1.0f) * 127.5f;
    }
    case DebugFill::Cluster: return debugColour(size_t(std::max(0, s.cluster)));
    case DebugFill::Origin: return originColour(raw.mins, raw.maxs, s.origin);
    case DebugFill::NormalMap: return (s.normal + 1.0f) * 127.5f;
    case DebugFill::None: break;
    }
    return glm::vec3(0);
}

std::optional<glm::vec3> debugVertexColour(DebugFill fill, size_t surface, const glm::vec3& position,
                                           const glm::vec3& normal, const glm::vec3& mins, const glm::vec3& maxs) {
    switch (fill) {
    case DebugFill::Surfaces: return debugColour(surface);
    case DebugFill::Origin: return originColour(mins, maxs, position);
    case DebugFill::NormalMap: return (normal + 1.0f) * 127.5f;
    default: return std::nullopt;
    }
}

}  // namespace q3
