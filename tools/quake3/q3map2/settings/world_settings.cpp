#include "world_settings.h"

#include <glm/geometric.hpp>

#include "common/strings.h"

namespace q3 {

WorldSettings readWorldSettings(const std::vector<Entity>& entities) {
    WorldSettings w;
    if (entities.empty()) return w;
    const Entity& e = entities[0];
    glm::vec3 color(0);
    if (auto v = e.vector3("_color")) color = {float((*v)[0]), float((*v)[1]), float((*v)[2])};
    if (glm::length(color) == 0) color = glm::vec3(1);
    float ambient = 0;
    if (auto v = e.number("_ambient")) ambient = float(*v);
    else if (auto v2 = e.number("ambient")) ambient = float(*v2);
    w.ambient = color * ambient;
    if (auto v = e.number("_minlight")) w.minLight = w.minVertex = w.minGrid = color * float(*v);
    if (auto v = e.number("_minvertexlight")) w.minVertex = color * float(*v);
    if (auto v = e.number("_mingridlight")) w.minGrid = color * float(*v);
    if (auto v = e.vector3("gridsize")) w.gridSize = {float((*v)[0]), float((*v)[1]), float((*v)[2])};
    if (const std::string* v = e.find("_floodlight")) {
        std::vector<double> n;
        for (const std::string& p : splitWhitespace(*v)) n.push_back(parseNumber(p).value_or(0));
        w.floodlight = n;
    }
    for (const char* k : {"_lightmapsamplesize", "_samplesize", "_ss"})
        if (auto v = e.number(k)) {
            w.sampleSize = *v;
            break;
        }
    return w;
}

}  // namespace q3
