#include "form_factor.h"

#include <algorithm>
#include <cmath>

#include <emmintrin.h>
#include <glm/geometric.hpp>

#include "common/fast_math.h"

namespace q3 {

namespace {

constexpr float kInvTwoPi = 1.0f / (2.0f * 3.14159265358979323846f);
constexpr size_t kMaxCorners = 64;
constexpr float kHalfPi = 1.57079632679490f, kPi = 3.14159265358979f;

// One edge term: both the edge angle atan2(|a x b|, a . b) and the edge
// plane's unit normal (a x b) / |a x b| are unchanged by scaling a and b, so
// corner directions need no normalising: one square root and one division
// (shared by the angle's ratio and 1 / |a x b|). Returns 0 for edges whose
// sine is below 1e-4. The lane version below repeats these operations in the
// same order (as atanUnitPolynomial's), so both give the same bits.
//
// An edge whose sine is under 1e-4 (a short edge seen from far away) takes
// the small-angle form angle = sine, that is n . (a x b) / (|a| |b|), with
// no division by the tiny |a x b|. (Dropping such an edge, as q3map2 does,
// leaves the contour open: a far sliver then gets a form factor thousands
// of times its true one.) An edge seen from a point on it (cosine < 0)
// gives nothing.
inline float edgeTerm(float ax, float ay, float az, float bx, float by, float bz, const glm::vec3& n) {
    float cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    float c2 = (cx * cx + cy * cy) + cz * cz;
    float a2 = (ax * ax + ay * ay) + az * az, b2 = (bx * bx + by * by) + bz * bz;
    if (!(c2 >= 1e-8f * (a2 * b2))) {
        float cosine = (ax * bx + ay * by) + az * bz;
        if (!(cosine > 0.0f)) return 0;
        return ((n.x * cx + n.y * cy) + n.z * cz) / std::sqrt(a2 * b2);
    }
    float sine = std::sqrt(c2), cosine = (ax * bx + ay * by) + az * bz;
    float absCos = std::fabs(cosine);
    bool steep = sine > absCos;
    float num = steep ? absCos : sine, den = steep ? sine : absCos;
    float inv = 1.0f / (den * sine);
    float t = (num * sine) * inv;
    float angle = atanUnitPolynomial(t * t) * t;
    angle = steep ? kHalfPi - angle : angle;
    angle = cosine < 0.0f ? kPi - angle : angle;
    float ndot = (n.x * cx + n.y * cy) + n.z * cz;
    return ndot * (angle * (den * inv));
}

inline __m128 select(__m128 mask, __m128 a, __m128 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }

}  // namespace

float pointToPolygonFormFactor(const glm::vec3& point, const glm::vec3& normal, const std::vector<glm::vec3>& w) {
    size_t n = w.size();
    if (n < 3 || n > kMaxCorners) return 0;
    float total = 0;
    glm::vec3 first = w[0] - point, a = first;
    for (size_t i = 0; i < n; ++i) {
        if ((a.x * a.x + a.y * a.y) + a.z * a.z < 1e-12f) return 0;  // on a corner
        glm::vec3 b = i + 1 < n ? w[i + 1] - point : first;
        total += edgeTerm(a.x, a.y, a.z, b.x, b.y, b.z, normal);
        a = b;
    }
    return -total * kInvTwoPi;
}

void pointToPolygonFormFactors(std::span<const glm::vec3> points, std::span<const glm::vec3> normals,
                               const std::vector<glm::vec3>& w, std::span<float> out) {
    size_t n = w.size();
    if (n < 3 || n > kMaxCorners) {
        for (float& f : out) f = 0;
        return;
    }
    const __m128 signMask = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    for (size_t base = 0; base < points.size(); base += 4) {
        size_t count = std::min<size_t>(4, points.size() - base);
        alignas(16) float px[4], py[4], pz[4], qx[4], qy[4], qz[4];
        for (size_t k = 0; k < 4; ++k) {
            size_t j = base + std::min(k, count - 1);  // spare lanes repeat the last element
            px[k] = points[j].x, py[k] = points[j].y, pz[k] = points[j].z;
            qx[k] = normals[j].x, qy[k] = normals[j].y, qz[k] = normals[j].z;
        }
        __m128 Px = _mm_load_ps(px), Py = _mm_load_ps(py), Pz = _mm_load_ps(pz);
        __m128 nx = _mm_load_ps(qx), ny = _mm_load_ps(qy), nz = _mm_load_ps(qz);
        __m128 fx = _mm_sub_ps(_mm_set1_ps(w[0].x), Px), fy = _mm_sub_ps(_mm_set1_ps(w[0].y), Py),
               fz = _mm_sub_ps(_mm_set1_ps(w[0].z), Pz);
        __m128 ax = fx, ay = fy, az = fz;
        __m128 total = zero, onCorner = zero;
        for (size_t i = 0; i < n; ++i) {
            __m128 a2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, ax), _mm_mul_ps(ay, ay)), _mm_mul_ps(az, az));
            onCorner = _mm_or_ps(onCorner, _mm_cmplt_ps(a2, _mm_set1_ps(1e-12f)));
            __m128 bx, by, bz;
            if (i + 1 < n) {
                bx = _mm_sub_ps(_mm_set1_ps(w[i + 1].x), Px);
                by = _mm_sub_ps(_mm_set1_ps(w[i + 1].y), Py);
                bz = _mm_sub_ps(_mm_set1_ps(w[i + 1].z), Pz);
            } else {
                bx = fx, by = fy, bz = fz;
            }
            __m128 cx = _mm_sub_ps(_mm_mul_ps(ay, bz), _mm_mul_ps(az, by));
            __m128 cy = _mm_sub_ps(_mm_mul_ps(az, bx), _mm_mul_ps(ax, bz));
            __m128 cz = _mm_sub_ps(_mm_mul_ps(ax, by), _mm_mul_ps(ay, bx));
            __m128 c2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(cx, cx), _mm_mul_ps(cy, cy)), _mm_mul_ps(cz, cz));
            __m128 b2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(bx, bx), _mm_mul_ps(by, by)), _mm_mul_ps(bz, bz));
            __m128 ok = _mm_cmpge_ps(c2, _mm_mul_ps(_mm_set1_ps(1e-8f), _mm_mul_ps(a2, b2)));
            __m128 sine = _mm_sqrt_ps(c2);
            __m128 cosine = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, bx), _mm_mul_ps(ay, by)), _mm_mul_ps(az, bz));
            __m128 absCos = _mm_andnot_ps(signMask, cosine);
            __m128 steep = _mm_cmpgt_ps(sine, absCos);
            __m128 num = select(steep, absCos, sine), den = select(steep, sine, absCos);
            __m128 inv = _mm_div_ps(one, select(ok, _mm_mul_ps(den, sine), one));
            __m128 t = _mm_mul_ps(_mm_mul_ps(num, sine), inv);
            __m128 u = _mm_mul_ps(t, t), u2 = _mm_mul_ps(u, u), u4 = _mm_mul_ps(u2, u2);
            __m128 p01 = _mm_add_ps(_mm_set1_ps(kAtanCoefficients[0]), _mm_mul_ps(_mm_set1_ps(kAtanCoefficients[1]), u));
            __m128 p23 = _mm_add_ps(_mm_set1_ps(kAtanCoefficients[2]), _mm_mul_ps(_mm_set1_ps(kAtanCoefficients[3]), u));
            __m128 p45 = _mm_add_ps(_mm_set1_ps(kAtanCoefficients[4]), _mm_mul_ps(_mm_set1_ps(kAtanCoefficients[5]), u));
            __m128 p67 = _mm_add_ps(_mm_set1_ps(kAtanCoefficients[6]), _mm_mul_ps(_mm_set1_ps(kAtanCoefficients[7]), u));
            __m128 poly = _mm_add_ps(_mm_add_ps(p01, _mm_mul_ps(p23, u2)), _mm_mul_ps(_mm_add_ps(p45, _mm_mul_ps(p67, u2)), u4));
            __m128 angle = _mm_mul_ps(poly, t);
            angle = select(steep, _mm_sub_ps(_mm_set1_ps(kHalfPi), angle), angle);
            angle = select(_mm_cmplt_ps(cosine, zero), _mm_sub_ps(_mm_set1_ps(kPi), angle), angle);
            __m128 ndot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, cx), _mm_mul_ps(ny, cy)), _mm_mul_ps(nz, cz));
            __m128 term = _mm_mul_ps(ndot, _mm_mul_ps(angle, _mm_mul_ps(den, inv)));
            // The small-angle form where the sine is tiny (edgeTerm).
            __m128 small = _mm_div_ps(ndot, _mm_sqrt_ps(select(ok, one, _mm_mul_ps(a2, b2))));
            small = _mm_and_ps(_mm_cmpgt_ps(cosine, zero), small);
            total = _mm_add_ps(total, select(ok, term, small));
            ax = bx, ay = by, az = bz;
        }
        __m128 result = _mm_mul_ps(_mm_xor_ps(total, signMask), _mm_set1_ps(kInvTwoPi));
        result = _mm_andnot_ps(onCorner, result);
        alignas(16) float r[4];
        _mm_store_ps(r, result);
        for (size_t k = 0; k < count; ++k) out[base + k] = r[k];
    }
}

float pointToPolygonFormFactorReference(const glm::vec3& point, const glm::vec3& normal,
                                        const std::vector<glm::vec3>& w) {
    size_t n = w.size();
    if (n < 3 || n > kMaxCorners) return 0;
    glm::vec3 dirs[kMaxCorners + 1];
    for (size_t i = 0; i < n; ++i) {
        glm::vec3 d = w[i] - point;
        float l = glm::length(d);
        if (l < 1e-6f) return 0;
        dirs[i] = d / l;
    }
    dirs[n] = dirs[0];
    double total = 0;
    for (size_t i = 0; i < n; ++i) {
        glm::vec3 tri = glm::cross(dirs[i], dirs[i + 1]);
        float tl = glm::length(tri);
        if (tl < 1e-4f) {
            // angle = sine for a tiny edge; nothing from a point on it.
            if (glm::dot(dirs[i], dirs[i + 1]) > 0) total += double(glm::dot(normal, tri));
            continue;
        }
        double angle = std::atan2(double(tl), double(glm::dot(dirs[i], dirs[i + 1])));
        total += double(glm::dot(normal, tri)) * (angle / tl);
    }
    // Seen from the front the edge-plane normals point away from `normal`.
    return float(-total / (2.0 * 3.14159265358979323846));
}

namespace {

// Lambert's form factor is n . V for a polygon wholly in front of the
// element, V = -(1/2pi) sum of each edge's plane normal times its angle:
// edgeTerm's operations with the normal left out, so one pass gives the
// factor for every normal.
glm::vec3 formFactorVector(const glm::vec3& point, const glm::vec3* w, size_t n) {
    glm::vec3 v(0);
    if (n < 3 || n > kMaxCorners) return v;
    const glm::vec3 first = w[0] - point;
    glm::vec3 a = first;
    for (size_t i = 0; i < n; ++i) {
        const float a2 = glm::dot(a, a);
        if (a2 < 1e-12f) return glm::vec3(0);  // on a corner
        const glm::vec3 b = i + 1 < n ? w[i + 1] - point : first;
        const glm::vec3 c = glm::cross(a, b);
        const float c2 = glm::dot(c, c), b2 = glm::dot(b, b), cosine = glm::dot(a, b);
        if (!(c2 >= 1e-8f * (a2 * b2))) {
            if (cosine > 0.0f) v += c / std::sqrt(a2 * b2);
        } else {
            const float sine = std::sqrt(c2), absCos = std::fabs(cosine);
            const bool steep = sine > absCos;
            const float num = steep ? absCos : sine, den = steep ? sine : absCos;
            const float inv = 1.0f / (den * sine), t = (num * sine) * inv;
            float angle = atanUnitPolynomial(t * t) * t;
            angle = steep ? kHalfPi - angle : angle;
            angle = cosine < 0.0f ? kPi - angle : angle;
            v += c * (angle * (den * inv));
        }
        a = b;
    }
    return v * -kInvTwoPi;
}

// The part of polygon w where sign * (x[axis] - at) >= 0, into `out`
// (room for w's corners and one more); returns its corner count.
size_t clippedToHalfSpace(const std::vector<glm::vec3>& w, int axis, float at, float sign, glm::vec3* out) {
    size_t n = 0;
    for (size_t i = 0; i < w.size(); ++i) {
        const glm::vec3 &a = w[i], &b = w[(i + 1) % w.size()];
        const float da = sign * (a[axis] - at), db = sign * (b[axis] - at);
        if (da >= 0) out[n++] = a;
        if ((da >= 0) != (db >= 0)) out[n++] = a + (b - a) * (da / (da - db));
    }
    return n;
}

}  // namespace

std::array<float, 6> axisFormFactors(const glm::vec3& point, const std::vector<glm::vec3>& w) {
    std::array<float, 6> out{};
    if (w.size() < 3 || w.size() > kMaxCorners) return out;
    const glm::vec3 whole = formFactorVector(point, w.data(), w.size());
    glm::vec3 part[kMaxCorners + 1];
    for (int a = 0; a < 3; ++a) {
        float lo = 1e30f, hi = -1e30f;
        for (const glm::vec3& p : w) {
            lo = std::min(lo, p[a] - point[a]);
            hi = std::max(hi, p[a] - point[a]);
        }
        if (lo >= 0) {
            out[size_t(2 * a)] = whole[a];
        } else if (hi <= 0) {
            out[size_t(2 * a + 1)] = -whole[a];
        } else {
            // The polygon crosses this pair of faces' plane: each face sees
            // the part in front of it.
            // A convex polygon clipped by a plane gains at most one corner.
            size_t n = clippedToHalfSpace(w, a, point[a], 1, part);
            out[size_t(2 * a)] = formFactorVector(point, part, std::min(n, kMaxCorners))[a];
            n = clippedToHalfSpace(w, a, point[a], -1, part);
            out[size_t(2 * a + 1)] = -formFactorVector(point, part, std::min(n, kMaxCorners))[a];
        }
    }
    return out;
}

}  // namespace q3
