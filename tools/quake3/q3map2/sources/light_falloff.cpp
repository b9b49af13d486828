// Light falloff models beyond q3map2's: Source's constant/linear/quadratic
// attenuation, the fifty/zero-percent distance fit, hard falloff and an
// explicit smooth fade, plus Source spot cones. See docs/lights.md.
#include <algorithm>
#include <cmath>

#include "common/strings.h"
#include "light_sources.h"
#include "image/srgb.h"
#include "map_keys.h"

namespace q3 {

float fadeFactor(float d, float start, float end) {
    if (end <= start) return d < end ? 1.0f : 0.0f;
    if (d <= start) return 1.0f;
    if (d >= end) return 0.0f;
    float t = (d - start) / (end - start);
    return 1.0f - t * t * t * (t * (6 * t - 15) + 10);
}

float sourceFalloff(const Light& l, float d) {
    float dd = std::max(1.0f, d);
    float denom = l.constantAttn + l.linearAttn * dd + l.quadraticAttn * dd * dd;
    float f = denom > 0 ? 1.0f / denom : 0.0f;
    if (l.fadeEnd > 0) f *= fadeFactor(d, l.fadeStart, l.fadeEnd);
    return f;
}

float sourceConeFactor(const Light& l, float axisDot) {
    if (axisDot <= l.coneOuterCos) return 0.0f;
    float f = axisDot;
    if (axisDot < l.coneInnerCos && l.coneInnerCos > l.coneOuterCos) {
        float ramp = (axisDot - l.coneOuterCos) / (l.coneInnerCos - l.coneOuterCos);
        if (l.coneExponent != 0) f *= std::pow(std::clamp(ramp, 0.0f, 1.0f), l.coneExponent);
    }
    return f;
}

bool parseSourceFalloff(const Entity& e, Light& l, Log& log) {
    auto c = kConstantAttn.number(e), lin = kLinearAttn.number(e), q = kQuadraticAttn.number(e);
    auto d50 = kFiftyPercentDistance.number(e), d0 = kZeroPercentDistance.number(e);
    auto fs = kFalloffStart.number(e), fe = kFalloffEnd.number(e);
    if (fs || fe) {
        l.fadeStart = float(fs.value_or(0));
        l.fadeEnd = float(fe.value_or(0));
        if (l.fadeEnd <= l.fadeStart) {
            log.warning(format("light at (%s): _falloff_end must exceed _falloff_start; fade ignored",
                               e.value("origin").c_str()));
            l.fadeStart = l.fadeEnd = 0;
        }
    }
    bool any = c || lin || q || (d50 && *d50 > 0);
    if (!any) return false;
    l.sourceFalloff = true;
    if (d50 && *d50 > 0) {
        // Through (0, 1), (d50, 2) and, when given, (d0, 256).
        double a = *d50;
        l.constantAttn = 1;
        if (d0 && *d0 > a) {
            double b = *d0, det = a * b * (b - a);
            double L = (b * b - 255.0 * a * a) / det, Q = (255.0 * a - b) / det;
            if (L < 0 || Q < 0) {
                log.warning(format("light at (%s): _zero_percent_distance %g is too close to _fifty_percent_distance %g "
                                   "for a falling curve; using a quadratic through the fifty percent point",
                                   e.value("origin").c_str(), b, a));
                L = 0;
                Q = 1.0 / (a * a);
            }
            l.linearAttn = float(L);
            l.quadraticAttn = float(Q);
            if (kHardFalloff.number(e).value_or(0) != 0) {
                l.fadeStart = float(0.75 * b + 0.25 * a);
                l.fadeEnd = float(b);
            }
        } else {
            l.linearAttn = 0;
            l.quadraticAttn = float(1.0 / (a * a));
        }
    } else {
        l.constantAttn = float(c.value_or(0));
        l.linearAttn = float(lin.value_or(0));
        l.quadraticAttn = float(q.value_or(0));
        if (l.constantAttn == 0 && l.linearAttn == 0 && l.quadraticAttn == 0) l.constantAttn = 1;
    }
    return true;
}

SourceSettings SourceSettings::from(const LightOptions& o) {
    SourceSettings s{o.scale, o.pointScale, o.spotScale, o.areaScale, o.skyScale, o.extraDist, o.wolfLinear,
                     o.noFastPoint, o.srgbColors};
    // q3map2 moves the cut-off to what one byte step of sRGB output is.
    if (o.srgbLight) s.falloffTolerance = srgbToLinear(kFalloffTolerance / 255.0f) * 255.0f;
    s.backsplashScale = o.backsplashScale;
    s.oneSky = o.oneSky;
    s.noStyles = o.noStyles;
    if (o.backsplashDistance) s.backsplashDistance = *o.backsplashDistance;
    return s;
}

glm::vec3 decodedColor(const glm::vec3& c, bool srgb) { return srgb ? srgbToLinear(c) : c; }

}  // namespace q3
