#include "radiosity_gather.h"

#include "bsp/surface_triangles.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "rnm_basis.h"

namespace q3 {

namespace {

// Raw lightmap r's luxels take `field` (one value per patch) interpolated
// bilinearly between the centres of its own cells; `out` gets one value per
// luxel (zero where none is mapped).
void interpolateCells(const std::vector<glm::vec3>& field, const RawLightmap& raw,
                      const PatchSet::RawCells& cells, std::vector<glm::vec3>& out) {
    out.assign(raw.luxelCount(), glm::vec3(0));
    const float n = float(cells.size);
    auto cellLight = [&](int cx, int cy, glm::vec3& light) {
        if (cx < 0 || cy < 0 || cx >= cells.cellsX || cy >= cells.cellsY) return false;
        int32_t p = cells.patchOfCell[size_t(cy) * size_t(cells.cellsX) + size_t(cx)];
        if (p < 0) return false;
        light = field[size_t(p)];
        return true;
    };
    for (size_t i = 0; i < raw.luxelCount(); ++i) {
        if (raw.luxelTri[i] < 0 || raw.samples[i].cluster < 0) continue;
        int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
        // Cell c's centre is at luxel (c + 0.5) n - 0.5.
        float fx = (float(x) + 0.5f) / n - 0.5f, fy = (float(y) + 0.5f) / n - 0.5f;
        int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        float tx = fx - float(x0), ty = fy - float(y0);
        glm::vec3 sum(0), light;
        float weight = 0;
        const float w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
        const int dx[4] = {0, 1, 0, 1}, dy[4] = {0, 0, 1, 1};
        for (int k = 0; k < 4; ++k)
            if (w[k] > 0 && cellLight(x0 + dx[k], y0 + dy[k], light)) {
                sum += light * w[k];
                weight += w[k];
            }
        if (weight <= 0 && cellLight(x / cells.size, y / cells.size, light)) {
            sum = light;
            weight = 1;
        }
        if (weight > 0) out[i] = sum / weight;
    }
}

}  // namespace

void gatherToLuxels(const PatchSet& set, const std::vector<glm::vec3>& patchLight, const LightmapLayout& layout,
                    std::vector<LuxelStore>& stores) {
    for (size_t r = 0; r < layout.raws.size(); ++r)
        interpolateCells(patchLight, layout.raws[r], set.raws[r], stores[r].indirect);
}

void gatherBasisToLuxels(const PatchSet& set, const Transfers& t, const std::vector<glm::vec3>& patchLight,
                         const std::vector<glm::vec3>& exitance, const LightmapLayout& layout,
                         std::vector<LuxelStore>& stores) {
    std::array<std::vector<glm::vec3>, 3> field;
    for (auto& f : field) f.assign(set.patches.size(), glm::vec3(0));
    std::vector<uint8_t> done(set.patches.size(), 0);
    for (size_t r = 0; r < layout.raws.size(); ++r) {
        const RawLightmap& raw = layout.raws[r];
        if (!stores[r].bumped()) continue;
        for (int32_t p : set.raws[r].patchOfCell) {
            if (p < 0 || done[size_t(p)]) continue;
            done[size_t(p)] = 1;
            const Patch& rp = set.patches[size_t(p)];
            const RnmBasis frame = rnmWorldBasis(rp.normal, raw.flags.texS,
                                                 glm::dot(rp.normal, glm::cross(raw.flags.texS, raw.flags.texT)) < 0);
            // Each sender's light along the direction it comes from; then
            // scaled so the flat total is the solver's (its weights hold the
            // receiver's cosine already).
            glm::vec3 flat(0), basis[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
            for (uint64_t k = t.first[size_t(p)]; k < t.first[size_t(p) + 1]; ++k) {
                const Patch& sp = set.patches[t.sender[k]];
                glm::vec3 d = sp.origin - rp.origin;
                float len = glm::length(d);
                if (!(len > 0)) continue;
                d /= len;
                glm::vec3 c = exitance[t.sender[k]] * t.weight[k];
                flat += c;
                addToBasis(frame, rp.normal, d, c, std::max(0.1f, std::fabs(glm::dot(rp.normal, d))), basis);
            }
            const glm::vec3& want = patchLight[size_t(p)];
            for (int b = 0; b < 3; ++b)
                for (int c = 0; c < 3; ++c)
                    field[size_t(b)][size_t(p)][c] = flat[c] > 0 ? basis[b][c] * (want[c] / flat[c]) : want[c];
        }
    }
    for (size_t r = 0; r < layout.raws.size(); ++r) {
        if (!stores[r].bumped()) continue;
        for (size_t b = 0; b < 3; ++b) interpolateCells(field[b], layout.raws[r], set.raws[r], stores[r].basisIndirect[b]);
    }
}

void gatherToVertexes(const PatchSet& set, const std::vector<glm::vec3>& patchLight, const Bsp& bsp,
                      const std::vector<SurfaceSettings>& settings, VertexStore& vertexes) {
    vertexes.indirect.assign(bsp.drawVerts.size(), glm::vec3(0));
    std::vector<float> weight(bsp.drawVerts.size(), 0.0f);
    for (size_t si = 0; si < bsp.surfaces.size(); ++si) {
        int32_t first = set.firstTrianglePatch[si];
        if (first < 0 || settings[si].lighting != SurfaceLighting::Vertex) continue;
        const BspSurface& s = bsp.surfaces[si];
        forEachIndexedTriangle(bsp, s, [&](const SurfaceTriangle& t) {
            const size_t patch = size_t(first) + t.number;
            const Patch& p = set.patches[patch];
            for (int c = 0; c < 3; ++c) {
                size_t v = size_t(s.firstVert + t.index[c]);
                vertexes.indirect[v] += patchLight[patch] * p.area;
                weight[v] += p.area;
            }
        });
    }
    for (size_t v = 0; v < weight.size(); ++v)
        if (weight[v] > 0) vertexes.indirect[v] /= weight[v];
}

glm::vec3 gatherAtPoint(const PatchSet& set, const std::vector<glm::vec3>& exitance, const LightmapLayout& layout,
                        const Bsp& bsp, const TraceScene& scene, const std::vector<glm::vec3>& directions,
                        const glm::vec3& point, std::array<glm::vec3, 6>* cube) {
    std::vector<Ray> rays(directions.size());
    std::vector<Hit> hits(directions.size());
    for (size_t k = 0; k < directions.size(); ++k) {
        rays[k] = Ray{};
        rays[k].origin = point;
        rays[k].dir = directions[k];
        rays[k].tmax = 65536.0f;
    }
    scene.closestHitBatch(rays, TraceSet::Opaque, hits);
    glm::vec3 sum(0);
    std::array<glm::vec3, 6> faces{};
    for (size_t k = 0; k < hits.size(); ++k) {
        if (!hits[k].hit) continue;
        int32_t p = patchAt(set, layout, bsp, scene.geometry(), hits[k].triangle, point + directions[k] * hits[k].t);
        if (p < 0 || glm::dot(directions[k], set.patches[size_t(p)].normal) >= 0) continue;
        const glm::vec3& m = exitance[size_t(p)];
        sum += m;
        if (cube)
            for (int a = 0; a < 3; ++a) {
                float t = directions[k][a];
                faces[size_t(2 * a + (t < 0 ? 1 : 0))] += m * std::fabs(t);
            }
    }
    const float n = float(std::max<size_t>(1, directions.size()));
    if (cube)
        for (size_t f = 0; f < 6; ++f) (*cube)[f] = faces[f] * (4.0f / n);
    return sum / n;
}

}  // namespace q3
