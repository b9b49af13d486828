#include "world_settings.h"

#include <glm/geometric.hpp>

#include "common/strings.h"
#include "image/srgb.h"
#include "map_keys.h"

namespace q3 {

WorldSettings readWorldSettings(const std::vector<Entity>& entities, bool srgbColors) {
    WorldSettings w;
    if (entities.empty()) return w;
    const Entity& e = entities[0];
    glm::vec3 color(0);
    if (auto v = kWorldColor.vector3(e)) color = {float((*v)[0]), float((*v)[1]), float((*v)[2])};
    if (glm::length(color) == 0) color = glm::vec3(1);
    else if (srgbColors) color = srgbToLinear(color);
    w.ambient = color * float(kWorldAmbient.number(e).value_or(0));
    if (auto v = kWorldMinLight.number(e)) w.minLight = w.minVertex = w.minGrid = color * float(*v);
    if (auto v = kWorldMinVertexLight.number(e)) w.minVertex = color * float(*v);
    if (auto v = kWorldMinGridLight.number(e)) w.minGrid = color * float(*v);
    if (auto v = kGridSize.vector3(e)) w.gridSize = {float((*v)[0]), float((*v)[1]), float((*v)[2])};
    if (auto v = kWorldFloodlight.text(e)) {
        std::vector<double> n;
        for (const std::string& p : splitWhitespace(*v)) n.push_back(parseNumber(p).value_or(0));
        w.floodlight = n;
    }
    w.sampleSize = kSampleSize.number(e).value_or(0);
    w.lightmapScale = kLightmapScale.number(e).value_or(0);
    w.noShaderSun = kNoShaderSun.number(e).value_or(0) != 0;
    w.keepLights = kKeepLights.number(e).value_or(0) != 0;
    return w;
}

}  // namespace q3
