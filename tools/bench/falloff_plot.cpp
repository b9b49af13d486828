// Draws the light stage's falloff curves, from its own falloff functions,
// into a PNG for docs/lights.md:  falloff_plot out.png
#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/log.h"
#include "light_model.h"
#include "light_sources.h"
#include "bsp/entities.h"

using namespace q3;

namespace {

constexpr int W = 800, H = 450, L = 60, R = 780, T = 20, B = 410;
std::vector<uint8_t> img(size_t(W) * H * 3, 255);

void dot(int x, int y, const uint8_t c[3]) {
    if (x < 0 || y < 0 || x >= W || y >= H) return;
    for (int k = 0; k < 3; ++k) img[(size_t(y) * W + size_t(x)) * 3 + size_t(k)] = c[k];
}

void line(float x0, float y0, float x1, float y1, const uint8_t c[3], int thick = 1) {
    int n = int(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
        float t = float(i) / float(n);
        int x = int(x0 + (x1 - x0) * t), y = int(y0 + (y1 - y0) * t);
        for (int dx = 0; dx < thick; ++dx)
            for (int dy = 0; dy < thick; ++dy) dot(x + dx, y + dy, c);
    }
}

void text(int x, int y, const std::string& s, const uint8_t c[3]) {
    static char buf[60000];
    int quads = stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buf, sizeof(buf));
    float* v = reinterpret_cast<float*>(buf);
    for (int q = 0; q < quads; ++q) {
        float* p = v + q * 16;
        int x0 = int(p[0]), y0 = int(p[1]), x1 = int(p[8]), y1 = int(p[9]);
        for (int yy = y0; yy < y1; ++yy)
            for (int xx = x0; xx < x1; ++xx) dot(x + xx, y + yy, c);
    }
}

Light fromKeys(const std::string& keys) {
    CaptureLog log;
    auto e = parseEntities("{\n" + keys + "}\n", "plot", log);
    Light l;
    parseSourceFalloff(e[0], l, log);
    return l;
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = argc > 1 ? argv[1] : "falloff.png";
    const float maxD = 1024;
    const uint8_t black[3] = {0, 0, 0}, grid[3] = {220, 220, 220};
    for (int i = 0; i <= 8; ++i) {
        float x = L + (R - L) * float(i) / 8;
        line(x, T, x, B, grid);
        text(int(x) - 10, B + 6, std::to_string(int(maxD * float(i) / 8)), black);
    }
    for (int i = 0; i <= 4; ++i) {
        float y = B - (B - T) * float(i) / 4;
        line(L, y, R, y, grid);
        char b[16];
        std::snprintf(b, sizeof b, "%.2f", double(i) / 4);
        text(20, int(y) - 3, b, black);
    }
    line(L, B, R, B, black);
    line(L, T, L, B, black);
    text(L + 250, B + 24, "distance (units); value relative to the value at 100 units (clamped to 1)", black);

    struct Curve {
        std::string name;
        uint8_t c[3];
        Light l;
        bool q3linear;
    };
    Light q3;  // q3map2 inverse square (16-unit clamp)
    std::vector<Curve> curves = {
        {"q3map2 inverse square", {200, 30, 30}, q3, false},
        {"q3map2 linear (light 300, fade 1)", {230, 140, 0}, q3, true},
        {"_quadratic_attn 1", {30, 90, 200}, fromKeys("\"_quadratic_attn\" \"1\"\n"), false},
        {"_linear_attn 1", {0, 160, 160}, fromKeys("\"_linear_attn\" \"1\"\n"), false},
        {"_fifty_percent 150, _zero_percent 3000", {120, 60, 200}, fromKeys("\"_fifty_percent_distance\" \"150\"\n\"_zero_percent_distance\" \"3000\"\n"), false},
        {"  + _hardfalloff 1, _zero_percent 700", {200, 0, 160}, fromKeys("\"_fifty_percent_distance\" \"150\"\n\"_zero_percent_distance\" \"700\"\n\"_hardfalloff\" \"1\"\n"), false},
        {"_quadratic_attn 1 + _falloff_start 300 _end 600", {40, 150, 40}, fromKeys("\"_quadratic_attn\" \"1\"\n\"_falloff_start\" \"300\"\n\"_falloff_end\" \"600\"\n"), false},
    };
    for (size_t ci = 0; ci < curves.size(); ++ci) {
        const Curve& c = curves[ci];
        auto value = [&](float d) {
            if (c.q3linear) return std::max(0.0f, 300 * 7500 / 8000.0f - std::max(16.0f, d)) / (300 * 7500 / 8000.0f - 100);
            if (!c.l.sourceFalloff) {
                float dd = q3::q3Distance(c.l, d);
                return 100.0f * 100.0f / (dd * dd);
            }
            return sourceFalloff(c.l, d) / sourceFalloff(c.l, 100);
        };
        float px = -1, py = -1;
        for (int x = L; x <= R; ++x) {
            float d = maxD * float(x - L) / float(R - L);
            float v = std::min(1.0f, value(std::max(d, 0.5f)));
            float y = B - (B - T) * v;
            if (px >= 0) line(px, py, float(x), y, c.c, 2);
            px = float(x);
            py = y;
        }
        line(470, 30 + 14 * float(ci), 490, 30 + 14 * float(ci), c.c, 3);
        text(496, 26 + 14 * int(ci), c.name, black);
    }
    if (!stbi_write_png(out.c_str(), W, H, 3, img.data(), W * 3)) return 1;
    std::printf("wrote %s\n", out.c_str());
    return 0;
}
