// q3map2's bounce (-bounce N without -radiosity): the light one pass left on
// the map's surfaces becomes area lights for the next pass. Every surface
// that reflects (not sky, nodraw, trans or autosprite, a q3map_bounceScale
// above 0) is cut into windings (a face's or model's triangles, a patch's
// mesh quads, or its triangles where a quad is not flat), each split in half
// along an axis while it is longer than the shader's q3map_lightSubdivide
// (256 units by default), and again, down to 64, while the light across it
// varies too much. Each winding becomes an area light facing the average of
// its vertex normals, one unit in front of its vertices' mean, whose colour
// is the mean over up to 150 samples of the texture colour (nearest texel,
// mixed towards its grey by 1 - bouncecolorratio) times the last pass's
// light there, both over 255, and whose intensity is
// 562.5 x q3map_bounceScale x the bounce scale (0.25 x -bouncescale), like
// a q3map_surfacelight of that value.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "light_inputs.h"
#include "light_sources.h"
#include "raw_lightmap.h"
#include "surface_settings.h"
#include "threads/thread_pool.h"

namespace q3 {

struct BounceLightSettings {
    float scale = 0.25f;       // q3map2's bounce scale: 0.25 times -bouncescale
    float colorRatio = 1.0f;   // -bouncecolorratio
    bool srgbTextures = false; // texels decoded from sRGB
    float falloffTolerance = 1.0f;
};

// The light of the pass before: per raw lightmap its luxels (a negative red
// where a luxel is unused: neither mapped nor next to a mapped one), per
// drawvert the light of vertex-lit vertices.
struct PassLight {
    std::vector<std::vector<glm::vec3>> luxels;
    std::vector<glm::vec3> vertexes;
};

// The pass light of one raw lightmap from a luxel light as q3map2 keeps it
// between bounces: mapped luxels their own light, unmapped ones the mean of
// their mapped neighbours (3 x 3), the rest unused.
std::vector<glm::vec3> passLuxels(const RawLightmap& raw, const std::vector<glm::vec3>& light);

// The area lights of the next bounce, in surface order (the same at any
// thread count).
std::vector<Light> createBounceLights(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                                      const LightmapLayout& layout, const PassLight& pass,
                                      const BounceLightSettings& s, ThreadPool& pool);

}  // namespace q3
