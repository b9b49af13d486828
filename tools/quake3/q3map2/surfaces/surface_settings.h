// Per-surface light settings, resolved once from the .srf, shader and
// entity keys (q3map2's priorities), or derived when there is no .srf.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "light_inputs.h"
#include "light_options.h"
#include "model_entities.h"
#include "shadow_casting.h"
#include "world_settings.h"

namespace q3 {

enum class SurfaceLighting { None, Lightmap, Vertex };

struct SurfaceSettings {
    const ShaderInfo* shader = nullptr;
    int model = -1;         // BSP model index, -1 when no model lists it
    int entity = 0;         // entity owning the model (0 = worldspawn)
    SurfaceLighting lighting = SurfaceLighting::None;
    int sampleSize = 16;    // world units per luxel
    int axis = 2;           // projection axis for planar lightmaps (0 x, 1 y, 2 z)
    // A patch with a lightmap axis (a flat one's plane, or one all of whose
    // normals face one axis), which q3map2 projects along that axis as it
    // does a face, not by the patch's rows and columns.
    bool projectedPatch = false;
    bool castShadows = true;
    bool receiveShadows = true;
    glm::vec3 planeNormal{0, 0, 1};  // average normal (the plane for planar surfaces)
    float shadeAngleDegrees = 0;     // 0: no phong smoothing
    // The BSP stage marked the surface not drawn in the shader lump (q3map2
    // -patchmeta keeps patches this way for collision only). It keeps its
    // lightmap but gets no light beyond ambient and minlight, as q3map2's
    // output for such surfaces shows.
    bool collisionOnly = false;
    // -rnm: the surface is bumped (rnm_basis.h's rule) and gets basis light;
    // its texture's world s and t axes give each sample's tangent frame.
    bool bumped = false;
    bool ssbump = false;
    std::string bumpImage;
    glm::vec3 texS{1, 0, 0}, texT{0, 1, 0};

    bool operator==(const SurfaceSettings&) const = default;
};

// How a surface is lit, as q3map2's light stage decides it (the incoming
// lightmapNum is not read: a BSP no light stage has seen marks every surface
// -3): flares get nothing; triangle soups and foliage, surfaces whose shader
// has surfaceparm nolightmap or pointlight, and every surface under -nolm are
// vertex lit; planar faces and patches get lightmaps.
SurfaceLighting lightingKind(const BspSurface& s, const ShaderInfo& si, bool noLightmaps);

// What surface settings read of the options and worldspawn.
struct SurfaceRules {
    bool noLightmaps = false;    // -nolm
    int sampleSize = 16;         // -samplesize
    float sampleScale = 1;       // -samplescale
    int minSampleSize = 1;       // -minsamplesize
    bool shade = false;          // -shade
    float shadeAngle = 0;        // -shadeangle
    bool rnm = false;            // -rnm: which surfaces are bumped
    double worldSampleSize = 0;  // worldspawn's sample size key, 0 when absent
    static SurfaceRules from(const LightOptions& opt, const WorldSettings& world);
};

// Sample size: shader q3map_lightmapSampleSize, else the .srf, else the
// entity's _lightmapsamplesize/_samplesize/_ss, else worldspawn's, else
// -samplesize; without a .srf times the entity's _lightmapscale/_ls (the
// worldspawn's for world surfaces); then times -samplescale and no smaller
// than -minsamplesize. Axis: q3map_lightmapAxis, else the .srf's, else the
// dominant axis of the surface normal. Shadows cast as `casting` decided;
// received unless the .srf or the entity's _receiveShadows says otherwise.
std::vector<SurfaceSettings> resolveSurfaceSettings(const LightInputs& in, const SurfaceRules& rules,
                                                   const ModelEntities& models, const ShadowCasting& casting, Log& log);
// The same with everything found from the inputs and the options alone,
// for tools and tests that run no other pass.
std::vector<SurfaceSettings> resolveSurfaceSettings(const LightInputs& in, const LightOptions& opt, Log& log);

// 0, 1 or 2: the largest component of n; within 0.0001 z wins, then x, then y
// (q3map2's lightmap axis).
int dominantAxis(const glm::vec3& n);

// Whether a surface's vertex colours are written at all: not for surfaces
// without light, nor for shaders with q3map_noVertexLight.
bool vertexLightWanted(const SurfaceSettings& ss);

}  // namespace q3
