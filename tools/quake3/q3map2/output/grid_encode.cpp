#include "grid_encode.h"

#include <algorithm>
#include <cmath>

namespace q3 {

void normalToLatLong(const glm::vec3& n, uint8_t out[2]) {
    if (n.x == 0 && n.y == 0) {
        out[0] = n.z > 0 ? 0 : 128;
        out[1] = 0;
        return;
    }
    const float toByte = 255.0f / 360.0f, toDeg = 180.0f / 3.14159265358979323846f;
    int a = int(std::atan2(n.y, n.x) * toDeg * toByte);
    int b = int(std::acos(std::clamp(n.z, -1.0f, 1.0f)) * toDeg * toByte);
    out[0] = uint8_t(b & 0xff);
    out[1] = uint8_t(a & 0xff);
}

std::vector<uint8_t> encodeGrid(const std::vector<GridSample>& samples, float gridScale, float gridAmbientScale,
                                const ColorConversion& cc) {
    std::vector<uint8_t> out(samples.size() * 8, 0);
    for (size_t i = 0; i < samples.size(); ++i) {
        const GridSample& g = samples[i];
        if (!g.valid) continue;
        uint8_t* o = &out[i * 8];
        auto a = colorToBytes(g.ambient, gridScale * gridAmbientScale, cc);
        auto d = colorToBytes(g.directed, gridScale, cc);
        // The engine treats an all-zero cell as solid; a lit cell is never that.
        if (a[0] + a[1] + a[2] == 0) a = {1, 1, 1};
        o[0] = a[0];
        o[1] = a[1];
        o[2] = a[2];
        o[3] = d[0];
        o[4] = d[1];
        o[5] = d[2];
        normalToLatLong(g.dir, o + 6);
    }
    return out;
}

}  // namespace q3
