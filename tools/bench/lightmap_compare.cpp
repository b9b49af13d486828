// Compares the lightmaps of two BSPs of the same map (for example a shipped
// BSP and the same map relit): each BSP's own lump 14 is sampled bilinearly
// at each lightmapped drawvert's lightmap st, and the Rec. 709 luminance of
// the bytes is compared over vertices where either value exceeds 2.
//
//   lightmap_compare reference.bsp relit.bsp [-png prefix]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "bsp/bsp_file.h"

using namespace q3;

namespace {

// Luminance at st on the page, or -1 when the surface has no internal page.
double sampleLuma(const Bsp& b, int page, float s, float t) {
    if (page < 0 || size_t(page) >= b.lightmapPageCount()) return -1;
    const uint8_t* px = b.lightmaps.data() + size_t(page) * kLightmapPageBytes;
    float fx = s * 128 - 0.5f, fy = t * 128 - 0.5f;
    int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    float tx = fx - float(x0), ty = fy - float(y0);
    auto luma = [&](int x, int y) {
        x = std::clamp(x, 0, 127);
        y = std::clamp(y, 0, 127);
        const uint8_t* p = px + (size_t(y) * 128 + size_t(x)) * 3;
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    return (luma(x0, y0) * (1 - tx) + luma(x0 + 1, y0) * tx) * (1 - ty) + (luma(x0, y0 + 1) * (1 - tx) + luma(x0 + 1, y0 + 1) * tx) * ty;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: lightmap_compare reference.bsp relit.bsp [-png prefix]\n");
        return 2;
    }
    Bsp a = readBspFile(argv[1]), b = readBspFile(argv[2]);
    if (a.surfaces.size() != b.surfaces.size() || a.drawVerts.size() != b.drawVerts.size()) {
        std::fprintf(stderr, "the two BSPs do not have the same surfaces\n");
        return 1;
    }
    std::vector<double> ra, rb;
    for (size_t i = 0; i < a.surfaces.size(); ++i) {
        const BspSurface &sa = a.surfaces[i], &sb = b.surfaces[i];
        if (sa.lightmapNum < 0 || sb.lightmapNum < 0) continue;
        for (int v = 0; v < sa.numVerts; ++v) {
            const BspDrawVert &va = a.drawVerts[size_t(sa.firstVert + v)], &vb = b.drawVerts[size_t(sb.firstVert + v)];
            double la = sampleLuma(a, sa.lightmapNum, va.lightmap[0], va.lightmap[1]);
            double lb = sampleLuma(b, sb.lightmapNum, vb.lightmap[0], vb.lightmap[1]);
            if (la < 0 || lb < 0 || (la <= 2 && lb <= 2)) continue;
            ra.push_back(la);
            rb.push_back(lb);
        }
    }
    size_t n = ra.size();
    double ma = 0, mb = 0;
    for (size_t i = 0; i < n; ++i) {
        ma += ra[i];
        mb += rb[i];
    }
    ma /= double(std::max<size_t>(1, n));
    mb /= double(std::max<size_t>(1, n));
    double sab = 0, saa = 0, sbb = 0;
    size_t within = 0;
    std::vector<double> ratios;
    for (size_t i = 0; i < n; ++i) {
        sab += (ra[i] - ma) * (rb[i] - mb);
        saa += (ra[i] - ma) * (ra[i] - ma);
        sbb += (rb[i] - mb) * (rb[i] - mb);
        double ratio = rb[i] / std::max(ra[i], 1e-6);
        ratios.push_back(ratio);
        if (std::fabs(rb[i] - ra[i]) <= 0.25 * ra[i]) ++within;
    }
    std::sort(ratios.begin(), ratios.end());
    double pearson = (saa > 0 && sbb > 0) ? sab / std::sqrt(saa * sbb) : 0;
    double median = ratios.empty() ? 0 : ratios[ratios.size() / 2];
    std::printf("vertices %zu  pearson %.3f  within25%% %.1f%%  median_ratio %.3f  mean_ref %.1f  mean_relit %.1f\n", n,
                pearson, n ? 100.0 * double(within) / double(n) : 0.0, median, ma, mb);
    if (argc >= 4 && std::string(argv[3]) == "-bins") {
        // Mean relit value per band of reference values, to see systematic bias.
        const double edges[] = {0, 16, 32, 48, 64, 80, 96, 128, 160, 192, 224, 256};
        for (size_t k = 0; k + 1 < std::size(edges); ++k) {
            double sum = 0;
            size_t cnt = 0;
            for (size_t i = 0; i < n; ++i)
                if (ra[i] >= edges[k] && ra[i] < edges[k + 1]) {
                    sum += rb[i];
                    ++cnt;
                }
            std::printf("  ref %3.0f..%3.0f: %6zu vertices, relit mean %.1f\n", edges[k], edges[k + 1], cnt,
                        cnt ? sum / double(cnt) : 0.0);
        }
    }
    if (argc >= 5 && std::string(argv[3]) == "-png") {
        for (size_t p = 0; p < b.lightmapPageCount(); ++p) {
            std::string name = std::string(argv[4]) + std::to_string(p) + ".png";
            stbi_write_png(name.c_str(), 128, 128, 3, b.lightmaps.data() + p * kLightmapPageBytes, 128 * 3);
        }
    }
    return 0;
}
