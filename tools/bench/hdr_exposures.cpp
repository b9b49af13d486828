// Shows what an HDR lightmap page holds above the LDR ceiling: writes the
// page at several exposures side by side (-3, -2, -1, 0, +1 stops; 0 is the
// LDR view where 1.0 = byte 255).   hdr_exposures page.exr out.png
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hdr/hdr_files.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: hdr_exposures page.exr out.png\n");
        return 2;
    }
    int w = 0, h = 0;
    auto layers = q3::readExr(argv[1], w, h);
    if (layers.empty()) return 1;
    const int stops[] = {-3, -2, -1, 0, 1};
    const int n = int(std::size(stops)), gap = 4, W = n * w + (n - 1) * gap;
    std::vector<uint8_t> img(size_t(W) * size_t(h) * 3, 255);
    for (int k = 0; k < n; ++k) {
        float scale = std::exp2(float(stops[k]));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c) {
                    float v = layers[0].rgb[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] * scale;
                    img[(size_t(y) * size_t(W) + size_t(k * (w + gap) + x)) * 3 + size_t(c)] =
                        uint8_t(std::clamp(v * 255.0f, 0.0f, 255.0f));
                }
    }
    if (!stbi_write_png(argv[2], W, h, 3, img.data(), W * 3)) return 1;
    std::printf("wrote %s (exposures -3 -2 -1 0 +1 stops)\n", argv[2]);
    return 0;
}
