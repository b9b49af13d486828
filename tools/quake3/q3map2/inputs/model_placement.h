// Brush models of entities with an "origin" (doors and platforms built with
// an origin brush, func_rotating, func_bobbing, func_train, func_pendulum)
// are stored relative to that origin, and the engine draws them there. The
// light stage lights them where they stand: the inputs move their vertices
// and bounds to the origin (so their luxels and vertexes, the shadows they
// cast and the light they emit are in the world), and the output puts back
// the numbers as they were read. (q3map2's BSP stage writes their lightmap
// origins in world space already; this stage does not read them.)
#pragma once

#include <cstddef>
#include <vector>

#include "bsp/bsp_types.h"
#include "bsp/entities.h"

namespace q3 {

struct ModelPlacement {
    struct Moved {
        size_t model;
        Vec3f offset;
    };
    std::vector<Moved> models;  // the models moved, with their entity's origin
    // What was read, to be written back exactly.
    std::vector<std::pair<size_t, Vec3f>> vertexXyz;
    std::vector<std::pair<size_t, BspModel>> bounds;
};

// Moves every brush model whose entity has a non-zero origin; returns what
// it moved.
ModelPlacement placeModelsAtOrigins(Bsp& bsp, const std::vector<Entity>& entities);

// Writes back what placeModelsAtOrigins moved, as it was read.
void restoreModelPlacement(Bsp& bsp, const ModelPlacement& placement);

}  // namespace q3
