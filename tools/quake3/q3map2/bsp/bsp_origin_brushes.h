// Origin brushes: a brush entity's brush of an `origin` shader (common/origin)
// sets the point the entity turns and moves about. As q3map2's BSP stage
// does, the brush is dropped, its centre is added to the entity's "origin"
// key, and the entity's other brushes and patches are stored relative to
// that centre (the engine draws the model at the origin; the light stage
// lights it there, inputs/model_placement.h).
#pragma once

#include "bsp_build.h"
#include "common/log.h"

namespace q3 {

// Rewrites bm.map for every entity with origin brushes (found among
// bm.brushes, built from the map once); returns whether anything changed,
// in which case the brushes are to be built again from the map.
bool applyOriginBrushes(BuildMap& bm, Log& log);

}  // namespace q3
