#include "light_finish.h"

#include <algorithm>
#include <glm/common.hpp>

#include "light_dirt.h"
#include "light_floodlight.h"
#include "luxel_neighbours.h"

namespace q3 {

namespace {

// The store's finished light at luxel coordinates p, bilinear.
glm::vec3 sampleFinished(const LuxelStore& st, glm::vec2 p) {
    float fx = std::clamp(p.x, 0.0f, float(st.width - 1)), fy = std::clamp(p.y, 0.0f, float(st.height - 1));
    int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, st.width - 1), y1 = std::min(y0 + 1, st.height - 1);
    float tx = fx - float(x0), ty = fy - float(y0);
    auto at = [&](int x, int y) { return st.light[size_t(y) * size_t(st.width) + size_t(x)]; };
    return (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) + (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
}

// Luxels without light of their own, as q3map2 fills them: one next to a
// lit luxel (in solid, or just off the surface) takes the mean of its lit
// neighbours, so the engine's bilinear filter does not pull black into a
// surface's edge; the fill does not spread further. A luxel on the surface
// in solid and not next to a lit one gets the ambient light. One off the
// surface and not next to a lit one takes the mean of its neighbours that
// now have a value. With -dark ("dark lightmap seams") the first mean also
// counts the ambient light twice, so seams darken towards ambient; minlight
// still holds.
// What the seam fill did with each luxel (lit, filled from lit neighbours,
// mapped into solid, off the surface).
enum SeamState : uint8_t { Lit, Filled, Solid, Off };

std::vector<uint8_t> fillSeams(const RawLightmap& raw, LuxelStore& store, const std::vector<uint8_t>& lit,
                               const FinishContext& ctx) {
    const size_t n = store.size();
    const bool directional = store.directional(), bumped = store.bumped();
    const glm::vec3 fallback = glm::max(ctx.ambient, ctx.minLight);
    std::vector<uint8_t> state(n);
    for (size_t i = 0; i < n; ++i)
        state[i] = lit[i] ? Lit : (raw.patch || raw.luxelTri[i] >= 0) ? Solid : Off;
    // Averages the neighbours of i that `from` accepts into i.
    auto average = [&](size_t i, auto&& from, bool dark) {
        glm::vec3 sum(0), dsum(0), bsum[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
        int count = 0;
        forEachNeighbour(store.width, store.height, i, [&](size_t j, int dx, int dy) {
            if ((dx == 0 && dy == 0) || !from(j)) return;
            sum += store.light[j];
            if (directional) dsum += store.dir[j];
            if (bumped)
                for (size_t b = 0; b < 3; ++b) bsum[b] += store.basis[b][j];
            ++count;
        });
        if (count == 0) return false;
        auto mean = [&](const glm::vec3& v) {
            if (dark) return glm::max((v + 2.0f * ctx.ambient) / float(count + 2), ctx.minLight);
            return v / float(count);
        };
        store.light[i] = mean(sum);
        if (directional) store.dir[i] = dsum;
        if (bumped)
            for (size_t b = 0; b < 3; ++b) store.basis[b][i] = mean(bsum[b]);
        return true;
    };
    // Lit luxels are the only sources here, so the order does not matter.
    for (size_t i = 0; i < n; ++i)
        if (state[i] != Lit && average(i, [&](size_t j) { return state[j] == Lit; }, ctx.settings.dark)) state[i] = Filled;
    auto setFallback = [&](size_t i) {
        store.light[i] = fallback;
        if (bumped)
            for (size_t b = 0; b < 3; ++b) store.basis[b][i] = fallback;
    };
    for (size_t i = 0; i < n; ++i)
        if (state[i] == Solid) setFallback(i);
    // Off-surface luxels read the values above, not each other's.
    for (size_t i = 0; i < n; ++i)
        if (state[i] == Off && !average(i, [&](size_t j) { return state[j] != Off; }, false)) setFallback(i);
    return state;
}

// -debug and -border, over the finished luxels.
void debugMarks(const RawLightmap& raw, LuxelStore& store, const std::vector<uint8_t>& state,
                const DebugColourSettings& debug) {
    for (size_t i = 0; i < store.size(); ++i) {
        glm::vec3 c = store.light[i];
        if (debug.debug && state[i] != Lit)
            c = state[i] == Filled ? kDebugFilled : state[i] == Solid ? kDebugInSolid : kDebugUnmapped;
        const int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
        if (debug.border && state[i] == Lit && (x == 0 || y == 0 || x == raw.width - 1 || y == raw.height - 1))
            c = kDebugRed;
        store.light[i] = c;
        if (store.bumped())
            for (size_t b = 0; b < 3; ++b) store.basis[b][i] = c;
    }
}

}  // namespace

void finishLuxels(const RawLightmap& raw, size_t rawIndex, LuxelStore& store, const FinishContext& ctx) {
    const FinishSettings& opt = ctx.settings;
    const size_t n = raw.luxelCount();
    SampleTerms* kept = ctx.terms && rawIndex < ctx.terms->dirt.size() ? ctx.terms : nullptr;
    std::vector<float> ownDirt;
    const std::vector<float>* dirtOf = &ownDirt;
    if (opt.dirty && !(raw.shader && raw.shader->noDirty)) {
        std::vector<float>& dirt = kept ? kept->dirt[rawIndex] : ownDirt;
        if (!kept || !kept->haveDirt[rawIndex]) {
            dirt = dirtForSamples(raw.samples, ctx.scene, opt.dirt, uint64_t(rawIndex) * 0x9e3779b97f4a7c15ull);
            filterDirt(dirt, raw.width, raw.height, raw.samples);
            if (kept) kept->haveDirt[rawIndex] = 1;
        }
        dirtOf = &dirt;
    }
    const std::vector<float>& dirt = *dirtOf;
    std::vector<glm::vec3> ownFlood;
    const std::vector<glm::vec3>* floodOf = &ownFlood;
    if (ctx.floodlight) {
        std::vector<glm::vec3>& f = kept ? kept->flood[rawIndex] : ownFlood;
        if (!kept || !kept->haveFlood[rawIndex]) {
            f = floodlightForSamples(raw.samples, ctx.scene, *ctx.floodlight, ctx.solidAt);
            if (kept) kept->haveFlood[rawIndex] = 1;
        }
        floodOf = &f;
    }
    const std::vector<glm::vec3>& flood = *floodOf;
    // The finished light goes into the direct light's memory unless the
    // stages are kept for whoever reads them after the run.
    std::vector<glm::vec3> finished;
    if (ctx.keepStages) finished.assign(n, glm::vec3(0));
    std::vector<glm::vec3>& out = ctx.keepStages ? finished : store.direct;
    std::vector<uint8_t> valid(n, 0);  // lit luxels
    // The same terms for a value of raw light (flat, or one basis direction).
    const DebugColourSettings& debug = opt.debug;
    auto finishOne = [&](glm::vec3 c, size_t i) {
        // A debug fill takes the place of the light and the ambient.
        if (debug.fill != DebugFill::None) c = debugFillColour(debug.fill, raw, rawIndex, i);
        else c += ctx.ambient;
        if (!flood.empty()) c += flood[i];
        if (debug.normals) c = raw.samples[i].normal * 127.0f + 127.0f;
        if (!dirt.empty()) c *= opt.dirtDebug ? 0.0f : dirt[i];
        if (opt.dirtDebug && !dirt.empty()) c = glm::vec3(255.0f * dirt[i]);
        return glm::max(c, ctx.minLight);
    };
    for (size_t i = 0; i < n; ++i) {
        if (raw.samples[i].cluster < 0) continue;
        valid[i] = 1;
        out[i] = finishOne(lightToFinish(store, i, opt.bounceOnly), i);
    }
    if (store.bumped())
        for (size_t b = 0; b < 3; ++b) {
            std::vector<glm::vec3>& basis = store.basis[b];
            const std::vector<glm::vec3>& bounced = store.basisIndirect[b];
            for (size_t i = 0; i < n; ++i) {
                if (!valid[i]) continue;
                glm::vec3 value = opt.bounceOnly ? glm::vec3(0) : basis[i];
                if (!bounced.empty()) value += bounced[i];
                basis[i] = finishOne(value, i);
            }
            store.basisIndirect[b] = std::vector<glm::vec3>();
        }
    store.light = std::move(out);
    if (!ctx.keepStages) {
        store.direct = std::vector<glm::vec3>();
        store.indirect = std::vector<glm::vec3>();
    }
    const std::vector<uint8_t> state = fillSeams(raw, store, valid, ctx);
    if (debug.debug || debug.border) debugMarks(raw, store, state, debug);
}

void finishVertexes(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LightmapLayout& layout,
                    const std::vector<LuxelStore>& stores, VertexStore& vertexes, const glm::vec3& ambient,
                    const glm::vec3& minVertexLight, const FinishSettings& opt) {
    for (size_t si = 0; si < bsp.surfaces.size(); ++si) {
        const BspSurface& s = bsp.surfaces[si];
        const SurfaceSettings& ss = settings[si];
        if (!vertexLightWanted(ss)) continue;
        if (ss.lighting == SurfaceLighting::Lightmap && !opt.cpma) {
            int r = layout.surfaceRaw[si];
            if (r < 0) continue;
            for (int v = 0; v < s.numVerts; ++v)
                vertexes.light[size_t(s.firstVert + v)] =
                    sampleFinished(stores[size_t(r)], layout.raws[size_t(r)].vertexLuxel(bsp, uint32_t(si), v));
            continue;
        }
        if (opt.noVertex) continue;
        glm::vec3 mins(1e30f), maxs(-1e30f);
        for (int v = 0; v < s.numVerts; ++v) {
            const Vec3f& p = bsp.drawVerts[size_t(s.firstVert + v)].xyz;
            mins = glm::min(mins, glm::vec3(p.x, p.y, p.z));
            maxs = glm::max(maxs, glm::vec3(p.x, p.y, p.z));
        }
        for (int v = 0; v < s.numVerts; ++v) {
            size_t k = size_t(s.firstVert + v);
            const BspDrawVert& dv = bsp.drawVerts[k];
            if (auto d = debugVertexColour(opt.debug.fill, si, {dv.xyz.x, dv.xyz.y, dv.xyz.z},
                                           {dv.normal.x, dv.normal.y, dv.normal.z}, mins, maxs)) {
                vertexes.light[k] = glm::max(*d, minVertexLight);
                continue;
            }
            glm::vec3 raw = opt.bounceOnly ? (vertexes.indirect.empty() ? glm::vec3(0) : vertexes.indirect[k]) : vertexes.raw(k);
            vertexes.light[k] = glm::max(raw + ambient, minVertexLight);
        }
        if (ss.bumped && !vertexes.basis[0].empty())
            for (size_t b = 0; b < 3; ++b)
                for (int v = 0; v < s.numVerts; ++v) {
                    size_t k = size_t(s.firstVert + v);
                    glm::vec3 raw = opt.bounceOnly ? glm::vec3(0) : vertexes.basis[b][k];
                    // Bounced light reaches a vertex as the mean over its
                    // patches, with no direction: the same in each basis.
                    if (!vertexes.basisIndirect[b].empty()) raw += vertexes.basisIndirect[b][k];
                    else if (!vertexes.indirect.empty()) raw += vertexes.indirect[k];
                    vertexes.basis[b][k] = glm::max(raw + ambient, minVertexLight);
                }
    }
}

void flattenSmallLightmaps(const LightmapLayout& layout, std::vector<LuxelStore>& stores) {
    for (size_t r = 0; r < layout.raws.size(); ++r) {
        const RawLightmap& raw = layout.raws[r];
        LuxelStore& st = stores[r];
        if (raw.width > 2 || raw.height > 2 || st.bumped() || st.light.size() < 2) continue;
        glm::vec3 least = st.light[0];
        for (const glm::vec3& v : st.light) least = glm::min(least, v);
        for (glm::vec3& v : st.light) v = least;
    }
}

}  // namespace q3
