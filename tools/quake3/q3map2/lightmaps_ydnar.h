// Lightmap layout and storage: raw lightmaps (one or more surfaces sharing
// a projection, or one patch), luxel placement on the surfaces, and at the
// end packing into pages with collapse of uniform and identical lightmaps.
#pragma once

#include <array>

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bsp/patch_mesh.h"
#include "color_convert.h"
#include "light_store.h"
#include "light_ydnar.h"
#include "surface_settings.h"
#include "threads/thread_pool.h"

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
    // Plane-less raws: per luxel, the sum of the normals of the triangle
    // corners in it (zero where none is), which stands for its normal.
    std::vector<glm::vec3> cornerNormals;
    std::vector<SurfaceSample> samples;  // per luxel, the sample point (cluster -1: unlit)
    SampleFlags flags;
    bool collisionOnly = false;  // see SurfaceSettings::collisionOnly
    bool nudgeOutOfSolid = true;  // a luxel in solid is moved out (not with -dark)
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

// The mesh q3map2's light stage maps a projected patch's luxels from: each
// 3x3 piece evaluated on a grid of 2, 4, 8 or 16 steps per side by the
// patch's longest curve, each quad split in two along alternating diagonals.
PatchMesh lightmapPatchMesh(const BspDrawVert* control, int width, int height);

struct LightmapLayout {
    std::vector<RawLightmap> raws;
    std::vector<int32_t> surfaceRaw;  // per BSP surface, -1 when not lightmapped
    size_t grownSurfaces = 0;         // surfaces whose sample size grew to fit a page
};

// Builds raw lightmaps for every lightmapped surface: planar surfaces with
// the same shader, plane, sample size and entity share one while it fits
// the page; other surfaces and patches get their own.
// `normals` (one per drawvert) are the shading normals, phong-smoothed or not.
LightmapLayout layoutLightmaps(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightOptions& opt,
                               Log& log, const std::vector<Vec3f>* normals = nullptr);

// Places every luxel's sample point on its surface (offset along the
// normal and nudged out of solid).
void mapLuxels(RawLightmap& raw, const Bsp& bsp, const BspTree& tree);

// A sample at luxel coordinates (fx, fy), for supersampling; false when the
// position cannot be mapped onto the surface.
bool subSample(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, int luxel, float fx, float fy,
               SurfaceSample& out);

// Result of storage: what ends up in lump 14 (or external files).
struct StoredLightmaps {
    int pageSize = 128;
    std::vector<std::vector<uint8_t>> pages;      // RGB, pageSize^2 * 3 each
    std::vector<std::vector<uint8_t>> deluxePages;  // same layout, when -deluxe
    // With -hdr: the same pages as linear floats (RGB), 1.0 = byte 255 before
    // the conversion chain, and the deluxe directions as floats.
    std::vector<std::vector<float>> hdrPages, hdrDeluxePages;
    // With -rnm: per basis direction the same pages' basis light (texels of
    // surfaces that are not bumped hold the flat value).
    std::array<std::vector<std::vector<float>>, 3> hdrBasisPages;
    size_t usedTexels = 0;
    size_t collapsedUniform = 0, shared = 0;
    double packingRatio() const;
};

// Encodes the float store to bytes, collapses uniform lightmaps to one
// texel and shares identical ones (unless -nocollapse or -deluxe), packs
// them into pages and writes drawvert lightmap st and surface lightmapNum.
StoredLightmaps storeLightmaps(Bsp& bsp, const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                               const LightOptions& opt, const ColorConversion& cc, ThreadPool* pool = nullptr);

}  // namespace q3
