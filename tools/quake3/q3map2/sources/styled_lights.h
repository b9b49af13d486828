// Light styles: which lights are static light (style 0) and which light in
// a style of their own, lit into lightmaps the engine animates
// (docs/styles.md).
#pragma once

#include <map>
#include <vector>

#include "light_sources.h"

namespace q3 {

// Moves every light of a style other than 0 out of `lights` (and out of
// `gridLights`: the light grid holds static light only, as q3map2's lump
// 15 does) into the result, by ascending style, each style's lights in
// their order.
std::map<int, std::vector<Light>> splitLightStyles(std::vector<Light>& lights, std::vector<Light>& gridLights);

}  // namespace q3
