#include "model_placement.h"

#include "model_entities.h"

namespace q3 {

namespace {

Vec3f plus(const Vec3f& a, const Vec3f& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

}  // namespace

ModelPlacement placeModelsAtOrigins(Bsp& bsp, const std::vector<Entity>& entities) {
    ModelPlacement p;
    const ModelEntities owners = modelEntities(bsp, entities);
    std::vector<bool> moved(bsp.drawVerts.size(), false);  // a vertex two surfaces list moves once
    for (size_t m = 1; m < bsp.models.size(); ++m) {
        const int e = owners.modelEntity[m];
        if (e <= 0 || size_t(e) >= entities.size()) continue;
        const auto o = entities[size_t(e)].vector3("origin");
        if (!o || ((*o)[0] == 0 && (*o)[1] == 0 && (*o)[2] == 0)) continue;
        const Vec3f offset{float((*o)[0]), float((*o)[1]), float((*o)[2])};
        BspModel& md = bsp.models[m];
        p.models.push_back({m, offset});
        p.bounds.emplace_back(m, md);
        md.mins = plus(md.mins, offset);
        md.maxs = plus(md.maxs, offset);
        for (int i = 0; i < md.numSurfaces; ++i) {
            const size_t si = size_t(md.firstSurface + i);
            if (si >= bsp.surfaces.size()) break;
            const BspSurface& s = bsp.surfaces[si];
            for (int k = 0; k < s.numVerts; ++k) {
                const size_t vi = size_t(s.firstVert + k);
                if (vi >= bsp.drawVerts.size()) break;
                if (moved[vi]) continue;
                moved[vi] = true;
                p.vertexXyz.emplace_back(vi, bsp.drawVerts[vi].xyz);
                bsp.drawVerts[vi].xyz = plus(bsp.drawVerts[vi].xyz, offset);
            }
        }
    }
    return p;
}

void restoreModelPlacement(Bsp& bsp, const ModelPlacement& placement) {
    for (const auto& [vi, xyz] : placement.vertexXyz) bsp.drawVerts[vi].xyz = xyz;
    for (const auto& [m, md] : placement.bounds) bsp.models[m] = md;
}

}  // namespace q3
