// The receivers of surface light: a sample point on a surface (luxel,
// vertex, sub-sample), the flags its surface gives every sample, and the
// light a sample gathers (flat, direction for deluxe maps, RNM basis).
#pragma once

#include <glm/vec3.hpp>

#include "light_model.h"

namespace q3 {

struct SurfaceSample {
    glm::vec3 origin{0};
    glm::vec3 normal{0, 0, 1};
    int cluster = -1;  // -1: not lit (in solid)
};

struct SampleLight {
    glm::vec3 color{0};
    glm::vec3 dir{0};  // brightness-weighted light direction (deluxe maps)
    glm::vec3 basis[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};  // RNM (bumped samples only)

    SampleLight& operator+=(const SampleLight& o) {
        color += o.color;
        dir += o.dir;
        for (int i = 0; i < 3; ++i) basis[i] += o.basis[i];
        return *this;
    }
    SampleLight operator*(float f) const {
        SampleLight r;
        r.color = color * f;
        r.dir = dir * f;
        for (int i = 0; i < 3; ++i) r.basis[i] = basis[i] * f;
        return r;
    }
    // Component by component, as glm divides (the flat light's rounding is
    // what it always was).
    SampleLight operator/(float f) const {
        SampleLight r;
        r.color = color / f;
        r.dir = dir / f;
        for (int i = 0; i < 3; ++i) r.basis[i] = basis[i] / f;
        return r;
    }
};

struct SampleFlags {
    bool twoSided = false;
    bool receiveShadows = true;
    bool forceSunlight = false;
    // -rnm on a bumped surface: light also goes into the three basis
    // directions of each sample's frame (from its normal and the texture's
    // world s and t axes, rnm_basis.h).
    bool bumped = false;
    glm::vec3 texS{1, 0, 0}, texT{0, 1, 0};
    // Shadow-ray hits nearer the sample than this do not count (q3map2's
    // 1.5-unit inhibit radius for samples that lie on their own surface).
    float inhibitRadius = 0;
};

// The light model's receiver for a surface sample.
inline Receiver surfaceReceiver(const SurfaceSample& s, const SampleFlags& f) {
    Receiver r;
    r.origin = s.origin;
    r.normal = s.normal;
    r.cluster = s.cluster;
    r.surface = true;
    r.twoSided = f.twoSided;
    r.inhibit = f.inhibitRadius;
    return r;
}

}  // namespace q3
