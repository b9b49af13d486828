// q3map2's rule for where light entities come from: the BSP stage strips
// them unless worldspawn has _keepLights, so the light stage reads the
// light* entities of the .map beside the BSP.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bsp/entities.h"
#include "common/log.h"

namespace q3 {

struct LightEntitySet {
    std::vector<Entity> entities;  // BSP entities, with the .map's lights when they apply
    std::string lightSource;       // where the light entities came from, for messages
    size_t lightCount = 0;
};

bool isLightEntity(const Entity& e);

// `bspEntities` are the BSP's entities, worldspawn first. Unless the BSP
// kept its lights (worldspawn's _keepLights, `keepLights`) or `mapPath` does
// not exist, the BSP's own light entities are replaced with the .map's;
// but in the Raven formats (`raven`) lights with a targetname come from the
// BSP only, where the BSP stage gave them their switchable styles.
LightEntitySet resolveLightEntities(const std::vector<Entity>& bspEntities, const std::filesystem::path& mapPath,
                                    bool keepLights, Log& log, bool raven = false);

}  // namespace q3
