// Dirt (-dirty): ambient occlusion that darkens luxels near geometry.
#pragma once

#include <vector>

#include "light_options.h"
#include "surface_samples.h"
#include "trace/trace_scene.h"

namespace q3 {

// Per sample, the factor (0..1) its light is multiplied by: 1 minus the
// gathered occlusion of a cone of rays (16 azimuths x 3 elevations within
// 88 degrees, plus the normal; or as many random ones with -dirtmode 1)
// of length -dirtdepth, raised to -dirtgain, scaled by -dirtscale.
struct DirtSettings {
    int mode = 0;       // -dirtmode: 0 ordered, 1 random directions
    float depth = 128;  // -dirtdepth
    float scale = 1;    // -dirtscale
    float gain = 1;     // -dirtgain
    static DirtSettings from(const LightOptions& o) { return {o.dirtMode, o.dirtDepth, o.dirtScale, o.dirtGain}; }
};

std::vector<float> dirtForSamples(const std::vector<SurfaceSample>& samples, const TraceScene& scene,
                                  const DirtSettings& opt, uint64_t seed);

// 3x3 average in place, raster order, over the mapped neighbours whose
// factor is above 0 (the luxel itself always counts), as q3map2 filters dirt.
void filterDirt(std::vector<float>& dirt, int width, int height, const std::vector<SurfaceSample>& samples);

}  // namespace q3
