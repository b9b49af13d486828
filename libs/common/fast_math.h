// Fast, deterministic replacements for libm calls in hot loops. Pure float
// arithmetic: the same inputs give the same bits on every thread.
#pragma once

#include <cmath>

namespace q3 {

// atan(t) / t as a polynomial in u = t^2 for t in [0, 1]: a least-squares
// fit of degree 7 (relative error of atan below 2e-7), evaluated by Estrin's
// scheme (three multiply-adds deep instead of Horner's eight). The
// coefficients are shared with vectorised evaluations, which must repeat
// the same operation order to give the same bits.
inline constexpr float kAtanCoefficients[8] = {0.9999998977538572f,   -0.3333195972432487f,
                                               0.19969235394801396f,  -0.1401658504209499f,
                                               0.09906096896083233f,  -0.05936710078938691f,
                                               0.024166189522326874f, -0.004668773307658887f};

inline float atanUnitPolynomial(float u) {
    const float* c = kAtanCoefficients;
    float u2 = u * u, u4 = u2 * u2;
    return ((c[0] + c[1] * u) + (c[2] + c[3] * u) * u2) + ((c[4] + c[5] * u) + (c[6] + c[7] * u) * u2) * u4;
}

}  // namespace q3
