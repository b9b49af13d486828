#include "image/lightmap_pages.h"

#include <cstdio>
#include <cstring>

#include "image/image.h"

namespace q3 {

std::string lightmapPageFileName(size_t index) {
    char name[32];
    std::snprintf(name, sizeof(name), "lightmap_%04zu.tga", index);
    return name;
}

std::vector<uint8_t> encodeLightmapPage(const uint8_t* rgb, int size) {
    std::vector<uint8_t> out(18, 0);
    out[2] = 2;  // uncompressed true colour
    out[12] = uint8_t(size & 0xff);
    out[13] = uint8_t(size >> 8);
    out[14] = uint8_t(size & 0xff);
    out[15] = uint8_t(size >> 8);
    out[16] = 24;  // descriptor 0: bottom-left origin
    out.reserve(18 + size_t(size) * size_t(size) * 3);
    for (size_t i = 0; i < size_t(size) * size_t(size); ++i) {
        out.push_back(rgb[i * 3 + 2]);
        out.push_back(rgb[i * 3 + 1]);
        out.push_back(rgb[i * 3]);
    }
    return out;
}

std::vector<uint8_t> decodeLightmapPage(const std::vector<uint8_t>& file, const std::string& name, int size,
                                        std::string& error) {
    std::optional<Image> img = decodeImage(file, name);
    if (!img) {
        error = "not an image this q3map2 reads";
        return {};
    }
    if (img->width != size || img->height != size) {
        char msg[96];
        std::snprintf(msg, sizeof(msg), "is %d x %d, the game's pages are %d x %d", img->width, img->height, size, size);
        error = msg;
        return {};
    }
    // The decoder gives the top row first; the top row shown is the page's last.
    std::vector<uint8_t> rgb(size_t(size) * size_t(size) * 3);
    for (int r = 0; r < size; ++r)
        for (int x = 0; x < size; ++x) {
            const uint8_t* p = &img->rgba[(size_t(r) * size_t(size) + size_t(x)) * 4];
            std::memcpy(&rgb[(size_t(size - 1 - r) * size_t(size) + size_t(x)) * 3], p, 3);
        }
    return rgb;
}

}  // namespace q3
