// Compares the lightmaps of two BSPs of the same map (for example a shipped
// BSP and the same map relit): each BSP's own lump 14 is sampled bilinearly
// at each lightmapped drawvert's lightmap st, and the Rec. 709 luminance of
// the bytes is compared over vertices where either value exceeds 2.
//
//   lightmap_compare reference.bsp relit.bsp [-bins | -ratios | -black N | -worst N | -shaders N | -png prefix] [-page 512]
//
// -page N: the pages' side (the game's: 512 for tenebrae and qfusion).
// -shaders N lists the N shaders whose vertices differ most in summed light
// (count, mean reference, mean relit), the quickest way to see which kind of
// surface or surface light two light stages treat differently.
#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "bsp/bsp_file.h"
#include "support/lightmap_metrics.h"

using namespace q3;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: lightmap_compare reference.bsp relit.bsp [-bins | -worst N | -shaders N | -png prefix]\n");
        return 2;
    }
    // Read without the semantic checks: upstream q3map2 writes the odd
    // non-finite lightmap origin that only this tool would trip over.
    auto load = [](const char* path) {
        std::ifstream f(path, std::ios::binary);
        std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
        return parseBsp(bytes, path, false);
    };
    Bsp a = load(argv[1]), b = load(argv[2]);
    for (int i = 3; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "-page") a.lightmapPageSize = b.lightmapPageSize = std::atoi(argv[i + 1]);
    if (a.surfaces.size() != b.surfaces.size() || a.drawVerts.size() != b.drawVerts.size()) {
        std::fprintf(stderr, "the two BSPs do not have the same surfaces\n");
        return 1;
    }
    LightmapAgreement m = compareLightmaps(a, b);
    const std::vector<double>& ra = m.ref;
    const std::vector<double>& rb = m.relit;
    size_t n = m.vertices;
    std::printf("vertices %zu  pearson %.3f  within25%% %.1f%%  median_ratio %.3f  mean_ref %.1f  mean_relit %.1f\n", n,
                m.pearson, 100.0 * m.within25, m.medianRatio, m.meanRef, m.meanRelit);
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
    if (argc >= 4 && std::string(argv[3]) == "-ratios") {
        // Where the median ratio comes from: the spread of relit/ref, and how
        // many vertices are black (or all but) in the reference.
        std::vector<double> ratios;
        size_t black = 0, faint = 0;
        for (size_t i = 0; i < n; ++i) {
            ratios.push_back(rb[i] / std::max(ra[i], 1e-6));
            black += ra[i] == 0;
            faint += ra[i] > 0 && ra[i] <= 2;
        }
        std::sort(ratios.begin(), ratios.end());
        std::printf("  reference black %zu, faint (0..2] %zu\n", black, faint);
        for (int q : {10, 25, 40, 45, 50, 55, 60, 75, 90})
            std::printf("  p%-2d ratio %.3f\n", q, ratios[std::min(n - 1, n * size_t(q) / 100)]);
    }
    if (argc >= 5 && std::string(argv[3]) == "-black") {
        // Shaders of the vertices black in one BSP and lit in the other.
        std::map<std::string, std::pair<size_t, size_t>> byShader;
        for (size_t i = 0; i < n; ++i) {
            if (ra[i] != 0 && rb[i] != 0) continue;
            auto& c = byShader[a.shaders[size_t(a.surfaces[m.surface[i]].shaderNum)].nameString()];
            (ra[i] == 0 ? c.first : c.second)++;
        }
        std::vector<std::pair<std::string, std::pair<size_t, size_t>>> rows(byShader.begin(), byShader.end());
        std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
            return x.second.first + x.second.second > y.second.first + y.second.second;
        });
        for (size_t k = 0; k < std::min<size_t>(rows.size(), size_t(std::atoi(argv[4]))); ++k)
            std::printf("  %-48s black in reference %6zu, in relit %6zu\n", rows[k].first.c_str(),
                        rows[k].second.first, rows[k].second.second);
    }
    if (argc >= 5 && std::string(argv[3]) == "-worst") {
        std::vector<size_t> idx(n);
        for (size_t i = 0; i < n; ++i) idx[i] = i;
        std::sort(idx.begin(), idx.end(), [&](size_t x, size_t y) {
            return std::fabs(rb[x] - ra[x]) > std::fabs(rb[y] - ra[y]);
        });
        for (size_t k = 0; k < std::min<size_t>(idx.size(), size_t(std::atoi(argv[4]))); ++k) {
            size_t i = idx[k];
            const BspDrawVert& v = a.drawVerts[m.vertex[i]];
            const BspSurface& s = a.surfaces[m.surface[i]];
            std::printf("  surf %5u %-40s at (%7.1f %7.1f %7.1f) n(%.2f %.2f %.2f) ref %6.1f relit %6.1f\n", m.surface[i],
                        a.shaders[size_t(s.shaderNum)].nameString().c_str(), double(v.xyz.x), double(v.xyz.y),
                        double(v.xyz.z), double(v.normal.x), double(v.normal.y), double(v.normal.z), ra[i], rb[i]);
        }
    }
    if (argc >= 5 && std::string(argv[3]) == "-shaders") {
        struct Sums {
            size_t count = 0;
            double ref = 0, relit = 0;
        };
        std::map<std::string, Sums> byShader;
        for (size_t i = 0; i < n; ++i) {
            Sums& sums = byShader[a.shaders[size_t(a.surfaces[m.surface[i]].shaderNum)].nameString()];
            ++sums.count;
            sums.ref += ra[i];
            sums.relit += rb[i];
        }
        std::vector<std::pair<std::string, Sums>> rows(byShader.begin(), byShader.end());
        std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
            return std::fabs(x.second.relit - x.second.ref) > std::fabs(y.second.relit - y.second.ref);
        });
        for (size_t k = 0; k < std::min<size_t>(rows.size(), size_t(std::atoi(argv[4]))); ++k) {
            const Sums& sums = rows[k].second;
            std::printf("  %-48s %6zu vertices  ref %6.1f  relit %6.1f\n", rows[k].first.c_str(), sums.count,
                        sums.ref / double(sums.count), sums.relit / double(sums.count));
        }
    }
    if (argc >= 5 && std::string(argv[3]) == "-png") {
        for (size_t p = 0; p < b.lightmapPageCount(); ++p) {
            std::string name = std::string(argv[4]) + std::to_string(p) + ".png";
            const int P = b.lightmapPageSize;
            stbi_write_png(name.c_str(), P, P, 3, b.lightmaps.data() + p * b.lightmapPageBytes(), P * 3);
        }
    }
    return 0;
}
