#include "light_vertex.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace q3 {

namespace {

glm::vec3 sampleStore(const LuxelStore& st, glm::vec2 p) {
    float fx = std::clamp(p.x, 0.0f, float(st.width - 1)), fy = std::clamp(p.y, 0.0f, float(st.height - 1));
    int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, st.width - 1), y1 = std::min(y0 + 1, st.height - 1);
    float tx = fx - float(x0), ty = fy - float(y0);
    auto at = [&](int x, int y) { return st.light[size_t(y) * size_t(st.width) + size_t(x)]; };
    return (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) + (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
}

}  // namespace

std::vector<glm::vec3> illuminateVertexes(Bsp& bsp, const std::vector<SurfaceSettings>& settings,
                                          const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                                          const Illuminator& illum, const BspTree& tree, const glm::vec3& ambient,
                                          const glm::vec3& minVertexLight, const LightOptions& opt,
                                          const ColorConversion& cc, ThreadPool& pool, VertexLightStats* stats) {
    std::vector<glm::vec3> light(bsp.drawVerts.size(), glm::vec3(0));
    std::atomic<size_t> lit{0}, fromLightmap{0};
    pool.forEach(bsp.surfaces.size(), [&](size_t si, unsigned) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (ss.lighting == SurfaceLighting::None || (ss.shader && ss.shader->noVertexLight)) return;
        float scale = (ss.shader ? ss.shader->vertexScale : 1.0f) * opt.vertexScale;
        if (ss.lighting == SurfaceLighting::Lightmap) {
            int r = layout.surfaceRaw[si];
            if (r < 0) return;
            for (int v = 0; v < s.numVerts; ++v) {
                glm::vec3 c = sampleStore(stores[size_t(r)], layout.raws[size_t(r)].vertexLuxel(bsp, uint32_t(si), v));
                light[size_t(s.firstVert + v)] = c;
                BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert + v)];
                auto b = colorToBytes(c, scale, cc);
                dv.color[0] = b[0];
                dv.color[1] = b[1];
                dv.color[2] = b[2];
            }
            fromLightmap += size_t(s.numVerts);
            return;
        }
        if (opt.noVertex) {
            if (opt.constantVertexLight) {
                uint8_t v = uint8_t(std::clamp(*opt.constantVertexLight * 255.0f, 0.0f, 255.0f));
                for (int k = 0; k < s.numVerts; ++k)
                    for (int c = 0; c < 3; ++c) bsp.drawVerts[size_t(s.firstVert + k)].color[c] = v;
            }
            return;
        }
        std::vector<SurfaceSample> samples(size_t(s.numVerts));
        glm::vec3 mins(1e30f), maxs(-1e30f);
        std::vector<int> clusters;
        for (int k = 0; k < s.numVerts; ++k) {
            const BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert + k)];
            glm::vec3 n(dv.normal.x, dv.normal.y, dv.normal.z);
            if (glm::length(n) < 0.5f) n = ss.planeNormal;
            SurfaceSample& smp = samples[size_t(k)];
            smp.normal = glm::normalize(n);
            for (float push : {1.0f, 2.0f, 4.0f, 8.0f}) {
                smp.origin = glm::vec3(dv.xyz.x, dv.xyz.y, dv.xyz.z) + smp.normal * push;
                float p[3] = {smp.origin.x, smp.origin.y, smp.origin.z};
                smp.cluster = tree.clusterForPoint(p, 0.125f);
                if (smp.cluster >= 0) break;
            }
            if (smp.cluster >= 0) {
                mins = glm::min(mins, smp.origin);
                maxs = glm::max(maxs, smp.origin);
                clusters.push_back(smp.cluster);
            }
        }
        std::sort(clusters.begin(), clusters.end());
        clusters.erase(std::unique(clusters.begin(), clusters.end()), clusters.end());
        std::vector<SampleLight> out(samples.size());
        if (!clusters.empty()) {
            SampleFlags flags;
            flags.receiveShadows = ss.receiveShadows;
            flags.twoSided = ss.shader && ss.shader->twoSided;
            flags.forceSunlight = ss.shader && ss.shader->forceSunlight;
            illum.illuminate(samples, flags, illum.candidates(mins, maxs, clusters), out);
        }
        for (int k = 0; k < s.numVerts; ++k) {
            glm::vec3 c = glm::max(out[size_t(k)].color + ambient, minVertexLight);
            light[size_t(s.firstVert + k)] = c;
            auto b = colorToBytes(c, scale, cc);
            BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert + k)];
            dv.color[0] = b[0];
            dv.color[1] = b[1];
            dv.color[2] = b[2];
        }
        lit += size_t(s.numVerts);
    }, 16);
    if (stats) {
        stats->litVertexes = lit;
        stats->lightmappedVertexes = fromLightmap;
    }
    return light;
}

}  // namespace q3
