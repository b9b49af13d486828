// What the luxels of a lightmap layout cost in memory while they are lit,
// checked against what the process may use (common/memory_limit.h) before
// the first luxel is mapped: a job too large for the machine is refused
// with the figures and what to change, not killed part way through.
#pragma once

#include <cstdint>
#include <string>

#include "common/memory_limit.h"
#include "raw_lightmap.h"

namespace q3 {

struct LuxelMemorySettings {
    bool deluxe = false;  // a direction per luxel
    bool hdr = false;     // float pages kept for the sidecars
};

// Bytes a luxel holds from mapping to encoding (its sample point, its
// light in every store, its share of the page buffers), measured on the
// packaged maps (oa_ctf2 at -samplesize 1, 1.3 M luxels: 93 bytes a luxel
// flat, 39 more with -deluxe, 118 more with -hdr), with a margin: 120 flat,
// 40 for deluxe, 120 for HDR, 170 for a bumped (-rnm) luxel's basis light.
uint64_t luxelBytes(const RawLightmap& raw, const LuxelMemorySettings& s);
uint64_t layoutBytes(const LightmapLayout& layout, const LuxelMemorySettings& s);

// Empty when the layout fits in what the process has left of its limit,
// with room for the rest of the run (a fifth kept back), else the message
// refusing it.
std::string luxelMemoryProblem(const LightmapLayout& layout, const LuxelMemorySettings& s, const MemoryLimit& limit);

}  // namespace q3
