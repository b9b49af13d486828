#include "tangent_frames.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace q3 {

void tangentFrame(const glm::vec3& n, glm::vec3& right, glm::vec3& up) {
    right = std::fabs(n.z) > 0.999f ? glm::vec3(n.z > 0 ? 1 : -1, 0, 0) : glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
    up = glm::normalize(glm::cross(right, n));
}

void planeVectors(const glm::vec3& n, glm::vec3& right, glm::vec3& up) {
    right = glm::vec3(n.z, -n.x, n.y);
    right -= n * glm::dot(right, n);
    const float l = glm::length(right);
    right = l > 0 ? right / l : glm::vec3(1, 0, 0);
    up = glm::cross(right, n);
}

void patchTangents(const glm::vec3& n, glm::vec3& s, glm::vec3& t) {
    const glm::vec3 ref = std::fabs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    s = glm::normalize(glm::cross(ref, n));
    t = glm::cross(n, s);
}

glm::vec3 deluxeTangentSpace(const glm::vec3& n, const glm::vec3& d) {
    glm::vec3 t, b;
    if (n.x == 0 && n.y == 0) {
        t = glm::vec3(n.z < 0 ? -1.0f : 1.0f, 0, 0);
        b = glm::vec3(0, 1, 0);
    } else {
        t = glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
        b = glm::normalize(glm::cross(t, n));
    }
    t = glm::normalize(t - n * glm::dot(t, n));
    b = glm::normalize(b - n * glm::dot(b, n));
    if (n.x > 0 || n.y < 0 || n.z < 0) t = -t;
    const float l = glm::length(d);
    const glm::vec3 u = l > 0 ? d / l : d;
    return {glm::dot(u, t), glm::dot(u, b), glm::dot(u, n)};
}

}  // namespace q3
