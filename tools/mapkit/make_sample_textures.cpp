// Draws the sample maps' textures (all made here, no third-party art) into
// <dir>/textures/samples/ as TGA files: make_sample_textures <maps dir>.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace {

struct Rgba {
    int r, g, b, a = 255;
};

int clampByte(double v) { return v < 0 ? 0 : v > 255 ? 255 : int(std::lround(v)); }

// A small deterministic hash for texture grain.
double grain(int x, int y, int seed) {
    unsigned h = unsigned(x) * 73856093u ^ unsigned(y) * 19349663u ^ unsigned(seed) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return double(h & 0xffff) / 65535.0 - 0.5;
}

bool write(const std::filesystem::path& dir, const std::string& name, int size,
           const std::function<Rgba(int, int)>& pixel) {
    std::vector<unsigned char> rgba(size_t(size * size * 4));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            Rgba c = pixel(x, y);
            unsigned char* p = &rgba[size_t((y * size + x) * 4)];
            p[0] = (unsigned char)clampByte(c.r);
            p[1] = (unsigned char)clampByte(c.g);
            p[2] = (unsigned char)clampByte(c.b);
            p[3] = (unsigned char)clampByte(c.a);
        }
    std::filesystem::path path = dir / (name + ".tga");
    stbi_write_tga_with_rle = 0;
    if (!stbi_write_tga(path.string().c_str(), size, size, 4, rgba.data())) {
        std::fprintf(stderr, "cannot write %s\n", path.string().c_str());
        return false;
    }
    std::printf("%s\n", path.string().c_str());
    return true;
}

Rgba flat(int v, double g, int x, int y, int seed) {
    int d = int(g * grain(x, y, seed));
    return {v + d, v + d, v + d};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_sample_textures <maps dir>\n");
        return 2;
    }
    std::filesystem::path dir = std::filesystem::path(argv[1]) / "textures" / "samples";
    std::filesystem::create_directories(dir);
    bool ok = true;
    // Light grey blocks, 32 x 16 texels, with darker mortar lines.
    ok &= write(dir, "wall", 64, [](int x, int y) {
        int row = y / 16, bx = (x + (row % 2) * 16) % 32;
        bool mortar = y % 16 == 0 || bx == 0;
        return mortar ? Rgba{110, 108, 104} : flat(168, 12, x, y, 1);
    });
    // Two-tone floor tiles, 16 texels.
    ok &= write(dir, "floor", 64, [](int x, int y) {
        bool dark = ((x / 16) + (y / 16)) % 2 != 0;
        return flat(dark ? 118 : 142, 8, x, y, 2);
    });
    // Uniform colours of the Cornell-style box (reflectance 0.75 white, red, green).
    ok &= write(dir, "white", 16, [](int, int) { return Rgba{191, 191, 191}; });
    ok &= write(dir, "red", 16, [](int, int) { return Rgba{191, 38, 38}; });
    ok &= write(dir, "green", 16, [](int, int) { return Rgba{38, 191, 38}; });
    // Warm light panel with a frame.
    ok &= write(dir, "panel", 64, [](int x, int y) {
        bool frame = x < 4 || y < 4 || x > 59 || y > 59;
        return frame ? Rgba{90, 90, 96} : Rgba{255, 246, 224};
    });
    // Grate: dark bars drawn in colour; alpha is 128 everywhere, so exactly
    // half the light passes (alphashadow uses alpha alone).
    ok &= write(dir, "grate", 64, [](int x, int y) {
        bool bar = x % 16 < 4 || y % 16 < 4;
        Rgba c = bar ? Rgba{70, 72, 76} : Rgba{40, 40, 44};
        c.a = 128;
        return c;
    });
    // Crate: planks with a frame.
    ok &= write(dir, "crate", 64, [](int x, int y) {
        bool frame = x < 6 || y < 6 || x > 57 || y > 57 || std::abs(x - y) < 4;
        double g = grain(x / 2, y, 3) * 20 + std::sin(y * 0.7) * 6;
        return frame ? Rgba{clampByte(120 + g), clampByte(84 + g), 50} : Rgba{clampByte(160 + g), clampByte(118 + g), 70};
    });
    // Sky: blue with soft bands.
    ok &= write(dir, "sky", 64, [](int x, int y) {
        double b = std::sin((x + y) * 0.1) * 10;
        return Rgba{clampByte(90 + b), clampByte(140 + b), 220};
    });
    // Bumpy plaster and its tangent-space normal map: round bumps 16 texels
    // apart. Green is the direction t grows (down the image), as ioquake3's
    // opengl2 renderer and -rnm read normal maps.
    ok &= write(dir, "bumpy", 64, [](int x, int y) { return flat(150, 10, x, y, 4); });
    ok &= write(dir, "bumpy_n", 64, [](int x, int y) {
        double u = (x % 16 + 0.5) / 16 * 2 - 1, v = (y % 16 + 0.5) / 16 * 2 - 1;
        double r2 = u * u + v * v;
        double nx = 0, ny = 0, nz = 1;
        if (r2 < 0.8) {
            // A spherical cap: the normal leans away from the bump's centre.
            nx = u * 0.6;
            ny = v * 0.6;
            double l = std::sqrt(nx * nx + ny * ny + 1);
            nx /= l, ny /= l, nz = 1 / l;
        }
        return Rgba{clampByte((nx * 0.5 + 0.5) * 255), clampByte((ny * 0.5 + 0.5) * 255),
                    clampByte((nz * 0.5 + 0.5) * 255)};
    });
    return ok ? 0 : 1;
}
