// The light model: how much light one light source gives one receiver before
// shadows, the direction it comes from, and the ray that decides whether
// something is in the way. One place for every light type (point, spot,
// linear and Source-style falloff, area with its form factor, sun) and every
// receiver: a surface sample (luxel, vertex, and later radiosity patches and
// basis directions) or a point in space with no surface (light grid cells).
//
// The two receivers follow q3map2, which lights them differently: a surface
// has the cosine (angle) terms, back-face and coplanar rejections and
// two-sidedness; a point has none of those, takes an area light's form
// factor facing the light, and is limited to the light's PVS bounds.
#pragma once

#include <glm/vec3.hpp>

#include "bsp/bsp_tree.h"
#include "light_sources.h"
#include "trace/trace_types.h"

namespace q3 {

struct Receiver {
    glm::vec3 origin{0};
    glm::vec3 normal{0, 0, 1};  // surfaces only
    int cluster = -1;
    bool surface = true;        // false: a point in space (no normal, no angle terms)
    bool twoSided = false;      // a surface lit from both sides
};

// What reaches a receiver from one light, before shadows.
struct LightArrival {
    glm::vec3 color{0};      // linear light: the light's colour times `add`
    glm::vec3 dir{0, 0, 1};  // unit vector towards the light
    float add = 0;           // the scalar intensity
    Ray shadow;              // to the light (suns: towards the sky)
    bool sun = false;
};

// Where an area light's form factor is taken: a point pushed off the
// emitter's plane, the orientation of the receiving differential area, and
// the direction to the light.
struct FormFactorQuery {
    glm::vec3 point{0}, normal{0, 0, 1}, dir{0, 0, 1};
};

enum class Reach { None, Arrives, NeedsFormFactor };

// q3map2's distance with -extradist, never under 16 units.
float q3Distance(const Light& l, float dist);

// Luminance weights q3map2 uses for light directions.
inline float lightGray(const glm::vec3& c) { return c.x * 0.299f + c.y * 0.587f + c.z * 0.114f; }

class LightModel {
public:
    LightModel(const BspTree& tree, bool faster) : tree_(tree), faster_(faster) {}

    // Everything but an area light's form factor: Arrives with `out` filled,
    // None, or (area lights without -faster) NeedsFormFactor with `q` filled;
    // finishArea() then turns the factor into the arrival.
    Reach reach(const Light& l, const Receiver& r, LightArrival& out, FormFactorQuery& q) const;
    // The first rejections of an area light at a surface receiver and its
    // form factor query (reach() for area lights calls this).
    bool areaQuery(const Light& l, const Receiver& r, FormFactorQuery& q) const;
    bool finishArea(const Light& l, const Receiver& r, const FormFactorQuery& q, float factor, LightArrival& out) const;

private:
    // The cut-off, colour and shadow ray every light type shares.
    bool finish(const Light& l, const Receiver& r, float add, const glm::vec3& dir, const glm::vec3& target,
                LightArrival& out) const;
    const BspTree& tree_;
    bool faster_;
};

// Area-light culling shared by every pass: false when no point of the box
// [mins, maxs] can receive anything from `l` (behind a one-sided emitter's
// plane by more than a unit, or, for a fast light, farther away than its
// form-factor bound allows once `margin` units of sample push are allowed).
bool areaLightMayReachBox(const Light& l, const glm::vec3& mins, const glm::vec3& maxs, float margin, bool faster);

// The fast cut-off bound of an area light: its form factor at distance d
// from the emitter's centre never exceeds area / (pi (d - radius)^2), so a
// light that cannot beat its falloff tolerance there is skipped.
bool areaLightBelowTolerance(const Light& l, float distToCentre);

}  // namespace q3
