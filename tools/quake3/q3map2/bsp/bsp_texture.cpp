#include "bsp_texture.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace q3 {

namespace {

// Face-normal directions and the texture s and t axes used for faces
// closest to each: floor, ceiling, then walls facing +x, -x, +y, -y.
struct BaseAxis {
    glm::dvec3 normal, s, t;
};
const BaseAxis kBaseAxes[6] = {
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}},
    {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}},  {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
};

int nonZeroAxis(const glm::dvec3& v) { return v.x != 0 ? 0 : v.y != 0 ? 1 : 2; }

}  // namespace

TextureVecs quakeTextureVecs(const glm::dvec3& normal, const MapBrushSide& side) {
    int best = 0;
    double bestDot = -2;
    for (int i = 0; i < 6; ++i) {
        double d = glm::dot(normal, kBaseAxes[i].normal);
        if (d > bestDot + 1e-9) {
            bestDot = d;
            best = i;
        }
    }
    glm::dvec3 axes[2] = {kBaseAxes[best].s, kBaseAxes[best].t};
    // Exact values for the right angles mappers use most.
    double a = side.rotate, sn, cs;
    if (a == 0) sn = 0, cs = 1;
    else if (a == 90) sn = 1, cs = 0;
    else if (a == 180) sn = 0, cs = -1;
    else if (a == 270) sn = -1, cs = 0;
    else sn = std::sin(a * M_PI / 180), cs = std::cos(a * M_PI / 180);
    int sv = nonZeroAxis(axes[0]), tv = nonZeroAxis(axes[1]);
    TextureVecs out;
    glm::dvec3* outAxes[2] = {&out.s, &out.t};
    for (int i = 0; i < 2; ++i) {
        glm::dvec3 r = axes[i];
        double ns = cs * r[sv] - sn * r[tv];
        double nt = sn * r[sv] + cs * r[tv];
        r[sv] = ns;
        r[tv] = nt;
        double scale = side.scale[i] != 0 ? side.scale[i] : 1;
        *outAxes[i] = r / scale;
    }
    out.sOffset = side.shift[0];
    out.tOffset = side.shift[1];
    return out;
}

void TextureVecs::st(const glm::dvec3& p, int width, int height, float out[2]) const {
    out[0] = float((glm::dot(p, s) + sOffset) / double(width > 0 ? width : 64));
    out[1] = float((glm::dot(p, t) + tOffset) / double(height > 0 ? height : 64));
}

}  // namespace q3
