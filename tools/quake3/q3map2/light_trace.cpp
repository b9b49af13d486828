#include "light_trace.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>

#include "bsp/brush_winding.h"
#include "bsp/patch_mesh.h"
#include "common/strings.h"

namespace q3 {

namespace {

constexpr int32_t kSurfSky = 0x4;

// Which model each surface and brush belongs to, and whether it casts.
struct ModelCasting {
    std::vector<int> surfaceModel, brushModel;
    std::vector<bool> modelCasts;
};

ModelCasting modelCasting(const LightInputs& in) {
    const Bsp& b = in.bsp;
    ModelCasting mc;
    mc.surfaceModel.assign(b.surfaces.size(), -1);
    mc.brushModel.assign(b.brushes.size(), -1);
    mc.modelCasts.assign(b.models.size(), false);
    for (size_t m = 0; m < b.models.size(); ++m) {
        const BspModel& md = b.models[m];
        for (int i = 0; i < md.numSurfaces; ++i) mc.surfaceModel[size_t(md.firstSurface + i)] = int(m);
        for (int i = 0; i < md.numBrushes; ++i) mc.brushModel[size_t(md.firstBrush + i)] = int(m);
    }
    if (!mc.modelCasts.empty()) mc.modelCasts[0] = true;
    for (const Entity& e : in.entities) {
        std::string model = e.value("model");
        if (model.size() < 2 || model[0] != '*') continue;
        auto idx = parseInteger(model.substr(1));
        if (!idx || *idx <= 0 || size_t(*idx) >= mc.modelCasts.size()) continue;
        auto cs = e.number("_castShadows");
        if (!cs) cs = e.number("_cs");
        mc.modelCasts[size_t(*idx)] = cs && *cs > 0;
    }
    return mc;
}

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
            m.skyShader = shaderNum;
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

std::shared_ptr<TraceGeometry> buildTraceGeometry(const LightInputs& in, const LightOptions& opt,
                                                  TraceGeometryStats* statsOut, Log& log) {
    auto g = std::make_shared<TraceGeometry>();
    TraceGeometryStats st;
    const Bsp& b = in.bsp;
    ModelCasting mc = modelCasting(in);
    MaterialTable mats(in, *g);

    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        const BspSurface& s = b.surfaces[i];
        int model = mc.surfaceModel[i];
        bool casts = model >= 0 && mc.modelCasts[size_t(model)];
        if (in.haveSrf && i < in.extras.surfaces.size()) casts = in.extras.surfaces[i].castShadows > 0;
        if (!casts || s.surfaceType == SurfaceFlare || s.surfaceType == SurfaceBad) {
            ++st.skippedSurfaces;
            continue;
        }
        const ShaderInfo& si = in.surfaceShaders[size_t(s.shaderNum)];
        if (s.surfaceType == SurfacePatch && !(opt.patchShadows || si.patchShadows)) {
            ++st.skippedSurfaces;
            continue;
        }
        auto mat = mats.forShader(s.shaderNum, false, s.surfaceType == SurfaceTriangles);
        if (!mat) {
            ++st.skippedSurfaces;
            continue;
        }
        size_t before = g->triangles.size();
        if (s.surfaceType == SurfacePatch) {
            PatchMesh pm = tessellatePatch(&b.drawVerts[size_t(s.firstVert)], s.patchWidth, s.patchHeight);
            for (size_t k = 0; k + 2 < pm.indexes.size(); k += 3)
                addTriangle(*g, pm.verts[pm.indexes[k]], pm.verts[pm.indexes[k + 1]], pm.verts[pm.indexes[k + 2]],
                            uint32_t(i), *mat);
            st.patchTriangles += g->triangles.size() - before;
        } else {
            const BspDrawVert* v = &b.drawVerts[size_t(s.firstVert)];
            const int32_t* idx = &b.drawIndexes[size_t(s.firstIndex)];
            for (int k = 0; k + 2 < s.numIndexes; k += 3)
                addTriangle(*g, v[idx[k]], v[idx[k + 1]], v[idx[k + 2]], uint32_t(i), *mat);
            st.surfaceTriangles += g->triangles.size() - before;
        }
    }

    // World brushes stand for the BSP's solid leaves, which block light in
    // q3map2 besides the drawn surfaces: only brushes that fill an opaque
    // leaf (structural ones) count, so a detail brush shadows only through
    // its drawn faces (its caulked sides let light through, as in q3map2).
    // An opaque leaf that no solid brush fills (a brush whose shader was
    // solid when the map was compiled and is nonsolid or translucent today)
    // still blocks: its brushes count whatever their shaders say.
    std::vector<uint8_t> fillsSolidLeaf(b.brushes.size(), 0), onlyFills(b.brushes.size(), 0);
    auto solidContents = [&](size_t bi) {
        return (b.shaders[size_t(b.brushes[bi].shaderNum)].contentFlags & flags::ContentsSolid) != 0;
    };
    std::vector<size_t> inLeaf;
    for (const BspLeaf& l : b.leafs) {
        if (l.cluster >= 0) continue;
        inLeaf.clear();
        for (int k = 0; k < l.numLeafBrushes; ++k) {
            const size_t at = size_t(l.firstLeafBrush + k);
            if (at < b.leafBrushes.size() && b.leafBrushes[at] >= 0 && size_t(b.leafBrushes[at]) < b.brushes.size())
                inLeaf.push_back(size_t(b.leafBrushes[at]));
        }
        const bool anySolid = std::any_of(inLeaf.begin(), inLeaf.end(), solidContents);
        for (size_t bi : inLeaf) {
            fillsSolidLeaf[bi] = 1;
            if (!anySolid) onlyFills[bi] = 1;
        }
    }
    uint32_t sideBase = brushSideSurfaceBase(b);
    for (size_t bi = 0; bi < b.brushes.size(); ++bi) {
        const BspBrush& br = b.brushes[bi];
        int model = mc.brushModel[bi];
        if (model < 0 || !mc.modelCasts[size_t(model)]) continue;
        const bool only = model == 0 && onlyFills[bi];
        if (!only && !solidContents(bi)) continue;
        if (model == 0 && !fillsSolidLeaf[bi]) continue;
        for (int k = 0; k < br.numSides; ++k) {
            const BspBrushSide& side = b.brushSides[size_t(br.firstSide + k)];
            int shader = side.shaderNum >= 0 ? side.shaderNum : br.shaderNum;
            auto mat = mats.forShader(shader, true);
            if (!mat && only) mat = 0u;
            if (!mat) continue;
            Winding w = brushSideWinding(b, br, k);
            if (w.size() < 3) continue;
            BspDrawVert a{}, c{}, d{};
            a.xyz = w[0];
            for (size_t j = 1; j + 1 < w.size(); ++j) {
                c.xyz = w[j];
                d.xyz = w[j + 1];
                size_t before = g->triangles.size();
                addTriangle(*g, a, c, d, sideBase + uint32_t(br.firstSide + k), *mat);
                st.brushTriangles += g->triangles.size() - before;
            }
        }
    }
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

std::unique_ptr<TraceScene> buildLightTraceScene(const LightInputs& in, const LightOptions& opt, Log& log) {
    auto g = buildTraceGeometry(in, opt, nullptr, log);
    TraceBackendKind kind = opt.trace;
    if (kind == TraceBackendKind::Embree && !embreeAvailable()) {
        log.warning("this build has no Embree; tracing with the native BVH");
        kind = TraceBackendKind::Native;
    }
    return buildTraceScene(std::move(g), kind);
}

}  // namespace q3
