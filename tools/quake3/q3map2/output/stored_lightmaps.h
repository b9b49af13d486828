// What lightmap storage leaves: the pages of lump 14 (or external files),
// their deluxe pages, and with -hdr the same pages as floats.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace q3 {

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
    double packingRatio() const {
        const size_t total = pages.size() * size_t(pageSize) * size_t(pageSize);
        return total ? double(usedTexels) / double(total) : 0.0;
    }
};

}  // namespace q3
