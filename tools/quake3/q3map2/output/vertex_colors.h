// The vertex colour encoder: finished vertex light into the drawverts' RGB
// bytes.
#pragma once

#include <vector>

#include "color_convert.h"
#include "light_options.h"
#include "light_store.h"
#include "raw_lightmap.h"
#include "surface_settings.h"

namespace q3 {

// Writes the drawverts' RGB bytes from vertexes.light (scaled by the
// shader's q3map_vertexScale and -vertexscale); with -novertex, vertex-lit
// surfaces keep their colours or get the given constant.
void encodeVertexColors(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                        const VertexStore& vertexes, const LightOptions& opt, const ColorConversion& cc);

}  // namespace q3
