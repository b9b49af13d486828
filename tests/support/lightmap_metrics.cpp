#include "support/lightmap_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace q3 {

namespace {

double sampleLuma(const Bsp& b, int page, float s, float t) {
    if (page < 0 || size_t(page) >= b.lightmapPageCount()) return -1;
    const int P = b.lightmapPageSize;
    const uint8_t* px = b.lightmaps.data() + size_t(page) * b.lightmapPageBytes();
    float fx = s * float(P) - 0.5f, fy = t * float(P) - 0.5f;
    int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    float tx = fx - float(x0), ty = fy - float(y0);
    auto luma = [&](int x, int y) {
        x = std::clamp(x, 0, P - 1);
        y = std::clamp(y, 0, P - 1);
        const uint8_t* p = px + (size_t(y) * size_t(P) + size_t(x)) * 3;
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    return (luma(x0, y0) * (1 - tx) + luma(x0 + 1, y0) * tx) * (1 - ty) +
           (luma(x0, y0 + 1) * (1 - tx) + luma(x0 + 1, y0 + 1) * tx) * ty;
}

}  // namespace

LightmapAgreement compareLightmaps(const Bsp& a, const Bsp& b) {
    if (a.surfaces.size() != b.surfaces.size() || a.drawVerts.size() != b.drawVerts.size())
        throw std::runtime_error("the two BSPs do not have the same surfaces");
    LightmapAgreement r;
    for (size_t i = 0; i < a.surfaces.size(); ++i) {
        const BspSurface &sa = a.surfaces[i], &sb = b.surfaces[i];
        if (sa.lightmapNum < 0 || sb.lightmapNum < 0) continue;
        if (sa.shaderNum >= 0 && size_t(sa.shaderNum) < a.shaders.size() &&
            (a.shaders[size_t(sa.shaderNum)].surfaceFlags & flags::SurfNoDraw))
            continue;
        for (int v = 0; v < sa.numVerts; ++v) {
            const BspDrawVert &va = a.drawVerts[size_t(sa.firstVert + v)], &vb = b.drawVerts[size_t(sb.firstVert + v)];
            double la = sampleLuma(a, sa.lightmapNum, va.lightmap[0], va.lightmap[1]);
            double lb = sampleLuma(b, sb.lightmapNum, vb.lightmap[0], vb.lightmap[1]);
            if (la < 0 || lb < 0 || (la <= 2 && lb <= 2)) continue;
            r.ref.push_back(la);
            r.relit.push_back(lb);
            r.surface.push_back(uint32_t(i));
            r.vertex.push_back(uint32_t(sa.firstVert + v));
        }
    }
    size_t n = r.ref.size();
    r.vertices = n;
    if (n == 0) return r;
    for (size_t i = 0; i < n; ++i) {
        r.meanRef += r.ref[i];
        r.meanRelit += r.relit[i];
    }
    r.meanRef /= double(n);
    r.meanRelit /= double(n);
    double sab = 0, saa = 0, sbb = 0;
    size_t within = 0;
    std::vector<double> ratios;
    ratios.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        double da = r.ref[i] - r.meanRef, db = r.relit[i] - r.meanRelit;
        sab += da * db;
        saa += da * da;
        sbb += db * db;
        ratios.push_back(r.relit[i] / std::max(r.ref[i], 1e-6));
        if (std::fabs(r.relit[i] - r.ref[i]) <= 0.25 * r.ref[i]) ++within;
    }
    std::sort(ratios.begin(), ratios.end());
    r.pearson = saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
    r.within25 = double(within) / double(n);
    r.medianRatio = ratios[n / 2];
    return r;
}

LightingStats lightingStats(const Bsp& bsp) {
    LightingStats st;
    auto luma = [](double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
    st.pages = bsp.lightmapPageCount();
    size_t texels = bsp.lightmaps.size() / 3;
    for (size_t i = 0; i < texels; ++i) {
        const uint8_t* p = &bsp.lightmaps[i * 3];
        st.meanR += p[0];
        st.meanG += p[1];
        st.meanB += p[2];
        uint8_t m = std::max({p[0], p[1], p[2]});
        st.saturated += m >= 254;
        st.black += m <= 2;
    }
    if (texels) {
        st.meanR /= double(texels);
        st.meanG /= double(texels);
        st.meanB /= double(texels);
        st.saturated /= double(texels);
        st.black /= double(texels);
    }
    for (const BspDrawVert& v : bsp.drawVerts) st.vertexLuminance += luma(v.color[0], v.color[1], v.color[2]);
    if (!bsp.drawVerts.empty()) st.vertexLuminance /= double(bsp.drawVerts.size());
    size_t points = bsp.lightGrid.size() / 8;
    for (size_t i = 0; i < points; ++i) {
        const uint8_t* g = &bsp.lightGrid[i * 8];
        st.gridAmbient += luma(g[0], g[1], g[2]);
        st.gridDirected += luma(g[3], g[4], g[5]);
    }
    if (points) {
        st.gridAmbient /= double(points);
        st.gridDirected /= double(points);
    }
    return st;
}

}  // namespace q3
