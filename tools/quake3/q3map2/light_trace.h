// The trace scene of the light stage: which BSP geometry blocks, tints or
// lets light through, following q3map2's rules.
#pragma once

#include <memory>

#include "light_inputs.h"
#include "light_options.h"
#include "trace/trace_scene.h"

namespace q3 {

struct TraceGeometryStats {
    size_t surfaceTriangles = 0, patchTriangles = 0, brushTriangles = 0;
    size_t skippedSurfaces = 0, skyTriangles = 0, alphaTriangles = 0, filterTriangles = 0;
};

// Surface ids in the geometry: BSP surface index for drawn surfaces,
// brushSideSurfaceBase(bsp) + brush side index for brush faces.
uint32_t brushSideSurfaceBase(const Bsp& bsp);

// World surfaces and the world's structural brushes (those filling the BSP's
// solid leaves) always; brush entities only with
// _castShadows/_cs (or the .srf's castShadows); patches only with
// -patchshadows or q3map_patchShadows; no nodraw, fog or translucent
// surfaces unless alphashadow or lightfilter; sky surfaces as sky.
std::shared_ptr<TraceGeometry> buildTraceGeometry(const LightInputs& in, const LightOptions& opt,
                                                  TraceGeometryStats* stats, Log& log);

std::unique_ptr<TraceScene> buildLightTraceScene(const LightInputs& in, const LightOptions& opt, Log& log);

}  // namespace q3
