#include "bsp_origin_brushes.h"

#include <cmath>
#include <map>

#include "common/strings.h"

namespace q3 {

namespace {

std::string originText(const glm::dvec3& o) {
    auto n = [](double v) { return v == std::floor(v) ? format("%.0f", v) : format("%g", v); };
    return n(o.x) + " " + n(o.y) + " " + n(o.z);
}

void setKey(MapEntity& e, const std::string& key, const std::string& value) {
    for (auto& kv : e.keys)
        if (iequals(kv.first, key)) {
            kv.second = value;
            return;
        }
    e.keys.emplace_back(key, value);
}

glm::dvec3 keyOrigin(const MapEntity& e) {
    const std::vector<std::string> v = splitWhitespace(e.value("origin"));
    glm::dvec3 o(0);
    for (size_t i = 0; i < 3 && i < v.size(); ++i) o[int(i)] = parseNumber(v[i]).value_or(0);
    return o;
}

void shiftEntity(MapEntity& e, const glm::dvec3& by) {
    for (MapBrush& b : e.brushes)
        for (MapBrushSide& s : b.sides)
            for (glm::dvec3& p : s.points) p += by;
    for (MapPatch& p : e.patches)
        for (MapPatchPoint& q : p.points) q.xyz += by;
}

}  // namespace

bool applyOriginBrushes(BuildMap& bm, Log& log) {
    // Per entity, the centre of its (last) origin brush and which map
    // brushes are origin brushes.
    std::map<int, glm::dvec3> centre;
    std::map<int, std::vector<int>> originBrushes;
    for (const BuildBrush& b : bm.brushes) {
        if (!(b.contents & flags::ContentsOrigin)) continue;
        if (b.entity == 0) {
            log.warning(format("entity 0, brush %d (line %d): origin brushes are not allowed in the world; dropped",
                               b.mapBrush, b.line));
        } else {
            centre[b.entity] = (b.mins + b.maxs) * 0.5;
        }
        originBrushes[b.entity].push_back(b.mapBrush);
    }
    if (originBrushes.empty()) return false;
    for (auto& [ei, list] : originBrushes) {
        MapEntity& e = bm.map.entities[size_t(ei)];
        std::sort(list.begin(), list.end());
        for (auto it = list.rbegin(); it != list.rend(); ++it) e.brushes.erase(e.brushes.begin() + *it);
        auto c = centre.find(ei);
        if (c == centre.end()) continue;
        setKey(e, "origin", originText(keyOrigin(e) + c->second));
        shiftEntity(e, -c->second);
        log.verbose(format("entity %d (%s): origin brush at %s", ei, e.classname().c_str(),
                           originText(c->second).c_str()));
    }
    return true;
}

}  // namespace q3
