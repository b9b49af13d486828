#include "rnm_basis.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>


namespace q3 {

namespace {

constexpr float kSqrt3 = 1.7320508075688772f;

}  // namespace

const RnmBasis& rnmTangentBasis() {
    static const RnmBasis b = {glm::vec3(std::sqrt(2.0f / 3.0f), 0.0f, 1.0f / kSqrt3),
                               glm::vec3(-1.0f / std::sqrt(6.0f), 1.0f / std::sqrt(2.0f), 1.0f / kSqrt3),
                               glm::vec3(-1.0f / std::sqrt(6.0f), -1.0f / std::sqrt(2.0f), 1.0f / kSqrt3)};
    return b;
}

RnmBasis rnmWorldBasis(const glm::vec3& n, const glm::vec3& s, bool mirrored) {
    glm::vec3 y = glm::cross(n, s);
    float len = glm::length(y);
    if (!(len > 1e-6f)) {
        // s along the normal (or missing): any tangent will do.
        glm::vec3 a = std::fabs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        y = glm::cross(n, a);
        len = glm::length(y);
    }
    y /= len;
    if (mirrored) y = -y;
    glm::vec3 x = glm::normalize(glm::cross(y, n));
    if (mirrored) x = -x;  // x stays along s: only the handedness flips
    RnmBasis out;
    const RnmBasis& t = rnmTangentBasis();
    for (int i = 0; i < 3; ++i) out[size_t(i)] = x * t[size_t(i)].x + y * t[size_t(i)].y + n * t[size_t(i)].z;
    return out;
}

void addToBasis(const RnmBasis& b, const glm::vec3& n, const glm::vec3& l, const glm::vec3& flat, float cosine,
                glm::vec3 out[3]) {
    if (!(cosine > 1e-6f)) return;
    glm::vec3 dir = l;
    float nl = glm::dot(n, l);
    if (nl < 0) dir = l - n * (2 * nl);  // a two-sided surface lit from behind
    const glm::vec3 scale = flat * (kSqrt3 / cosine);
    for (int i = 0; i < 3; ++i) {
        float d = glm::dot(b[size_t(i)], dir);
        if (d > 0) out[i] += scale * d;
    }
}

}  // namespace q3
