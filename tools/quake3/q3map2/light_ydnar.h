// Illumination of luxels and vertexes: the direct light of every light
// source on a raw lightmap's luxels, into the store's `direct` (and `dir`
// with -deluxe): plain samples, supersampling (-super), q3map2's adaptive
// refinement (-samples) and the per-light filter (-filter, _filterradius);
// and on the vertexes of vertex-lit surfaces. Ambient, floodlight, dirt,
// minimum light and seams come later (light_finish.h).
#pragma once

#include <vector>

#include "bsp/bsp_tree.h"
#include "illuminator.h"
#include "light_options.h"
#include "light_store.h"
#include "raw_lightmap.h"
#include "surface_settings.h"
#include "threads/thread_pool.h"

namespace q3 {

// What lighting luxels reads of the options.
struct LuxelSettings {
    bool deluxe = false;  // keep the light direction (-deluxe)
    bool dark = false;    // -dark: a sub-sample off the surface counts as black
    bool filter = false;  // -filter: every light filtered over a luxel at least
    int samples = 1;      // -samples
    int superSample = 1;  // -super
    int searchBox = 1;    // -samplessearchboxsize
    bool randomSamples = false;  // -randomsamples
    // -randomsamples presets the sample count as q3map2 does (1 or 2: 16,
    // 3: 64, 4: 256) unless -samples was given as +N.
    static LuxelSettings from(const LightOptions& o) {
        int samples = o.samples;
        if (o.randomSamples && !o.samplesExact) samples = samples <= 2 ? 16 : samples == 3 ? 64 : samples == 4 ? 256 : samples;
        return {o.deluxe, o.dark, o.filter, samples, o.superSample, o.samplesSearchBox, o.randomSamples};
    }
};

struct LuxelLightingContext {
    const Bsp& bsp;
    const BspTree& tree;
    const Illuminator& illum;
    LuxelSettings settings;
};

void lightLuxelsDirect(const RawLightmap& raw, LuxelStore& store, const LuxelLightingContext& ctx);

struct VertexLightStats {
    size_t litVertexes = 0;
};

// What lighting vertexes reads of the options.
struct VertexLightSettings {
    bool noVertex = false;    // -novertex: no vertex light
    bool areaVertex = false;  // -areavertex
    bool cpma = false;        // -cpma: lightmapped surfaces' vertexes too, through `unshadowed`
    static VertexLightSettings from(const LightOptions& o) { return {o.noVertex, o.areaVertex, o.cpma}; }
};

// Direct light at the vertices of vertex-lit surfaces, into vertexes.direct;
// with -cpma also at those of lightmapped surfaces, lit by `unshadowed`.
void lightVertexesDirect(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const Illuminator& illum,
                         const BspTree& tree, const VertexLightSettings& opt, ThreadPool& pool, VertexStore& vertexes,
                         VertexLightStats* stats, const Illuminator* unshadowed = nullptr);

}  // namespace q3
