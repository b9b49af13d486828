// The 3x3 neighbourhood of a luxel in a raw lightmap, and ray cones about
// a sample normal: shared by filtering, filling, dirt and floodlight.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

// Calls fn(j, dx, dy) for each luxel j of the 3x3 block around luxel i
// (i itself included) that lies inside the width x height lightmap.
template <typename Fn>
void forEachNeighbour(int width, int height, size_t i, Fn&& fn) {
    int x = int(i % size_t(width)), y = int(i / size_t(width));
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
            fn(size_t(yy) * size_t(width) + size_t(xx), dx, dy);
        }
}

// Tangent-space directions of a cone about +z: `azimuths` x `elevations`,
// elevations centred in equal steps up to `coneDegrees` from the axis.
inline std::vector<glm::vec3> coneDirections(int azimuths, int elevations, float coneDegrees) {
    std::vector<glm::vec3> v;
    const float pi = 3.14159265358979323846f;
    float angleStep = 2 * pi / float(azimuths), elevationStep = coneDegrees * pi / 180.0f / float(elevations);
    for (int i = 0; i < azimuths; ++i)
        for (int j = 0; j < elevations; ++j) {
            float a = float(i) * angleStep, e = elevationStep * (0.5f + float(j));
            v.push_back({std::sin(e) * std::cos(a), std::sin(e) * std::sin(a), std::cos(e)});
        }
    return v;
}

}  // namespace q3
