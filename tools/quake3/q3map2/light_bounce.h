// Bounced light, between the direct pass and the finishing terms, two ways.
// -bounce N is q3map2's: N more passes of the map, each lit by area lights
// made from the light the pass before left on its surfaces
// (radiosity/bounce_lights.h), each pass's light added to the bounced light.
// -radiosity is patch radiosity to convergence: patches (radiosity_patches.h)
// take the direct light their luxels and vertices received; transfers
// between them are traced once (radiosity_transfers.h); the solution gathers
// bounce after bounce (radiosity_solver.h); the result goes back to the
// stores' `indirect` light (radiosity_gather.h), before ambient, minimum
// light and dirt, so only light bounces. docs/radiosity.md.
#pragma once

#include "incremental_run.h"

#include <memory>
#include <optional>

#include "light_inputs.h"
#include "light_options.h"
#include "light_store.h"
#include "lightmaps_ydnar.h"
#include "light_grid.h"
#include "bounce_lights.h"
#include "illuminator.h"
#include "light_ydnar.h"
#include "radiosity_patches.h"
#include "radiosity_solver.h"

namespace q3 {

// q3map2's reflectivity scale for -bounce N (its default bounceScale).
inline constexpr float kQ3map2BounceScale = 0.25f;

// What q3map2's bounce reads of the options.
struct Q3map2BounceSettings {
    int bounces = 0;
    BounceLightSettings lights;
    bool fast = false;        // -fastbounce: the bounce lights' envelopes as -fast's
    bool noFastPoint = false;
    bool grid = false;        // -bouncegrid: the bounce lights light the grid too
    bool deluxe = false;
    bool dump = false;        // -dump: each pass's lights as a prefab beside the BSP
    IlluminationSettings illumination;
    LuxelSettings luxels;
    VertexLightSettings vertexes;
    // nullopt unless -bounce N (N > 0) without -radiosity.
    static std::optional<Q3map2BounceSettings> from(const LightOptions& opt);
};

// q3map2's -dump: the lights of bounce `index` (from 0) as a .map prefab of
// light entities (intensity the light's add, rounded down; origin rounded;
// colour to three places), written to `path`. Returns false when the file
// could not be written.
bool dumpBounceLights(const std::vector<Light>& lights, const std::filesystem::path& path);

struct Q3map2BounceStats {
    int bounces = 0;          // passes that had lights
    size_t lights = 0;        // bounce lights made over all passes
    uint64_t rays = 0;
};

// Runs the bounces from `first` (the light of the direct pass as q3map2
// keeps it: with ambient, floodlight and dirt, without minimum light) and
// adds each pass's light to the stores' `indirect` (and, with -deluxe, a
// quarter of its direction to `dir`). With `gridLights`, each pass's lights
// are appended to it for the grid (-bouncegrid). With `inc` (-incremental),
// each raw lightmap's pass light is taken from the cache where its key is.
Q3map2BounceStats q3map2Bounce(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                               const LightmapLayout& layout, std::vector<LuxelStore>& stores, VertexStore& vertexes,
                               const TraceScene& scene, const BspTree& tree, PassLight first,
                               const Q3map2BounceSettings& bs, ThreadPool& pool, Log& log,
                               std::vector<Light>* gridLights, IncrementalRun* inc = nullptr);

struct BounceSettings {
    int maxBounces = 0;
    double threshold = 0.001;  // stop when a bounce sends less than this share of the first
    PatchSettings patches;
    int rays = 256;     // per patch, for the transfers
    bool grid = false;  // the light grid gets bounced light too
    // nullopt without -radiosity (-bounce alone is q3map2's bounce).
    static std::optional<BounceSettings> from(const LightOptions& opt);
};

// The solution, for passes after it (the light grid).
struct BouncedLight {
    PatchSet set;
    std::vector<glm::vec3> exitance;  // per patch: reflectivity times all light received
    // Bounced light arriving at a point in space, averaged over orientations,
    // and what a surface facing each axis direction receives (an ambient
    // cube), from the same 162 rays.
    GridBounceSample atPoint(const glm::vec3& point, const LightmapLayout& layout, const Bsp& bsp,
                             const TraceScene& scene) const;
};

struct BounceStats {
    size_t patches = 0, transfers = 0, transferBytes = 0;
    uint64_t rays = 0;
    double transferSeconds = 0;
    BounceLog log;
};

// Fills every store's `indirect` and the vertex store's.
std::unique_ptr<BouncedLight> bouncePass(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                                         const LightmapLayout& layout, std::vector<LuxelStore>& stores,
                                         VertexStore& vertexes, const TraceScene& scene, const BounceSettings& bs,
                                         ThreadPool& pool, Log& log, BounceStats* stats);

}  // namespace q3
