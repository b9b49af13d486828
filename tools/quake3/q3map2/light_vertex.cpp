#include "light_vertex.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace q3 {

bool vertexLightWanted(const SurfaceSettings& ss) {
    return ss.lighting != SurfaceLighting::None && !(ss.shader && ss.shader->noVertexLight);
}

void lightVertexesDirect(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const Illuminator& illum,
                         const BspTree& tree, const LightOptions& opt, ThreadPool& pool, VertexStore& vertexes,
                         VertexLightStats* stats) {
    std::atomic<size_t> lit{0};
    if (opt.noVertex) return;
    pool.forEach(bsp.surfaces.size(), [&](size_t si, unsigned) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (!vertexLightWanted(ss) || ss.lighting != SurfaceLighting::Vertex) return;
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
            flags.bumped = ss.bumped && !vertexes.basis[0].empty();
            flags.texS = ss.texS;
            flags.texT = ss.texT;
            illum.illuminate(samples, flags, illum.candidates(mins, maxs, clusters), out);
        }
        for (int k = 0; k < s.numVerts; ++k) vertexes.direct[size_t(s.firstVert + k)] = out[size_t(k)].color;
        if (ss.bumped && !vertexes.basis[0].empty())
            for (int k = 0; k < s.numVerts; ++k)
                for (size_t b = 0; b < 3; ++b) vertexes.basis[b][size_t(s.firstVert + k)] = out[size_t(k)].basis[b];
        lit += size_t(s.numVerts);
    }, 16);
    if (stats) stats->litVertexes = lit;
}

void encodeVertexColors(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                        const VertexStore& vertexes, const LightOptions& opt, const ColorConversion& cc) {
    for (size_t si = 0; si < bsp.surfaces.size(); ++si) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (!vertexLightWanted(ss)) continue;
        if (ss.lighting == SurfaceLighting::Lightmap && layout.surfaceRaw[si] < 0) continue;
        if (ss.lighting == SurfaceLighting::Vertex && opt.noVertex) {
            if (opt.constantVertexLight) {
                uint8_t v = uint8_t(std::clamp(*opt.constantVertexLight * 255.0f, 0.0f, 255.0f));
                for (int k = 0; k < s.numVerts; ++k)
                    for (int c = 0; c < 3; ++c) bsp.drawVerts[size_t(s.firstVert + k)].color[c] = v;
            }
            continue;
        }
        float scale = (ss.shader ? ss.shader->vertexScale : 1.0f) * opt.vertexScale;
        for (int k = 0; k < s.numVerts; ++k) {
            auto b = colorToBytes(vertexes.light[size_t(s.firstVert + k)], scale, cc);
            BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert + k)];
            dv.color[0] = b[0];
            dv.color[1] = b[1];
            dv.color[2] = b[2];
        }
    }
}

}  // namespace q3
