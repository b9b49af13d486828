// The preview renderer's frame: one ray per sub-pixel from a Quake camera
// into the preview scene, each hit drawn as ioquake3's first renderer draws
// it (the shader's stages over the lightmap or vertex colour, the overbright
// shift and gamma ramp), alpha-tested surfaces cut out, blended ones over
// what is behind them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"
#include "preview_lighting.h"
#include "preview_materials.h"
#include "preview_scene.h"
#include "threads/thread_pool.h"

namespace q3 {

// The eye and its angles in Quake's convention: yaw 0 looks along +x, 90
// along +y; pitch > 0 looks down. fovX is the horizontal field of view; the
// vertical one follows from the frame's shape, as the game computes it.
struct PreviewCamera {
    glm::vec3 origin{0};
    float yawDegrees = 0, pitchDegrees = 0;
    float fovXDegrees = 90;
};

struct PreviewSettings {
    int width = 640, height = 360;
    int samples = 1;  // per pixel side: samples^2 rays a pixel
    int overBrightBits = 1, mapOverBrightBits = 2;
    float exposure = 0;  // stops, for HDR light
};

struct PreviewFrame {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    uint64_t rays = 0;
};

// `materials[s]` is BSP surface s's material (null when it is not drawn);
// `lighting` the light its lightmap and vertex stages read.
PreviewFrame renderPreview(const Bsp& bsp, const PreviewScene& scene, const std::vector<const PreviewMaterial*>& materials,
                           const PreviewLighting& lighting, const PreviewCamera& camera, const PreviewSettings& settings,
                           ThreadPool& pool);

}  // namespace q3
