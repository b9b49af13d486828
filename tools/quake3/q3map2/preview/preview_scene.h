// What the preview renderer traces: every drawn triangle of the world model
// (faces, triangle soups, and patches tessellated as the engine does at
// r_subdivisions 4) with its vertices' attributes, in one Embree scene.
#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"
#include "trace/trace_scene.h"

namespace q3 {

struct PreviewTriangle {
    BspDrawVert v[3];
    glm::vec3 light[3];  // the vertices' light (PreviewLighting::vertexLight, interpolated on patches)
    uint32_t surface = 0;
    float stPerUnit = 0;  // texture coordinate change per world unit (for mip levels)
};

struct PreviewScene {
    std::vector<PreviewTriangle> triangles;
    std::unique_ptr<TraceScene> trace;  // triangle i of its geometry is triangles[i]
};

// `drawn[s]`: whether BSP surface s is drawn at all (its shader draws);
// `vertexLight` has one colour per drawvert.
PreviewScene buildPreviewScene(const Bsp& bsp, const std::vector<bool>& drawn, const std::vector<glm::vec3>& vertexLight,
                               TraceBackendKind backend);

}  // namespace q3
