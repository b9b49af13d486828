// The vertex colour encoder: finished vertex light into the drawverts' RGB
// bytes.
#pragma once

#include <optional>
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
struct VertexColorSettings {
    bool noVertex = false;                     // -novertex
    std::optional<float> constantVertexLight;  // -novertex N
    float vertexScale = 1;                     // -vertexscale
    static VertexColorSettings from(const LightOptions& o) { return {o.noVertex, o.constantVertexLight, o.vertexScale}; }
};

void encodeVertexColors(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                        const VertexStore& vertexes, const VertexColorSettings& opt, const ColorConversion& cc);

}  // namespace q3
