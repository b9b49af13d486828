// The finishing pass: what q3map2 adds to light that is not light from a
// source, applied once after every light pass (direct, and bounce when it
// runs), in this order, for each mapped luxel:
//   c = direct + indirect + ambient (+ floodlight)
//   c = c * dirt                      (-dirty; -dirtdebug stores 255 * dirt instead)
//   c = max(c, minimum light)         (worldspawn _minlight)
// then unmapped luxels next to mapped ones take their average (with -dark
// the ambient counts twice in it and the minimum holds), in up to four
// rings, and the rest ambient or the minimum. Vertex-lit vertices get
// max(direct + indirect + ambient, _minvertexlight); vertices of lightmapped
// surfaces take their lightmap's finished light.
#pragma once

#include <functional>

#include "debug_colours.h"

#include "light_store.h"
#include "light_dirt.h"
#include "surface_settings.h"
#include "raw_lightmap.h"

namespace q3 {

// What finishing reads of the options.
struct FinishSettings {
    bool dirty = false;      // -dirty
    DirtSettings dirt;
    bool dirtDebug = false;  // -dirtdebug: the dirt factor stored as the light
    bool dark = false;       // -dark: seams darken towards the ambient
    bool noVertex = false;   // -novertex: vertex-lit surfaces keep their colours
    bool bounceOnly = false; // -bounceonly: the indirect light alone
    DebugColourSettings debug;  // -debugsurfaces, -normalmap, -debug, ...
    bool cpma = false;          // -cpma: lightmapped surfaces' vertexes finished from their own light
    static FinishSettings from(const LightOptions& o) {
        return {o.dirty,        DirtSettings::from(o), o.dirtDebug,
                o.dark,         o.noVertex,            o.bounceOnly,
                DebugColourSettings::from(o), o.cpma};
    }
};

// Each raw lightmap's dirt and floodlight, which depend on its samples and
// the scene but not on its light: made once a run and read by every
// finishing of its stores (the copy the first bounce reflects, the stores
// themselves, each light style's layer). Sized to the raw lightmaps; each
// worker fills only the entries of the raw lightmaps it finishes.
struct SampleTerms {
    std::vector<std::vector<float>> dirt;
    std::vector<std::vector<glm::vec3>> flood;
    std::vector<uint8_t> haveDirt, haveFlood;
    explicit SampleTerms(size_t raws) : dirt(raws), flood(raws), haveDirt(raws, 0), haveFlood(raws, 0) {}
};

struct FinishContext {
    const TraceScene& scene;  // dirt and floodlight rays
    FinishSettings settings;
    glm::vec3 ambient{0};
    glm::vec3 minLight{0};
    const struct Floodlight* floodlight = nullptr;
    std::function<bool(const glm::vec3&)> solidAt;  // the world's solid, for floodlight rays
    // Keep `direct` and `indirect` after finishing (tests and tools that read
    // them); otherwise the finished light takes the direct light's memory.
    bool keepStages = false;
    SampleTerms* terms = nullptr;  // optional: dirt and floodlight kept for the next finishing
};

// Fills store.light from store.direct/indirect (and completes store.dir on
// unmapped luxels). `rawIndex` seeds -dirtmode 1's random rays.
void finishLuxels(const RawLightmap& raw, size_t rawIndex, LuxelStore& store, const FinishContext& ctx);

// Fills vertex light: vertex-lit surfaces from their direct light, lightmapped
// ones sampled from their finished lightmap.
void finishVertexes(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                    const std::vector<LuxelStore>& stores, VertexStore& vertexes, const glm::vec3& ambient,
                    const glm::vec3& minVertexLight, const FinishSettings& opt);

// q3map2 stores a lightmap of at most 2 x 2 luxels as one colour, the least
// of each channel over its luxels: every luxel of such a raw lightmap takes
// it (bumped ones keep their luxels, whose basis light varies).
void flattenSmallLightmaps(const LightmapLayout& layout, std::vector<LuxelStore>& stores);

// Direct plus indirect light, or with -bounceonly the indirect alone.
inline glm::vec3 lightToFinish(const LuxelStore& st, size_t i, bool bounceOnly) {
    if (!bounceOnly) return st.raw(i);
    return st.indirect.empty() ? glm::vec3(0) : st.indirect[i];
}

}  // namespace q3
