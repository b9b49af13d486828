#include "shadow_casting.h"

#include <algorithm>

#include "map_keys.h"

namespace q3 {

namespace {

std::vector<uint8_t> castingModels(const LightInputs& in, const ModelEntities& models) {
    std::vector<uint8_t> casts(in.bsp.models.size(), 0);
    if (!casts.empty()) casts[0] = 1;
    for (size_t m = 1; m < casts.size(); ++m) {
        const int e = models.modelEntity[m];
        if (e > 0 && size_t(e) < in.entities.size())
            casts[m] = kCastShadows.number(in.entities[size_t(e)]).value_or(kBrushEntityCastShadows) > 0;
    }
    return casts;
}

std::vector<uint8_t> castingSurfaces(const LightInputs& in, const ModelEntities& models,
                                     const std::vector<uint8_t>& modelCasts, bool patchShadows) {
    const Bsp& b = in.bsp;
    std::vector<uint8_t> out(b.surfaces.size(), 0);
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        const BspSurface& s = b.surfaces[i];
        const int model = models.surfaceModel[i];
        bool casts = model >= 0 && modelCasts[size_t(model)];
        if (in.haveSrf && i < in.extras.surfaces.size()) casts = in.extras.surfaces[i].castShadows > 0;
        if (s.surfaceType == SurfaceFlare || s.surfaceType == SurfaceBad) casts = false;
        if (s.surfaceType == SurfacePatch && !(patchShadows || in.surfaceShaders[size_t(s.shaderNum)].patchShadows))
            casts = false;
        out[i] = casts;
    }
    return out;
}

// World brushes stand for the BSP's solid leaves, which block light in
// q3map2 besides the drawn surfaces: only brushes that fill an opaque leaf
// (structural ones) count, so a detail brush shadows only through its drawn
// faces (its caulked sides let light through, as in q3map2). An opaque leaf
// that no solid brush fills still blocks: its brushes count whatever their
// shaders say.
std::vector<BrushShadow> castingBrushes(const Bsp& b, const ModelEntities& models,
                                        const std::vector<uint8_t>& modelCasts) {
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
    std::vector<BrushShadow> out(b.brushes.size(), BrushShadow::None);
    for (size_t bi = 0; bi < b.brushes.size(); ++bi) {
        const int model = models.brushModel[bi];
        if (model < 0 || !modelCasts[size_t(model)]) continue;
        const bool only = model == 0 && onlyFills[bi];
        if (!only && !solidContents(bi)) continue;
        if (model == 0 && !fillsSolidLeaf[bi]) continue;
        out[bi] = only ? BrushShadow::Always : BrushShadow::ByShader;
    }
    return out;
}

std::vector<bool> pointSolidBrushes(const LightInputs& in) {
    const Bsp& b = in.bsp;
    std::vector<bool> out(b.brushes.size(), false);
    for (size_t i = 0; i < b.brushes.size(); ++i) {
        const BspBrush& br = b.brushes[i];
        if (!(b.shaders[size_t(br.shaderNum)].contentFlags & flags::ContentsSolid)) continue;
        bool opaque = true;
        for (int s = 0; s < br.numSides && opaque; ++s) {
            const int sh = b.brushSides[size_t(br.firstSide + s)].shaderNum;
            if (sh < 0) continue;
            const ShaderInfo& si = in.surfaceShaders[size_t(sh)];
            if (si.has(ParmTrans) || si.has(ParmNonSolid) || si.has(ParmFog) || si.has(ParmAlphaShadow) ||
                si.has(ParmLightFilter))
                opaque = false;
        }
        out[i] = opaque;
    }
    return out;
}

}  // namespace

ShadowCasting decideShadowCasting(const LightInputs& in, const ModelEntities& models, bool patchShadows) {
    ShadowCasting c;
    c.modelCasts = castingModels(in, models);
    c.surfaceCasts = castingSurfaces(in, models, c.modelCasts, patchShadows);
    c.brushes = castingBrushes(in.bsp, models, c.modelCasts);
    c.solidForPoints = pointSolidBrushes(in);
    return c;
}

}  // namespace q3
