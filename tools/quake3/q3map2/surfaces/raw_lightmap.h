// Raw lightmaps: one or more surfaces sharing a projection (or one patch),
// their luxel grid, the triangles that map luxels onto the surfaces and
// each luxel's sample point. The layout (lightmaps_ydnar.cpp) makes them,
// luxel mapping (luxel_mapping.h) places their samples.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"
#include "bsp/patch_mesh.h"
#include "light_store.h"
#include "shaders/shader_info.h"
#include "surface_samples.h"

namespace q3 {

struct LightmapTriangle {
    glm::vec2 p[3];   // luxel coordinates
    glm::vec3 w[3];   // world positions
    glm::vec3 n[3];   // vertex normals
    // Its own plane's normal from its corners in q3map2's order (the face
    // a plane-less surface's luxels are pushed and nudged from).
    glm::vec3 plane{0};
    uint32_t surface = 0;
};

struct RawLightmap {
    std::vector<uint32_t> surfaces;
    int sampleSize = 16;
    int axis = 2;          // projection axis; unused for patches
    glm::vec3 planeNormal{0, 0, 1};  // the surfaces' plane; unused for patches
    bool patch = false;
    // Surfaces with no plane of their own (triangle soups, and the planar
    // surfaces the BSP stage wrote without one, as from lightmapped models):
    // each alone, luxels placed from each triangle's own plane.
    bool planeless = false;
    int width = 0, height = 0;
    double baseS = 0, baseT = 0;  // luxel x = world[sAxis] / sampleSize - baseS
    int sAxis = 0, tAxis = 1;
    std::vector<LightmapTriangle> tris;
    std::vector<int32_t> luxelTri;  // per luxel: triangle that maps it, -1 unmapped
    // Plane-less raws: per luxel, the sum of the normals of the mapping
    // points that fell in it once it was mapped (zero where none did), which
    // stands for its normal.
    std::vector<glm::vec3> pointNormals;
    // A patch mapped by its rows and columns: q3map2's light mesh of it, each
    // vertex's lightmap coordinates in this lightmap's luxels.
    PatchMesh patchMesh;
    std::vector<SurfaceSample> samples;  // per luxel, the sample point (cluster -1: unlit)
    SampleFlags flags;
    bool collisionOnly = false;  // see SurfaceSettings::collisionOnly
    bool nudgeOutOfSolid = true;  // a luxel in solid is moved out (not with -dark)
    bool extraVisNudge = false;   // -extravisnudge: clusters a unit further out (q3map2's)
    float sampleOffset = 1.0f;
    float brightness = 1.0f;
    const ShaderInfo* shader = nullptr;
    glm::vec3 mins{1e30f}, maxs{-1e30f};  // bounds of the sample points
    std::vector<int> clusters;            // distinct clusters of the samples

    size_t luxelCount() const { return size_t(width) * size_t(height); }
    // Luxel coordinates of a drawvert of one of this lightmap's surfaces.
    glm::vec2 vertexLuxel(const Bsp& bsp, uint32_t surface, int vert) const;
    // Luxel coordinates of a point, projected (not for patch-mapped ones).
    glm::vec2 pointLuxel(const glm::vec3& p) const;
};

class Illuminator;
// The lights that may reach a raw lightmap's samples (none for a lightmap
// with no sample out of solid, or one that only takes collisions): what its
// luxels are lit with, and what an incremental relight keys them by.
std::vector<uint32_t> candidateLights(const RawLightmap& raw, const Illuminator& illum);

struct LightmapLayout {
    std::vector<RawLightmap> raws;
    std::vector<int32_t> surfaceRaw;  // per BSP surface, -1 when not lightmapped
    size_t grownSurfaces = 0;         // surfaces whose sample size grew to fit a page
};

}  // namespace q3
