// Which geometry blocks light, decided once for the whole light stage:
// which drawn surfaces go into the trace scene, which brushes' faces do and
// how, and which brushes make a point count as in solid.
#pragma once

#include <cstdint>
#include <vector>

#include "light_inputs.h"
#include "model_entities.h"

namespace q3 {

// How a brush's faces block light: not at all; each face as its shader
// says (brush faces have no texture mapping: only plainly opaque ones);
// or every face, whatever its shader says today (the brush fills an
// opaque leaf no solid brush fills: its shader was solid when the map was
// compiled).
enum class BrushShadow : uint8_t { None, ByShader, Always };

struct ShadowCasting {
    std::vector<uint8_t> modelCasts;    // per BSP model: the world always; others by _castShadows
    std::vector<uint8_t> surfaceCasts;  // per surface, before its shader is asked (light_trace.cpp)
    std::vector<BrushShadow> brushes;   // per brush, for the trace scene
    // Per brush: solid contents and no translucent side, so a point inside
    // it is in solid (luxels and lights are moved out of these).
    std::vector<bool> solidForPoints;
};

// World surfaces and the world's structural brushes (those filling the
// BSP's solid leaves) always; brush entities only with _castShadows/_cs (or
// the .srf's castShadows); patches only with -patchshadows or
// q3map_patchShadows; never flares.
ShadowCasting decideShadowCasting(const LightInputs& in, const ModelEntities& models, bool patchShadows);

}  // namespace q3
