// Fast, deterministic replacements for libm calls in hot loops. Pure float
// arithmetic: the same inputs give the same bits on every thread.
#pragma once

#include <cmath>

namespace q3 {

// atan2(y, x) for y >= 0 (e.g. a sine that is a vector length), relative
// error below 2e-7 over the whole range: an odd polynomial in
// t = min(y,|x|)/max(y,|x|) (least-squares fit of atan(t)/t in t^2 on
// [0, 1], degree 7), then the octant is restored.
// atan(t) / t for u = t^2, t in [0, 1]. Estrin's scheme: the pairs and
// powers are independent, so the chain is three multiply-adds deep instead
// of Horner's eight.
inline float atanUnitPolynomial(float u) {
    float u2 = u * u, u4 = u2 * u2;
    float p01 = 0.9999998977538572f - 0.3333195972432487f * u;
    float p23 = 0.19969235394801396f - 0.1401658504209499f * u;
    float p45 = 0.09906096896083233f - 0.05936710078938691f * u;
    float p67 = 0.024166189522326874f - 0.004668773307658887f * u;
    return (p01 + p23 * u2) + (p45 + p67 * u2) * u4;
}

inline float atan2NonNegativeY(float y, float x) {
    float ax = std::fabs(x);
    bool steep = y > ax;
    float num = steep ? ax : y, den = steep ? y : ax;
    if (den == 0.0f) return x < 0.0f ? 3.14159265358979f : 0.0f;
    float t = num / den;
    float a = atanUnitPolynomial(t * t) * t;
    if (steep) a = 1.57079632679490f - a;
    if (x < 0.0f) a = 3.14159265358979f - a;
    return a;
}

}  // namespace q3
