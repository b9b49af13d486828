#include "styled_lights.h"

#include <algorithm>

namespace q3 {

std::map<int, std::vector<Light>> splitLightStyles(std::vector<Light>& lights, std::vector<Light>& gridLights) {
    std::map<int, std::vector<Light>> out;
    for (const Light& l : lights)
        if (l.style != 0) out[l.style].push_back(l);
    auto styledLight = [](const Light& l) { return l.style != 0; };
    std::erase_if(lights, styledLight);
    std::erase_if(gridLights, styledLight);
    return out;
}

}  // namespace q3
