#include "bsp/map_lights.h"

#include <fstream>
#include <sstream>

#include "common/strings.h"

namespace q3 {

bool isLightEntity(const Entity& e) { return istartsWith(e.classname(), "light"); }

LightEntitySet resolveLightEntities(const std::vector<Entity>& bspEntities, const std::filesystem::path& mapPath,
                                    bool keepLights, Log& log, bool raven) {
    LightEntitySet out;
    std::error_code ec;
    bool haveMap = !mapPath.empty() && std::filesystem::is_regular_file(mapPath, ec);
    if (keepLights || !haveMap) {
        out.entities = bspEntities;
        out.lightSource = keepLights ? "the BSP (_keepLights)" : "the BSP";
    } else {
        std::ifstream in(mapPath);
        std::stringstream ss;
        ss << in.rdbuf();
        std::vector<Entity> mapEntities = parseEntities(ss.str(), mapPath.string(), log);
        auto switchable = [raven](const Entity& e) { return raven && !e.value("targetname").empty(); };
        for (const Entity& e : bspEntities)
            if (!isLightEntity(e) || switchable(e)) out.entities.push_back(e);
        for (const Entity& e : mapEntities)
            if (isLightEntity(e) && !switchable(e)) out.entities.push_back(e);
        out.lightSource = mapPath.string();
    }
    for (const Entity& e : out.entities)
        if (isLightEntity(e)) ++out.lightCount;
    return out;
}

}  // namespace q3
