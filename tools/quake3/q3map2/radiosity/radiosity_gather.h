// From patches back to what is stored: each mapped luxel takes the indirect
// light of the patches around it, interpolated bilinearly between the cell
// centres of its own raw lightmap (so light changes smoothly across patch
// edges and never crosses to another surface or through a wall); each vertex
// of a vertex-lit surface the area-weighted mean of its triangles' patches;
// a point in space (a grid cell) the mean light the patches around it send.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "light_store.h"
#include "radiosity_patches.h"
#include "radiosity_transfers.h"

namespace q3 {

void gatherToLuxels(const PatchSet& set, const std::vector<glm::vec3>& patchLight, const LightmapLayout& layout,
                    std::vector<LuxelStore>& stores);

// -rnm: the bounced light of each bumped raw lightmap's patches split among
// the basis directions by where each sender lies (rnm_basis.h), scaled so
// each patch's flat total is `patchLight`'s, into the stores' basisIndirect.
// `exitance` is what each patch sends in the converged solution.
void gatherBasisToLuxels(const PatchSet& set, const Transfers& t, const std::vector<glm::vec3>& patchLight,
                         const std::vector<glm::vec3>& exitance, const LightmapLayout& layout,
                         std::vector<LuxelStore>& stores);

void gatherToVertexes(const PatchSet& set, const std::vector<glm::vec3>& patchLight, const Bsp& bsp,
                      const std::vector<SurfaceSettings>& settings, VertexStore& vertexes);

// The light the patches send towards `point`, averaged over `directions`
// (unit vectors over the whole sphere): what a surface at the point receives
// from bounced light on average over its orientations.
// `cube` (optional) gets, per axis direction (+X, -X, +Y, -Y, +Z, -Z), the
// irradiance a surface facing it receives: (4 / N) sum of exitance times
// max(0, direction . axis) over the N uniform directions.
glm::vec3 gatherAtPoint(const PatchSet& set, const std::vector<glm::vec3>& exitance, const LightmapLayout& layout,
                        const Bsp& bsp, const TraceScene& scene, const std::vector<glm::vec3>& directions,
                        const glm::vec3& point, std::array<glm::vec3, 6>* cube = nullptr);

}  // namespace q3
