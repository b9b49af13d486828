// The light the preview renderer multiplies into the shaders' lightmap and
// vertex-colour stages: lump 14 and the drawverts' bytes after the engine's
// overbright shift (-source ldr), or the HDR sidecars of a -hdr light run
// (-source hdr), unclamped and tone mapped at the end. Also the tone curve
// and the page pictures of -lightpages.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"

namespace q3 {

enum class PreviewSource { Ldr, Hdr, Rnm };

struct PreviewLighting {
    int pageSize = 128;
    int pageCount = 0;
    // Lump 14 page p's texel (x, y) is pages[(p * pageSize + y) * pageSize + x],
    // in framebuffer units: the lightmap byte / 255 after the engine's shift.
    // Pages nothing reads (deluxe pages) stay black.
    std::vector<glm::vec3> pages;
    std::vector<glm::vec3> vertexLight;  // per drawvert (lump 10), the same units
    bool hdr = false;                    // no clamp at 1 anywhere; the frame is tone mapped
    // -source rnm: the three basis pages (layers rnm0..2), laid out as `pages`.
    std::array<std::vector<glm::vec3>, 3> basisPages;
    bool rnm() const { return !basisPages[0].empty(); }
};

// The engine's colour shift of lightmap and vertex bytes: times 2^shift,
// scaled back by the largest channel when one passes 255. Returns 0..1.
glm::vec3 shiftLightingBytes(const uint8_t rgb[3], int shift);

// `shift` is r_mapOverBrightBits - r_overBrightBits.
PreviewLighting ldrLighting(const Bsp& bsp, int shift);

// From maps/<map>/ beside the BSP: lm_NNNN.exr for every page a surface
// uses and vertexlight.q3lf. Throws, naming the file, when one is missing or
// does not fit the BSP.
PreviewLighting hdrLighting(const Bsp& bsp, const std::filesystem::path& sidecarDir, int shift);
// The same with the basis layers of -light -rnm (an error when a page has none).
PreviewLighting rnmLighting(const Bsp& bsp, const std::filesystem::path& sidecarDir, int shift);

// A filmic shoulder: the identity up to 0.6, then a smooth roll-off that
// approaches 1 (continuous in value and slope), so what the LDR view shows
// unsaturated stays as it is and highlights keep their shape.
float toneMapFilmic(float x);

// -lightpages: every lump 14 page as it is stored (<dir>/lm_NNNN.png), or
// with `hdr` every HDR page times 2^exposure, tone mapped (lm_NNNN_hdr.png),
// and where the page has basis layers a false-colour picture of them
// (lm_NNNN_rnm.png: red, green, blue = the luminance of basis 0, 1, 2) and
// each basis page tone mapped (lm_NNNN_rnm0.png ... _rnm2.png).
// Returns the files written.
std::vector<std::filesystem::path> writeLightPages(const Bsp& bsp, const std::filesystem::path& sidecarDir, bool hdr,
                                                   float exposure);

// A PNG of 8-bit RGB rows, top row first.
std::vector<uint8_t> encodePngRgb(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace q3
