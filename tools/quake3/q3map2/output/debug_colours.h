// q3map2's debug colourings of the lightmaps (and of vertex-lit surfaces'
// vertex colours), to see the layout rather than the light:
//   -debugsurfaces  each raw lightmap in one of 12 colours by its index
//   -debugaxis      (projection axis + 1) x 127.5
//   -debugcluster   each luxel in one of 12 colours by its PVS cluster
//   -debugorigin    q3map2's origin formula: mins + (maxs - mins) / 255 times
//                   (origin - mins), per axis (not a 0..255 mapping; kept)
//   -normalmap      (normal + 1) x 127.5 instead of light
//   -debugnormals   normal x 127 + 127 after the light and floodlight
//   -border         the raw lightmap's edge luxels red
//   -debug          luxels off the surface yellow, in solid magenta, filled
//                   from neighbours blue; one-colour lightmaps red
// The first five replace the light (only the first given, in that order);
// floodlight, dirt and minimum light still apply, as in q3map2.
#pragma once

#include <cstddef>
#include <optional>

#include <glm/vec3.hpp>

#include "light_options.h"
#include "raw_lightmap.h"

namespace q3 {

enum class DebugFill { None, Surfaces, Axis, Cluster, Origin, NormalMap };

struct DebugColourSettings {
    DebugFill fill = DebugFill::None;
    bool normals = false;  // -debugnormals
    bool border = false;   // -border
    bool debug = false;    // -debug
    bool any() const { return fill != DebugFill::None || normals || border || debug; }
    static DebugColourSettings from(const LightOptions& o) {
        DebugColourSettings d;
        d.fill = o.debugSurfaces ? DebugFill::Surfaces
                 : o.debugAxis   ? DebugFill::Axis
                 : o.debugCluster ? DebugFill::Cluster
                 : o.debugOrigin ? DebugFill::Origin
                 : o.normalMap   ? DebugFill::NormalMap
                                 : DebugFill::None;
        d.normals = o.debugNormals;
        d.border = o.debugBorder;
        d.debug = o.debugLuxels;
        return d;
    }
};

// q3map2's 12 debug colours.
const glm::vec3& debugColour(size_t index);

// The colour a fill mode gives luxel i of raw lightmap `rawIndex`.
glm::vec3 debugFillColour(DebugFill fill, const RawLightmap& raw, size_t rawIndex, size_t i);

// A vertex-lit surface's vertex: the colour of the fill modes that colour
// vertices too (surfaces, origin, normal map), else nullopt.
std::optional<glm::vec3> debugVertexColour(DebugFill fill, size_t surface, const glm::vec3& position,
                                           const glm::vec3& normal, const glm::vec3& mins, const glm::vec3& maxs);

// -debug's colours of luxels that took no light of their own.
inline constexpr glm::vec3 kDebugUnmapped{255, 204, 0}, kDebugInSolid{255, 0, 255}, kDebugFilled{0, 32, 255};
inline constexpr glm::vec3 kDebugRed{255, 0, 0};

}  // namespace q3
