// Where the vertexes of a vertex-lit surface take their light: q3map2's
// rule (each vertex where it lies; one without light retried on a 4-unit
// lattice around it; one in solid everywhere the mean of its surface), or
// with -areavertex over the part of its triangles each vertex stands for.
#pragma once

#include <vector>

#include "bsp/bsp_tree.h"
#include "illuminator.h"
#include "surface_settings.h"

namespace q3 {

// The direct light at each of the surface's vertexes, in drawvert order;
// `clusters` are those of the leaves that hold the surface.
std::vector<SampleLight> lightSurfaceVertexes(const Bsp& bsp, const BspSurface& s, const SurfaceSettings& ss,
                                              const Illuminator& illum, const BspTree& tree,
                                              const std::vector<int>& clusters, bool bumped, bool areaVertex);

}  // namespace q3
