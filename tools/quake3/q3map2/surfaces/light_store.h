// The float stores: light kept as linear light (q3map2's 0..255 scale,
// unclamped) per luxel and per vertex, in the stages a light run fills them:
//   direct    light from the light sources, with shadows, samples and filter
//             (the direct pass);
//   indirect  bounced light (a bounce pass; empty until one runs);
//   light     direct + indirect with the finishing terms (ambient,
//             floodlight, dirt, minimum light, and for lightmaps the seam
//             fill of unmapped luxels), what the encoders turn into bytes
//             and the HDR sidecars hold.
// Light is turned into bytes only by the encoders, never inside a pass.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

struct LuxelStore {
    int width = 0, height = 0;
    std::vector<glm::vec3> direct;
    std::vector<glm::vec3> indirect;  // empty until a bounce pass fills it
    std::vector<glm::vec3> light;
    std::vector<glm::vec3> dir;       // brightness-weighted light direction sum; empty unless directional
    // RNM (-rnm on a bumped surface): the light of each basis direction
    // (rnm_basis.h), direct until the finishing pass, which adds the bounced
    // basis light and the finishing terms as it does for the flat value.
    std::array<std::vector<glm::vec3>, 3> basis;          // empty unless bumped
    std::array<std::vector<glm::vec3>, 3> basisIndirect;  // empty until a bounce pass fills it

    // `directional`: keep the light direction (-deluxe needs it; nothing
    // else does, and it is a third of the store's memory). `light` is made
    // by the finishing pass (in `direct`'s memory unless the stages are kept).
    void resize(int w, int h, bool directional, bool bumped = false) {
        width = w;
        height = h;
        const size_t n = size_t(w) * size_t(h);
        direct.assign(n, glm::vec3(0));
        indirect.clear();
        light.clear();
        dir.assign(directional ? n : 0, glm::vec3(0));
        for (auto& b : basis) b.assign(bumped ? n : 0, glm::vec3(0));
        for (auto& b : basisIndirect) b.clear();
    }
    size_t size() const { return size_t(width) * size_t(height); }
    bool directional() const { return !dir.empty(); }
    bool bumped() const { return !basis[0].empty(); }
    // Direct plus indirect light of luxel i, before the finishing terms.
    glm::vec3 raw(size_t i) const { return indirect.empty() ? direct[i] : direct[i] + indirect[i]; }
};

// Per drawvert, the same stages for vertex light. Vertices of lightmapped
// surfaces take `light` from their lightmap after it is finished.
struct VertexStore {
    std::vector<glm::vec3> direct;
    std::vector<glm::vec3> indirect;
    std::vector<glm::vec3> light;
    // RNM: per drawvert the three basis values (direct, then finished), for
    // the vertices of bumped vertex-lit surfaces (zero elsewhere); empty
    // without -rnm.
    std::array<std::vector<glm::vec3>, 3> basis, basisIndirect;
    void resize(size_t n, bool rnm = false) {
        direct.assign(n, glm::vec3(0));
        indirect.clear();
        light.assign(n, glm::vec3(0));
        for (auto& b : basis) b.assign(rnm ? n : 0, glm::vec3(0));
        for (auto& b : basisIndirect) b.clear();
    }
    glm::vec3 raw(size_t i) const { return indirect.empty() ? direct[i] : direct[i] + indirect[i]; }
};

// The light of one light style but 0 (q3map2's styled lightmaps): the
// same stores, lit only by that style's lights and their bounce, finished
// without ambient, floodlight or minimum light (dirt and seams as style 0).
struct StyleLight {
    int style = 0;
    std::vector<LuxelStore> stores;  // one per raw lightmap
    VertexStore vertexes;
};

}  // namespace q3
