#include "image/tga_write.h"

namespace q3 {

std::vector<uint8_t> encodeTga24(const std::vector<uint8_t>& rgb, int width, int height) {
    std::vector<uint8_t> out(18, 0);
    out[2] = 2;  // uncompressed true colour
    out[12] = uint8_t(width & 0xff);
    out[13] = uint8_t(width >> 8);
    out[14] = uint8_t(height & 0xff);
    out[15] = uint8_t(height >> 8);
    out[16] = 24;
    out.reserve(18 + size_t(width) * size_t(height) * 3);
    for (int y = height - 1; y >= 0; --y)
        for (int x = 0; x < width; ++x) {
            const uint8_t* p = &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
            out.push_back(p[2]);
            out.push_back(p[1]);
            out.push_back(p[0]);
        }
    return out;
}

}  // namespace q3
