// -samples N (N > 1): q3map2's adaptive supersampling, light by light. For
// each light, every 2x2 stamp of luxels it lights only partly (a shadow edge
// of that light, with more than 4 units of its light in some channel) gets
// its luxels resampled at four points a quarter luxel off centre; a stamp of
// sub-samples that is itself partly lit goes one level finer (half the
// offset), while the level count stays below N. A refined value is the
// average of the value and its mapped sub-samples.
#pragma once

#include <span>
#include <vector>

#include "illuminator.h"
#include "luxel_mapping.h"

namespace q3 {

// Lights raw's samples with each light of `lights` in turn, refining shadow
// edges as above, and adds every light's result to out (light order, so the
// sums do not depend on threads). Stamps are judged on the unrefined values.
void illuminateAdaptive(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, const Illuminator& illum,
                        const std::vector<uint32_t>& lights, int samples, std::span<SampleLight> out,
                        int searchBox = 1,  // -samplessearchboxsize: the first offset, in quarter luxels
                        bool random = false);  // -randomsamples: q3map2's random sub-samples instead of the levels

}  // namespace q3
