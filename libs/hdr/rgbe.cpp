#include "hdr/rgbe.h"

#include <algorithm>
#include <cmath>

namespace q3 {

std::array<uint8_t, 4> encodeRgbe(float r, float g, float b) {
    r = std::max(0.0f, std::isfinite(r) ? r : 0.0f);
    g = std::max(0.0f, std::isfinite(g) ? g : 0.0f);
    b = std::max(0.0f, std::isfinite(b) ? b : 0.0f);
    float m = std::max({r, g, b});
    if (m <= 0) return {0, 0, 0, 0};
    int e = int(std::floor(std::log2(m))) - 7;
    // log2 rounding can land one off near powers of two: fix so that the
    // largest mantissa is in 128..255.
    if (std::ldexp(m, -e) >= 256.0f) ++e;
    if (std::ldexp(m, -e) < 128.0f) --e;
    e = std::clamp(e, -128, 127);
    auto mant = [&](float v) { return uint8_t(std::clamp(std::floor(std::ldexp(v, -e)), 0.0f, 255.0f)); };
    return {mant(r), mant(g), mant(b), uint8_t(int8_t(e))};
}

std::array<float, 3> decodeRgbe(const std::array<uint8_t, 4>& v) {
    int e = int(int8_t(v[3]));
    return {std::ldexp(float(v[0]), e), std::ldexp(float(v[1]), e), std::ldexp(float(v[2]), e)};
}

}  // namespace q3
