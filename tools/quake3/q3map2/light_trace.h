// The trace scene of the light stage: which BSP geometry blocks, tints or
// lets light through, following q3map2's rules.
#pragma once

#include <memory>

#include "light_inputs.h"
#include "light_options.h"
#include "shadow_casting.h"
#include "trace/trace_scene.h"

namespace q3 {

struct TraceGeometryStats {
    size_t surfaceTriangles = 0, patchTriangles = 0, brushTriangles = 0;
    size_t skippedSurfaces = 0, skyTriangles = 0, alphaTriangles = 0, filterTriangles = 0;
};

// Surface ids in the geometry: BSP surface index for drawn surfaces,
// brushSideSurfaceBase(bsp) + brush side index for brush faces.
uint32_t brushSideSurfaceBase(const Bsp& bsp);

// The surfaces and brush faces `casting` (shadow_casting.h) lets block
// light, each with its shader's material: no nodraw, fog or translucent
// surfaces unless alphashadow or lightfilter; sky surfaces as sky; a
// misc_model's alpha-tested stages cut its shadow.
std::shared_ptr<TraceGeometry> buildTraceGeometry(const LightInputs& in, const ShadowCasting& casting,
                                                  TraceGeometryStats* stats, Log& log);

std::unique_ptr<TraceScene> buildLightTraceScene(const LightInputs& in, const ShadowCasting& casting,
                                                 TraceBackendKind kind, Log& log);

// The same with the casting decided from the options alone, for tools and
// tests that run no other pass.
std::shared_ptr<TraceGeometry> buildTraceGeometry(const LightInputs& in, const LightOptions& opt,
                                                  TraceGeometryStats* stats, Log& log);
std::unique_ptr<TraceScene> buildLightTraceScene(const LightInputs& in, const LightOptions& opt, Log& log);

}  // namespace q3
