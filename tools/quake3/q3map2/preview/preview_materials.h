// How the preview renderer draws each shader, read the way ioquake3's first
// renderer reads a script: its stages (image, colour source, blend, alpha
// test, environment mapping), the implicit texture-times-lightmap or
// vertex-colour shader when there is no script, and the sky's colour.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "image/alpha_func.h"
#include "image/image.h"
#include "vfs/vfs.h"
#include "shaders/shader_info.h"

namespace q3 {

// An image as the engine uploads it: shrunk by `picmip` halvings (unless the
// shader says nopicmip), with a box-filtered mip chain. Texels are 0..1.
struct MipImage {
    std::vector<std::vector<glm::vec4>> levels;
    std::vector<int> widths, heights;
    bool clamp = false;

    // Trilinear: bilinear in the two mip levels around the one whose texels
    // match `footprint` (the pixel's size in texture coordinates), mixed, as
    // GL_LINEAR_MIPMAP_LINEAR (OpenArena's r_textureMode) samples.
    glm::vec4 sample(glm::vec2 st, float footprint) const;
    glm::vec4 sampleLevel(int level, glm::vec2 st) const;
};

std::shared_ptr<const MipImage> makeMipImage(const Image& img, int picmip, bool mipmaps, bool clamp);

// A blend factor of glBlendFunc (source or destination).
enum class BlendFactor { One, Zero, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha,
                         DstAlpha, OneMinusDstAlpha };
enum class StageColor { Identity, IdentityLighting, Vertex, ExactVertex, Constant };

struct PreviewStage {
    std::shared_ptr<const MipImage> image;  // null with `lightmap` or for a white image
    bool lightmap = false;
    bool environment = false;  // tcGen environment
    // framebuffer = src * srcFactor + framebuffer * dstFactor (one, zero: replace)
    BlendFactor srcFactor = BlendFactor::One, dstFactor = BlendFactor::Zero;
    StageColor color = StageColor::IdentityLighting;
    glm::vec3 constant{1};
    AlphaFunc alphaTest = AlphaFunc::None;
};

struct PreviewMaterial {
    bool draw = true;  // false: nodraw, fog, or a script with nothing to draw
    bool sky = false;
    glm::vec3 skyColor{0};  // in framebuffer units (before the overbright ramp), without a box
    // skyParms' far box in the engine's side order: +x (_rt), -x (_lf),
    // +y (_bk), -y (_ft), +z (_up), -z (_dn); missing sides are null.
    std::shared_ptr<const MipImage> skyBox[6];
    // What the sky box shows along `dir`, in framebuffer units.
    glm::vec3 skyAt(const glm::vec3& dir, float identityLight) const;
    // The first stage covers what is behind (replaces it) unless it blends.
    bool translucent = false;
    std::vector<PreviewStage> stages;
    // For the RNM view: the surface's normal map (tangent space, green along
    // +t), or with `ssbump` its self-shadowed bump map; null when not bumped.
    std::shared_ptr<const MipImage> bump;
    bool ssbump = false;
};

class PreviewMaterials {
public:
    // `picmip` as r_picmip, `identityLight` 1 / 2^overBrightBits.
    PreviewMaterials(ImageCache& images, int picmip, float identityLight)
        : images_(images), picmip_(picmip), identityLight_(identityLight) {}

    // The material of a shader as drawn on a surface with (lightmapped) or
    // without a lightmap.
    const PreviewMaterial& get(const ShaderInfo& si, bool lightmapped);

    // White stand-ins for every image (the engine's r_lightmap 1 look).
    void setWhiteImages(bool white) { white_ = white; }
    // Look up each lightmapped shader's bump image (rnm_basis.h's rule).
    void enableBumps(const Vfs& vfs) { vfs_ = &vfs; }
    float identityLight() const { return identityLight_; }

private:
    std::shared_ptr<const MipImage> image(const std::string& path, bool noPicmip, bool mipmaps, bool clamp);
    PreviewMaterial build(const ShaderInfo& si, bool lightmapped);

    ImageCache& images_;
    int picmip_;
    float identityLight_;
    bool white_ = false;
    const Vfs* vfs_ = nullptr;
    std::unordered_map<std::string, PreviewMaterial> materials_;
    std::unordered_map<std::string, std::shared_ptr<const MipImage>> mips_;
};

}  // namespace q3
