// The light grid's blocks in an incremental relight's cache: a block's key
// is the run's inputs, its first point and the lights its points' clusters
// may receive (numbers and parameters), with every area light when the
// light tree's cuts lit it and every light when a point took them all.
#pragma once

#include <mutex>

#include "incremental_run.h"
#include "light_grid.h"
#include "light_sources.h"

namespace q3 {

class CachedGridBlocks : public GridBlockStore {
public:
    CachedGridBlocks(IncrementalRun& run, const std::vector<Light>& lights);
    uint64_t key(size_t firstPoint, const std::vector<uint32_t>& lights, bool tree, bool all) const override;
    bool take(size_t firstPoint, uint64_t key, std::span<GridSample> out) override;
    void keep(size_t firstPoint, uint64_t key, std::span<const GridSample> block) override;
    // Moves the blocks kept into the run's next cache (after the grid).
    void finish();
    size_t reused() const { return reused_; }
    size_t lit() const { return lit_; }

private:
    IncrementalRun& run_;
    std::vector<uint64_t> lightHashes_;
    uint64_t treeKey_ = 0, allKey_ = 0;
    std::mutex mutex_;
    size_t reused_ = 0, lit_ = 0;
    std::vector<CacheEntry> kept_;
};

}  // namespace q3
