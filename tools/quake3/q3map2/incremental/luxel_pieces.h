// A raw lightmap's light as an incremental relight's cache keeps it: the
// direct pass's, and each q3map2 bounce pass's. The key covers the run's
// inputs, the piece (pass and raw lightmap) and the lights that may reach the
// raw lightmap, in order, with every parameter (and the light tree's lights
// when it is reached by enough of them to take its cuts).
#pragma once

#include <functional>

#include "illuminator.h"
#include "incremental_run.h"
#include "light_finish.h"
#include "light_store.h"
#include "raw_lightmap.h"

namespace q3 {

// Which pass a piece is: 0 the direct light, b > 0 the b-th bounce.
struct LuxelPiece {
    uint32_t pass = 0;
    uint32_t raw = 0;
};

// Fills `store` for `raw` from the previous cache when it holds the piece
// under its key, else by `light`; either way the piece goes into the next
// cache. Returns true when it was taken from the cache. Safe to call for
// different raw lightmaps from several workers; `commit` adds the pieces to
// the run (from one thread, after them).
class LuxelPieces {
public:
    LuxelPieces(IncrementalRun& run, const Illuminator& illum, size_t raws, uint32_t pass);
    bool fill(const RawLightmap& raw, uint32_t index, bool directional, LuxelStore& store,
              const std::function<void(LuxelStore&)>& light);
    // Adds the pieces to the run's next cache and returns how many were reused.
    size_t commit();

private:
    IncrementalRun& run_;
    const Illuminator& illum_;
    uint32_t pass_;
    std::vector<uint64_t> lightHashes_;
    uint64_t treeKey_;
    std::vector<CacheEntry> made_;
    std::vector<uint8_t> reused_;
};

// Each raw lightmap's dirt and floodlight from the previous cache (their key:
// the run's inputs and the raw lightmap's number, as nothing else bears on
// them), and back into the next one once the run has made them all.
void takeSampleTerms(IncrementalRun& run, SampleTerms& terms);
void keepSampleTerms(IncrementalRun& run, const SampleTerms& terms);

}  // namespace q3
