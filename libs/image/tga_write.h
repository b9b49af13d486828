// Uncompressed 24-bit TGA encoding (rows bottom-up), as q3map2 writes
// external lightmaps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace q3 {

// `rgb` is top row first, 3 bytes a pixel.
std::vector<uint8_t> encodeTga24(const std::vector<uint8_t>& rgb, int width, int height);

}  // namespace q3
