// Lightmap pages as the image files q3map2's -export writes and -import
// reads (maps/<map>/lightmap_NNNN.tga beside the BSP): uncompressed 24-bit
// TGA, bottom-left origin, the page's row 0 stored first (so a viewer shows
// the page upside down; a round trip is exact). Any TGA the decoder reads
// (RLE, 32-bit, either origin) is taken on import.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace q3 {

// The name of page `index` ("lightmap_0007.tga").
std::string lightmapPageFileName(size_t index);

// `rgb`: one page, `size` x `size` RGB bytes, row 0 first.
std::vector<uint8_t> encodeLightmapPage(const uint8_t* rgb, int size);

// The page an image file holds, or an empty vector and `error` set (not an
// image, or not `size` x `size`).
std::vector<uint8_t> decodeLightmapPage(const std::vector<uint8_t>& file, const std::string& name, int size,
                                        std::string& error);

}  // namespace q3
