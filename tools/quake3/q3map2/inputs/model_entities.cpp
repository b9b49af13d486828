#include "model_entities.h"

#include "common/strings.h"

namespace q3 {

ModelEntities modelEntities(const Bsp& bsp, const std::vector<Entity>& entities) {
    ModelEntities me;
    me.surfaceModel.assign(bsp.surfaces.size(), -1);
    me.brushModel.assign(bsp.brushes.size(), -1);
    me.modelEntity.assign(bsp.models.size(), 0);
    for (size_t m = 0; m < bsp.models.size(); ++m) {
        const BspModel& md = bsp.models[m];
        for (int i = 0; i < md.numSurfaces; ++i) me.surfaceModel[size_t(md.firstSurface + i)] = int(m);
        for (int i = 0; i < md.numBrushes; ++i) me.brushModel[size_t(md.firstBrush + i)] = int(m);
    }
    for (size_t e = 0; e < entities.size(); ++e) {
        const std::string m = entities[e].value("model");
        if (m.size() < 2 || m[0] != '*') continue;
        if (auto idx = parseInteger(m.substr(1)); idx && *idx > 0 && size_t(*idx) < me.modelEntity.size())
            me.modelEntity[size_t(*idx)] = int(e);
    }
    return me;
}

}  // namespace q3
