// Which BSP model each surface and brush belongs to, and which entity owns
// each model (0: worldspawn), from the models lump and the entities'
// "model" "*N" keys.
#pragma once

#include <vector>

#include "bsp/bsp_types.h"
#include "bsp/entities.h"

namespace q3 {

struct ModelEntities {
    std::vector<int> surfaceModel;  // per surface, -1 when no model lists it
    std::vector<int> brushModel;    // per brush, -1 when no model lists it
    std::vector<int> modelEntity;   // per model, the entity that names it (the last one), else 0
};

ModelEntities modelEntities(const Bsp& bsp, const std::vector<Entity>& entities);

}  // namespace q3
