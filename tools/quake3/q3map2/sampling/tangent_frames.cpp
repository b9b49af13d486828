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

}  // namespace q3
