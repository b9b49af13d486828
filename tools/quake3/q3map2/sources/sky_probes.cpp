#include "sky_probes.h"

#include <algorithm>
#include <array>

#include <glm/geometric.hpp>

namespace q3 {

namespace {

constexpr size_t kCells = 64;

// A face's cell directions are made on the +x face and turned to the face:
// rt is +x, lf -x, ft -y, bk +y, up +z, dn -z (the engine's sky box).
glm::vec3 turned(size_t face, const glm::vec3& d) {
    switch (face) {
    case 0: return {-d.x, -d.y, d.z};  // lf
    case 1: return d;                   // rt
    case 2: return {d.y, -d.x, d.z};   // ft
    case 3: return {-d.y, d.x, d.z};   // bk
    case 4: return {-d.z, d.y, d.x};   // up
    default: return {d.z, d.y, -d.x};  // dn
    }
}

}  // namespace

SkyProbes::SkyProbes(const std::string& farbox, ImageCache& images, std::string* missing) {
    static const char* kSuffix[6] = {"_lf", "_rt", "_ft", "_bk", "_up", "_dn"};
    std::array<std::shared_ptr<const Image>, 6> faces;
    for (size_t f = 0; f < 6; ++f) {
        faces[f] = images.get(farbox + kSuffix[f]);
        if (!faces[f] || faces[f]->width < 1 || faces[f]->height < 1) {
            if (missing) *missing = farbox + kSuffix[f];
            return;
        }
    }
    cells_.reserve(kCells * kCells * 6);
    for (size_t f = 0; f < 6; ++f) {
        const Image& img = *faces[f];
        const size_t W = size_t(img.width), H = size_t(img.height);
        for (size_t u = 0; u < kCells; ++u)
            for (size_t v = 0; v < kCells; ++v) {
                const glm::vec3 dir = glm::normalize(glm::vec3(1, 1 - float(u) * 2.0f / float(kCells),
                                                               1 - float(v) * 2.0f / float(kCells)));
                const size_t x0 = W * u / kCells, x1 = std::max(x0 + 1, W * (u + 1) / kCells);
                const size_t y0 = H * v / kCells, y1 = std::max(y0 + 1, H * (v + 1) / kCells);
                glm::vec3 sum(0);
                for (size_t x = x0; x < x1; ++x)
                    for (size_t y = y0; y < y1; ++y) {
                        const uint8_t* p = &img.rgba[(y * W + x) * 4];
                        sum += glm::vec3(p[0], p[1], p[2]);
                    }
                const glm::vec3 color = sum / float((x1 - x0) * (y1 - y0)) * dir.x / 255.0f;
                cells_.push_back({color, turned(f, dir)});
            }
    }
}

glm::vec3 SkyProbes::colorAt(const glm::vec3& direction, const glm::vec3& limit) const {
    glm::vec3 sum(0);
    double weights = 0;
    for (const Cell& c : cells_) {
        const double d = double(glm::dot(c.direction, direction));
        if (d > 0 && glm::dot(c.direction, limit) >= 0) {
            sum += c.color * float(d);
            weights += d;
        }
    }
    return weights != 0 ? sum / float(weights) : sum;
}

}  // namespace q3
