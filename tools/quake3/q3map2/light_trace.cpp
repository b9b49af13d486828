#include "light_trace.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>

#include "bsp/brush_winding.h"
#include "bsp/patch_mesh.h"
#include "bsp/surface_triangles.h"
#include "common/strings.h"

namespace q3 {

namespace {

constexpr int32_t kSurfSky = 0x4;

class MaterialTable {
public:
    MaterialTable(const LightInputs& in, TraceGeometry& g) : in_(in), g_(g) {}

    // Material for a shader, or nullopt when the shader lets light through.
    // `modelSoup`: a misc_model's triangle soup, whose alpha-tested stages
    // cut its shadow as they cut what is drawn.
    std::optional<uint32_t> forShader(int shaderNum, bool brushSide, bool modelSoup = false) {
        auto key = std::make_tuple(shaderNum, brushSide, modelSoup);
        auto it = cache_.find(key);
        if (it != cache_.end()) return it->second;
        std::optional<uint32_t> r = make(shaderNum, brushSide, modelSoup);
        cache_.emplace(key, r);
        return r;
    }

private:
    std::optional<uint32_t> make(int shaderNum, bool brushSide, bool modelSoup) {
        const ShaderInfo& si = in_.surfaceShaders[size_t(shaderNum)];
        // A surface whose shader lump entry the BSP stage flagged nodraw (the
        // collision-only copies of patches -patchmeta keeps) casts no shadow,
        // whatever the script says today.
        if (!brushSide && (in_.bsp.shaders[size_t(shaderNum)].surfaceFlags & flags::SurfNoDraw)) return std::nullopt;
        bool sky = si.has(ParmSky) || (in_.bsp.shaders[size_t(shaderNum)].surfaceFlags & kSurfSky);
        if (sky) {
            TraceMaterial m;
            m.kind = TraceMaterialKind::Sky;
            m.skyShader = firstShaderIndex(in_.bsp, shaderNum);
            g_.materials.push_back(m);
            return uint32_t(g_.materials.size() - 1);
        }
        bool alpha = si.has(ParmAlphaShadow), filter = si.has(ParmLightFilter);
        if (brushSide) {
            // Brush faces have no texture mapping: only plainly opaque ones count.
            if (alpha || filter || si.has(ParmTrans) || si.has(ParmFog) || si.has(ParmNonSolid) || si.has(ParmWater) ||
                si.has(ParmSlime) || si.has(ParmLava))
                return std::nullopt;
            return 0u;
        }
        if (alpha || filter) {
            TraceMaterial m;
            m.kind = filter ? TraceMaterialKind::LightFilter : TraceMaterialKind::AlphaShadow;
            m.alphaShadow = alpha;
            for (const std::string& c : si.colorImageCandidates())
                if ((m.image = in_.images->get(c))) break;
            if (!m.image) return std::nullopt;  // nothing to look up: q3map2 lets it pass
            g_.materials.push_back(m);
            return uint32_t(g_.materials.size() - 1);
        }
        if (modelSoup)
            for (const ShaderStage& st : si.stages) {
                const AlphaFunc test = alphaFuncFromName(st.alphaFunc);
                if (test == AlphaFunc::None || st.map.empty() || st.lightmapStage) continue;
                TraceMaterial m;
                m.kind = TraceMaterialKind::AlphaTest;
                m.alphaTest = test;
                m.image = in_.images->get(normalizeGamePath(st.map));
                if (!m.image) break;  // no texture to test: opaque, as below
                g_.materials.push_back(m);
                return uint32_t(g_.materials.size() - 1);
            }
        // q3map2's translucent surfaces (trans, and the liquids water, slime
        // and lava) cast no shadow; a fog volume's surface without trans does.
        if (si.has(ParmNoDraw) || si.has(ParmTrans) || si.has(ParmWater) || si.has(ParmSlime) || si.has(ParmLava))
            return std::nullopt;
        return 0u;
    }

    const LightInputs& in_;
    TraceGeometry& g_;
    std::map<std::tuple<int, bool, bool>, std::optional<uint32_t>> cache_;
};

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

void addTriangle(TraceGeometry& g, const BspDrawVert& a, const BspDrawVert& b, const BspDrawVert& c, uint32_t surface,
                 uint32_t material) {
    TraceTriangle t;
    t.v[0] = gv(a.xyz);
    t.v[1] = gv(b.xyz);
    t.v[2] = gv(c.xyz);
    if (glm::length(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0])) < 1e-6f) return;  // degenerate
    t.st[0] = {a.st[0], a.st[1]};
    t.st[1] = {b.st[0], b.st[1]};
    t.st[2] = {c.st[0], c.st[1]};
    for (glm::vec2& s : t.st)
        if (!std::isfinite(s.x) || !std::isfinite(s.y)) s = glm::vec2(0);
    t.surface = surface;
    t.material = material;
    g.triangles.push_back(t);
}

}  // namespace

uint32_t brushSideSurfaceBase(const Bsp& bsp) { return uint32_t(bsp.surfaces.size()); }

namespace {

void addSurfaces(const LightInputs& in, const ShadowCasting& casting, MaterialTable& mats, TraceGeometry& g,
                 TraceGeometryStats& st) {
    const Bsp& b = in.bsp;
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        const BspSurface& s = b.surfaces[i];
        auto mat = casting.surfaceCasts[i] ? mats.forShader(s.shaderNum, false, s.surfaceType == SurfaceTriangles)
                                           : std::nullopt;
        if (!mat) {
            ++st.skippedSurfaces;
            continue;
        }
        const size_t before = g.triangles.size();
        // Patches as the engine draws them (4 units of error).
        forEachTriangle(
            b, s, [&] { return tessellatePatch(&b.drawVerts[size_t(s.firstVert)], s.patchWidth, s.patchHeight); },
            [&](const SurfaceTriangle& t) { addTriangle(g, *t.v[0], *t.v[1], *t.v[2], uint32_t(i), *mat); });
        (s.surfaceType == SurfacePatch ? st.patchTriangles : st.surfaceTriangles) += g.triangles.size() - before;
    }
}

void addBrushes(const Bsp& b, const ShadowCasting& casting, MaterialTable& mats, TraceGeometry& g,
                TraceGeometryStats& st) {
    const uint32_t sideBase = brushSideSurfaceBase(b);
    for (size_t bi = 0; bi < b.brushes.size(); ++bi) {
        if (casting.brushes[bi] == BrushShadow::None) continue;
        const BspBrush& br = b.brushes[bi];
        for (int k = 0; k < br.numSides; ++k) {
            const BspBrushSide& side = b.brushSides[size_t(br.firstSide + k)];
            int shader = side.shaderNum >= 0 ? side.shaderNum : br.shaderNum;
            auto mat = mats.forShader(shader, true);
            if (!mat && casting.brushes[bi] == BrushShadow::Always) mat = 0u;
            if (!mat) continue;
            Winding w = brushSideWinding(b, br, k);
            if (w.size() < 3) continue;
            BspDrawVert a{}, c{}, d{};
            a.xyz = w[0];
            for (size_t j = 1; j + 1 < w.size(); ++j) {
                c.xyz = w[j];
                d.xyz = w[j + 1];
                const size_t before = g.triangles.size();
                addTriangle(g, a, c, d, sideBase + uint32_t(br.firstSide + k), *mat);
                st.brushTriangles += g.triangles.size() - before;
            }
        }
    }
}

}  // namespace

std::shared_ptr<TraceGeometry> buildTraceGeometry(const LightInputs& in, const ShadowCasting& casting,
                                                  TraceGeometryStats* statsOut, Log& log) {
    auto g = std::make_shared<TraceGeometry>();
    TraceGeometryStats st;
    MaterialTable mats(in, *g);
    addSurfaces(in, casting, mats, *g, st);
    addBrushes(in.bsp, casting, mats, *g, st);
    for (const TraceTriangle& t : g->triangles) {
        TraceMaterialKind k = g->materials[t.material].kind;
        st.skyTriangles += k == TraceMaterialKind::Sky;
        st.alphaTriangles += k == TraceMaterialKind::AlphaShadow || k == TraceMaterialKind::AlphaTest;
        st.filterTriangles += k == TraceMaterialKind::LightFilter;
    }
    log.verbose(format("trace geometry: %zu surface, %zu patch, %zu brush triangles (%zu sky, %zu alpha, %zu filter); "
                       "%zu surfaces cast no shadow",
                       st.surfaceTriangles, st.patchTriangles, st.brushTriangles, st.skyTriangles, st.alphaTriangles,
                       st.filterTriangles, st.skippedSurfaces));
    if (statsOut) *statsOut = st;
    return g;
}

std::unique_ptr<TraceScene> buildLightTraceScene(const LightInputs& in, const ShadowCasting& casting,
                                                 TraceBackendKind kind, Log& log) {
    auto g = buildTraceGeometry(in, casting, nullptr, log);
    if (kind == TraceBackendKind::Embree && !embreeAvailable()) {
        log.warning("this build has no Embree; tracing with the native BVH");
        kind = TraceBackendKind::Native;
    }
    return buildTraceScene(std::move(g), kind);
}

std::shared_ptr<TraceGeometry> buildTraceGeometry(const LightInputs& in, const LightOptions& opt,
                                                  TraceGeometryStats* stats, Log& log) {
    return buildTraceGeometry(in, decideShadowCasting(in, modelEntities(in.bsp, in.entities), opt.patchShadows), stats,
                              log);
}

std::unique_ptr<TraceScene> buildLightTraceScene(const LightInputs& in, const LightOptions& opt, Log& log) {
    return buildLightTraceScene(in, decideShadowCasting(in, modelEntities(in.bsp, in.entities), opt.patchShadows),
                                opt.trace, log);
}

}  // namespace q3
