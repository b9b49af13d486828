#include "vertex_approx.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "bsp/surface_triangles.h"

namespace q3 {

namespace {

struct Corner {
    glm::vec2 luxel;   // luxel coordinates in the raw lightmap
    glm::vec3 colour;  // the vertex light there
};

class Approximation {
public:
    Approximation(const RawLightmap& raw, const LuxelStore& store, int tolerance, const ColorConversion& cc)
        : raw_(raw), store_(store), tolerance_(tolerance), cc_(cc) {}

    // The luxel under `c` matches its vertex colour (an unmapped luxel
    // always does, as in q3map2).
    bool matches(const Corner& c) const {
        const int x = std::clamp(int(c.luxel.x), 0, raw_.width - 1), y = std::clamp(int(c.luxel.y), 0, raw_.height - 1);
        const size_t i = size_t(y) * size_t(raw_.width) + size_t(x);
        if (raw_.samples[i].cluster < 0) return true;
        const auto a = colorToBytes(store_.light[i], 1.0f, cc_), b = colorToBytes(c.colour, 1.0f, cc_);
        for (int k = 0; k < 3; ++k)
            if (std::abs(int(a[size_t(k)]) - int(b[size_t(k)])) > tolerance_) return false;
        return true;
    }

    // A triangle passes when its corners do and, while its longest edge is
    // a luxel or more, the edge's middle does and both halves pass.
    bool triangle(const Corner& a, const Corner& b, const Corner& c, int depth = 0) const {
        if (depth == 0 && (!matches(a) || !matches(b) || !matches(c))) return false;
        const Corner* v[3] = {&a, &b, &c};
        int longest = -1;
        float best = 0;
        for (int e = 0; e < 3; ++e) {
            const float l = glm::length(v[(e + 1) % 3]->luxel - v[e]->luxel);
            if (l > best) best = l, longest = e;
        }
        if (longest < 0 || best < 1.0f || depth > 24) return true;
        const Corner& p = *v[longest];
        const Corner& q = *v[(longest + 1) % 3];
        const Corner& r = *v[(longest + 2) % 3];
        const Corner mid{(p.luxel + q.luxel) * 0.5f, (p.colour + q.colour) * 0.5f};
        if (!matches(mid)) return false;
        return triangle(p, mid, r, depth + 1) && triangle(mid, q, r, depth + 1);
    }

private:
    const RawLightmap& raw_;
    const LuxelStore& store_;
    int tolerance_;
    const ColorConversion& cc_;
};

bool small(const Bsp& bsp, const BspSurface& s, int sampleSize) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (int k = 0; k < s.numVerts; ++k) {
        const Vec3f& p = bsp.drawVerts[size_t(s.firstVert + k)].xyz;
        lo = glm::min(lo, glm::vec3(p.x, p.y, p.z));
        hi = glm::max(hi, glm::vec3(p.x, p.y, p.z));
    }
    const glm::vec3 size = hi - lo;
    const float limit = 2.0f * float(sampleSize);
    return size.x <= limit && size.y <= limit && size.z <= limit;
}

bool rawApproximates(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const RawLightmap& raw,
                     const LuxelStore& store, const VertexStore& vertexes, int tolerance, const ColorConversion& cc) {
    if (raw.patch) return false;
    const Approximation test(raw, store, tolerance, cc);
    for (uint32_t si : raw.surfaces) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if ((ss.shader && ss.shader->noVertexLight) || small(bsp, s, ss.sampleSize)) continue;
        if (s.surfaceType != SurfacePlanar && s.surfaceType != SurfaceTriangles) return false;
        bool ok = true;
        forEachIndexedTriangle(bsp, s, [&](const SurfaceTriangle& t) {
            Corner c[3];
            for (int k = 0; k < 3; ++k)
                c[k] = {raw.vertexLuxel(bsp, si, t.index[k]), vertexes.light[size_t(s.firstVert + t.index[k])]};
            ok = test.triangle(c[0], c[1], c[2]);
            return ok;
        });
        if (!ok) return false;
    }
    return true;
}

}  // namespace

std::vector<uint8_t> approximatedLightmaps(const Bsp& bsp, const std::vector<SurfaceSettings>& settings,
                                           const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                                           const VertexStore& vertexes, int tolerance, const ColorConversion& cc) {
    std::vector<uint8_t> out(layout.raws.size(), 0);
    if (tolerance <= 0) return out;
    for (size_t r = 0; r < layout.raws.size(); ++r)
        out[r] = rawApproximates(bsp, settings, layout.raws[r], stores[r], vertexes, tolerance, cc) ? 1 : 0;
    return out;
}

}  // namespace q3
