// Brushes of a .map turned into convex solids: side planes, face windings,
// bounds, contents from the side shaders, and the axial bevel sides the
// engine's collision code expects as the first six.
#pragma once

#include <functional>

#include "bsp_build.h"
#include "common/log.h"

namespace q3 {

// Resolves a shader name to an index in BuildMap::shaders (adding it).
using ShaderResolver = std::function<int(const std::string& name)>;

// Builds BuildMap::brushes from every entity's brushes (func_group brushes
// count as world brushes). Degenerate brushes are dropped with a warning
// naming the file line.
void buildBrushes(BuildMap& bm, const ShaderResolver& shaders, const std::string& source, Log& log);

}  // namespace q3
