#include "luxel_memory.h"

#include "common/memory_limit.h"
#include "common/strings.h"

namespace q3 {

namespace {

constexpr uint64_t kFlatLuxel = 120, kDeluxeLuxel = 40, kHdrLuxel = 120, kBumpedLuxel = 170;

}  // namespace

uint64_t luxelBytes(const RawLightmap& raw, const LuxelMemorySettings& s) {
    return kFlatLuxel + (s.deluxe ? kDeluxeLuxel : 0) + (s.hdr ? kHdrLuxel : 0) + (raw.flags.bumped ? kBumpedLuxel : 0);
}

uint64_t layoutBytes(const LightmapLayout& layout, const LuxelMemorySettings& s) {
    uint64_t total = 0;
    for (const RawLightmap& r : layout.raws) total += uint64_t(r.luxelCount()) * luxelBytes(r, s);
    return total;
}

std::string luxelMemoryProblem(const LightmapLayout& layout, const LuxelMemorySettings& s, const MemoryLimit& limit) {
    const uint64_t need = layoutBytes(layout, s), left = limit.available();
    if (need <= left / 5 * 4) return std::string();
    uint64_t luxels = 0;
    for (const RawLightmap& r : layout.raws) luxels += r.luxelCount();
    return format("%llu luxels in %zu raw lightmaps need about %s to light, more than this process has left (%s of "
                  "%s, the %s; a fifth kept for the rest of the run): give a larger -samplesize or _lightmapscale, "
                  "or run where more memory is free",
                  static_cast<unsigned long long>(luxels), layout.raws.size(), byteText(need).c_str(),
                  byteText(left).c_str(), byteText(limit.bytes).c_str(), limit.source.c_str());
}

}  // namespace q3
