// The files a light run writes: the BSP, external lightmap pages and the
// -hdr sidecars (docs/formats.md), through one atomic file set.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "light_inputs.h"
#include "light_options.h"
#include "light_run.h"

namespace q3 {

// Writes the BSP (and external lightmaps) through one atomic file set.
void writeLightOutputs(const LightRun& run, const LightInputs& in, const LightOptions& opt);

// The -hdr sidecars (file name inside maps/<map>/ and contents).
std::vector<std::pair<std::string, std::vector<uint8_t>>> hdrSidecars(const LightRun& run, const LightOptions& opt);

}  // namespace q3
