// Geometry and ray types shared by every trace backend.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/alpha_func.h"

namespace q3 {

struct Image;

// How a surface treats light that reaches it.
enum class TraceMaterialKind : uint8_t {
    Opaque,       // blocks
    AlphaShadow,  // transmits (1 - texture alpha) at the hit
    LightFilter,  // transmits the texture colour at the hit
    Sky,          // stops the ray and records that (which) sky was reached
    AlphaTest,    // blocks where the texture alpha passes the stage's test, else lets through
};

struct TraceMaterial {
    TraceMaterialKind kind = TraceMaterialKind::Opaque;
    bool alphaShadow = false;  // LightFilter surfaces may also be alphashadow
    std::shared_ptr<const Image> image;  // for alpha and filter lookups
    int skyShader = -1;                  // BSP shader index of a sky surface
    AlphaFunc alphaTest = AlphaFunc::None;  // AlphaTest surfaces
};

struct TraceTriangle {
    glm::vec3 v[3];
    glm::vec2 st[3];       // texture coordinates, for alpha and filter lookups
    uint32_t surface = 0;  // caller's surface id (BSP surface, or brush side + offset)
    uint32_t material = 0; // index into TraceGeometry::materials
};

// Everything the scene is built from. Opaque triangles go to a fast any-hit
// structure; the others (alpha, filter, sky) to a second one that is walked
// hit by hit.
struct TraceGeometry {
    std::vector<TraceTriangle> triangles;
    std::vector<TraceMaterial> materials;  // materials[0] is plain opaque
    TraceGeometry() { materials.push_back({}); }
};

// Only hits in (tmin + kRayMinT, tmax - kRayMinT) count, in every backend:
// a ray that starts on a surface does not hit it at t = 0, and a shadow ray
// that ends exactly on a surface (a light on a wall) is not blocked by it.
inline constexpr float kRayMinT = 1.0e-4f;

struct Ray {
    glm::vec3 origin{0};
    float tmin = 0;
    glm::vec3 dir{0, 0, 1};  // unit length
    float tmax = 1e30f;
    // Hits on this surface within `ignoreRadius` of the origin or of the ray's
    // end are ignored (an emitter does not shadow its own samples).
    uint32_t ignoreSurface = UINT32_MAX;
    float ignoreRadius = 0;
};

struct Hit {
    bool hit = false;
    float t = 0;
    uint32_t triangle = 0;  // index into TraceGeometry::triangles
    float u = 0, v = 0;     // barycentrics of v[1] and v[2]
};

// What survives a light ray: the transmitted colour, and for sun and sky
// rays whether (and which) sky was reached.
struct Transmission {
    glm::vec3 color{1};
    bool reachedSky = false;
    int skyShader = -1;
    bool blocked() const { return color.x <= 0 && color.y <= 0 && color.z <= 0; }
};

// Offset for ray origins so that a ray never starts inside the surface it
// leaves: grows with coordinate magnitude (float spacing) and never drops
// below a fixed floor.
float rayEpsilon(const glm::vec3& p);

// True when the ray's hit on triangle `tri` at distance t must be ignored.
bool ignoresHit(const Ray& ray, const TraceGeometry& g, uint32_t tri, float t);

}  // namespace q3
