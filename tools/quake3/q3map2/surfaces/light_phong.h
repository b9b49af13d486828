// Phong shading (-shade: at each shader's q3map_shadeAngle, else at
// -shadeangle's): coincident vertices whose normals differ by less than the
// smaller of their angles share their averaged normal, gathered greedily in
// vertex order as q3map2 gathers them, so lightmaps shade smoothly across
// faces.
#pragma once

#include <vector>

#include "bsp/bsp_types.h"
#include "surface_settings.h"

namespace q3 {

// Returns smoothed copies of the drawvert normals (the BSP keeps its own).
// Triangle-soup vertices keep their normals, as in q3map2.
std::vector<Vec3f> smoothNormals(const Bsp& bsp, const std::vector<SurfaceSettings>& settings);

}  // namespace q3
