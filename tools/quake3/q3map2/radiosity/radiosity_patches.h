// Radiosity patches: the pieces of surface that exchange bounced light.
// A lightmapped surface's raw lightmap is cut into cells of N x N luxels
// (-bouncepatchsize, shader q3map_bouncePatchSize; 4 by default), each cell
// with mapped luxels one patch; a vertex-lit surface gives one patch per
// triangle. Each patch has its area, centre, normal, reflectivity and the
// direct light it received (the area-weighted mean of its luxels', or of its
// triangle's vertices').
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "light_inputs.h"
#include "light_store.h"
#include "raw_lightmap.h"
#include "surface_settings.h"
#include "trace/trace_scene.h"

namespace q3 {

struct Patch {
    glm::vec3 origin{0}, normal{0, 0, 1};
    float area = 0;             // world units squared
    float size = 0;             // sqrt(area), for "near" tests
    glm::vec3 reflectivity{0};  // 0..0.99 per channel
    glm::vec3 direct{0};        // direct light received (store units)
    glm::vec3 corners[4]{};     // a cell's quad on its plane (planar lightmaps), for
                                // exact form factors
    bool hasQuad = false;
};

// How bounced light is made: reflectivity and patch settings.
struct PatchSettings {
    int patchSize = 4;            // luxels per patch side
    float reflectivityScale = 1;  // -bouncescale
    float colorRatio = 1;         // -bouncecolorratio: 0 grey, 1 the texture's colour
    bool srgbTextures = false;    // -sRGBtex: texels are decoded from sRGB
};

struct PatchSet {
    std::vector<Patch> patches;
    // Per raw lightmap: its cell grid and the patch of each cell (-1 none).
    struct RawCells {
        int cellsX = 0, cellsY = 0, size = 4;
        std::vector<int32_t> patchOfCell;
    };
    std::vector<RawCells> raws;
    // Per BSP surface of vertex-lit surfaces: the first patch of its
    // triangles (-1 none), one patch per index triple in order.
    std::vector<int32_t> firstTrianglePatch;
    // Per trace-geometry triangle, the patch it belongs to (-1 none), for
    // rays that hit it; planar lightmapped surfaces resolve through the cell
    // of the hit point instead (patchAt).
    std::vector<int32_t> trianglePatch;
    // For hits on triangles that are no drawn surface (a solid brush's face
    // coinciding with one): the planar lightmaps on each plane, by a key of
    // rounded normal and distance.
    std::unordered_map<uint64_t, std::vector<uint32_t>> rawsOnPlane;
    std::vector<glm::vec4> rawPlane;  // per raw: normal and distance (planar ones)
};

// The texture's average colour as q3map2 takes it (the shader's image),
// times the shader's q3map_bounceScale and the scale, mixed towards grey by
// the colour ratio, clamped to 0.99.
glm::vec3 shaderReflectivity(const ShaderInfo& si, ImageCache& images, const PatchSettings& ps);

PatchSet buildPatches(const LightInputs& in, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                      const std::vector<LuxelStore>& stores, const VertexStore& vertexes, const TraceGeometry& geometry,
                      const PatchSettings& ps);

// The patch a ray hit: from the hit triangle and the hit point. -1 when the
// triangle belongs to no patch (brush faces, sky, nodraw).
int32_t patchAt(const PatchSet& set, const LightmapLayout& layout, const Bsp& bsp, const TraceGeometry& geometry,
                uint32_t triangle, const glm::vec3& point);

}  // namespace q3
