#include "color_convert.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "image/srgb.h"

namespace q3 {

namespace {

float maxComponent(const glm::vec3& v) { return std::max({v.x, v.y, v.z}); }

}  // namespace

ColorConversion ColorConversion::fromOptions(const LightOptions& o) {
    ColorConversion c;
    c.gamma = o.gamma > 0 ? o.gamma : 1;
    c.compensate = o.compensate > 0 ? o.compensate : 1;
    c.exposure = std::max(0.0f, o.exposure);
    c.saturation = o.saturation;
    // -contrast takes -255..255; 0 leaves values unchanged.
    float k = std::clamp(o.contrast, -254.0f, 254.0f);
    c.contrast = (259.0f * (k + 255.0f)) / (255.0f * (259.0f - k));
    c.srgb = o.srgbLight;
    return c;
}

glm::vec3 convertColor(const glm::vec3& color, float scale, const ColorConversion& cc) {
    // q3map2's order: brightness scale, contrast, negatives to 0, gamma,
    // exposure, saturation, compensate, the colour-keeping clamp, sRGB.
    if (scale <= 0) scale = 1;
    glm::vec3 s = color * scale;
    if (cc.contrast != 1)
        for (int i = 0; i < 3; ++i) s[i] = cc.contrast * (s[i] - 128) + 128;
    float invGamma = 1.0f / cc.gamma;
    // pow(v, 1) is v exactly, so gamma 1 skips the call and keeps the bytes.
    if (invGamma == 1.0f)
        for (int i = 0; i < 3; ++i) s[i] = s[i] < 0 ? 0 : (s[i] / 255.0f) * 255.0f;
    else
        for (int i = 0; i < 3; ++i) s[i] = s[i] < 0 ? 0 : std::pow(s[i] / 255.0f, invGamma) * 255.0f;
    if (cc.exposure != 0) {
        float m = maxComponent(s);
        if (m > 0) s *= (1 - std::exp(-m / cc.exposure)) * 255.0f / m;
    }
    if (cc.saturation != 1) {
        // Luminance weights for linear RGB.
        const glm::vec3 w(0.3086f, 0.6094f, 0.0820f);
        float gray = s.x * w.x + s.y * w.y + s.z * w.z;
        s = glm::max(glm::vec3(gray) * (1 - cc.saturation) + s * cc.saturation, glm::vec3(0));
    }
    s *= 1.0f / cc.compensate;
    float m = maxComponent(s);
    if (m > cc.maxLight) s *= cc.maxLight / m;
    if (cc.srgb)
        for (int i = 0; i < 3; ++i) s[i] = std::floor(linearToSrgb(std::clamp(s[i] / 255.0f, 0.0f, 1.0f)) * 255.0f + 0.5f);
    return s;
}

std::array<uint8_t, 3> colorToBytes(const glm::vec3& color, float scale, const ColorConversion& cc) {
    glm::vec3 s = convertColor(color, scale, cc);
    std::array<uint8_t, 3> b{};
    for (int i = 0; i < 3; ++i) b[size_t(i)] = uint8_t(std::clamp(s[i], 0.0f, 255.0f));
    return b;
}

}  // namespace q3
