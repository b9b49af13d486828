// The light grid's lump (15): per point the ambient and directed colour
// bytes and the direction as the engine's latitude and longitude bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "color_convert.h"
#include "light_grid.h"
#include "light_options.h"

namespace q3 {

// The lump's bytes: ambient times gridScale * gridAmbientScale, directed
// times gridScale (-gridscale, -gridambientscale), through the conversion.
std::vector<uint8_t> encodeGrid(const std::vector<GridSample>& samples, float gridScale, float gridAmbientScale,
                                const ColorConversion& cc);

// The two direction bytes of a grid point (the engine's lat/long encoding).
void normalToLatLong(const glm::vec3& n, uint8_t out[2]);

}  // namespace q3
