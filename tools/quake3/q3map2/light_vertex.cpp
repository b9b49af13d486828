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
        // Each vertex is sampled at itself pushed off along its normal (and
        // out of solid); q3map2 samples it where it lies and retries a dark
        // one on a lattice around it (docs/models.md). With -areavertex it
        // stands for the part of its triangles nearer to it than to their other corners: it
        // is sampled at the middle of that part (barycentric 11/18, 7/36,
        // 7/36) of its largest two triangles, with the normal interpolated
        // there, and the samples are averaged by triangle area (a vertex in
        // no triangle is sampled at itself).
        const BspDrawVert* dv = &bsp.drawVerts[size_t(s.firstVert)];
        auto normalAt = [&](int k) {
            glm::vec3 n(dv[k].normal.x, dv[k].normal.y, dv[k].normal.z);
            if (glm::length(n) < 0.5f) n = ss.planeNormal;
            return glm::normalize(n);
        };
        auto place = [&](SurfaceSample& smp, const glm::vec3& at, const glm::vec3& n) {
            smp.normal = n;
            for (float push : {1.0f, 2.0f, 4.0f, 8.0f}) {
                smp.origin = at + smp.normal * push;
                float p[3] = {smp.origin.x, smp.origin.y, smp.origin.z};
                smp.cluster = tree.clusterForPoint(p, 0.125f);
                if (smp.cluster >= 0) break;
            }
        };
        struct Tri {
            int k[3];
            float area;
        };
        std::vector<std::vector<Tri>> around(size_t(s.numVerts));
        if (opt.areaVertex)
            for (int t = 0; t + 2 < s.numIndexes; t += 3) {
                const int32_t* idx = &bsp.drawIndexes[size_t(s.firstIndex + t)];
                if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0 || idx[0] >= s.numVerts || idx[1] >= s.numVerts ||
                    idx[2] >= s.numVerts)
                    continue;
                auto pos = [&](int k) { return glm::vec3(dv[k].xyz.x, dv[k].xyz.y, dv[k].xyz.z); };
                float area = 0.5f * glm::length(glm::cross(pos(idx[1]) - pos(idx[0]), pos(idx[2]) - pos(idx[0])));
                if (!(area > 1e-4f)) continue;
                for (int c = 0; c < 3; ++c)
                    around[size_t(idx[c])].push_back(Tri{{idx[c], idx[(c + 1) % 3], idx[(c + 2) % 3]}, area});
            }
        std::vector<SurfaceSample> samples;
        std::vector<std::pair<int, float>> owner;  // per sample: its vertex and weight
        glm::vec3 mins(1e30f), maxs(-1e30f);
        std::vector<int> clusters;
        auto keep = [&](const SurfaceSample& smp, int k, float w) {
            samples.push_back(smp);
            owner.emplace_back(k, w);
            if (smp.cluster >= 0) {
                mins = glm::min(mins, smp.origin);
                maxs = glm::max(maxs, smp.origin);
                clusters.push_back(smp.cluster);
            }
        };
        for (int k = 0; k < s.numVerts; ++k) {
            std::vector<Tri>& tris = around[size_t(k)];
            std::sort(tris.begin(), tris.end(), [](const Tri& a, const Tri& b) { return a.area > b.area; });
            int placed = 0;
            for (size_t t = 0; t < tris.size() && t < 2; ++t) {
                const Tri& tr = tris[t];
                const float w[3] = {11.0f / 18.0f, 7.0f / 36.0f, 7.0f / 36.0f};
                glm::vec3 at(0), n(0);
                for (int c = 0; c < 3; ++c) {
                    const BspDrawVert& v = dv[tr.k[c]];
                    at += glm::vec3(v.xyz.x, v.xyz.y, v.xyz.z) * w[c];
                    n += normalAt(tr.k[c]) * w[c];
                }
                SurfaceSample smp;
                place(smp, at, glm::length(n) > 1e-6f ? glm::normalize(n) : normalAt(k));
                if (smp.cluster < 0) continue;
                keep(smp, k, tr.area);
                ++placed;
            }
            if (placed == 0) {
                SurfaceSample smp;
                place(smp, glm::vec3(dv[k].xyz.x, dv[k].xyz.y, dv[k].xyz.z), normalAt(k));
                keep(smp, k, 1.0f);
            }
        }
        std::sort(clusters.begin(), clusters.end());
        clusters.erase(std::unique(clusters.begin(), clusters.end()), clusters.end());
        std::vector<SampleLight> sampleLight(samples.size());
        if (!clusters.empty()) {
            SampleFlags flags;
            flags.receiveShadows = ss.receiveShadows;
            flags.twoSided = ss.shader && ss.shader->twoSided;
            flags.forceSunlight = ss.shader && ss.shader->forceSunlight;
            flags.bumped = ss.bumped && !vertexes.basis[0].empty();
            flags.texS = ss.texS;
            flags.texT = ss.texT;
            illum.illuminate(samples, flags, illum.candidates(mins, maxs, clusters), sampleLight);
        }
        // Each vertex: its samples' area-weighted mean.
        std::vector<SampleLight> out(size_t(s.numVerts));
        std::vector<float> weight(size_t(s.numVerts), 0.0f);
        for (size_t j = 0; j < samples.size(); ++j) {
            const auto [k, w] = owner[j];
            out[size_t(k)] += sampleLight[j] * w;
            weight[size_t(k)] += w;
        }
        for (int k = 0; k < s.numVerts; ++k)
            if (weight[size_t(k)] > 0) out[size_t(k)] = out[size_t(k)] / weight[size_t(k)];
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
