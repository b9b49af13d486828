// What lightmap storage leaves: the pages of lump 14 (or external files),
// their deluxe pages, and with -hdr the same pages as floats.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <set>
#include <vector>

namespace q3 {

// Where a styled lightmap went, beside its raw lightmap's static one.
struct StyledPlacement {
    size_t raw = 0;
    int slot = 1, style = 0;       // slot 1..3 of the raw lightmap, its light style
    int page = 0, x = 0, y = 0;    // the styled lightmap's page and texel origin
    int basePage = 0, baseX = 0, baseY = 0;  // the static lightmap's
};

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
    // The styled lightmaps (light styles), and the pages they are on: those
    // pages are also written as external images, which the styled stages of
    // the surfaces' shaders draw (maps/<map>/lm_NNNN.tga), as in q3map2.
    std::vector<StyledPlacement> styled;
    std::set<int> stylePages;
    size_t usedTexels = 0;
    size_t collapsedUniform = 0, shared = 0;
    double packingRatio() const {
        const size_t total = pages.size() * size_t(pageSize) * size_t(pageSize);
        return total ? double(usedTexels) / double(total) : 0.0;
    }
};

}  // namespace q3
