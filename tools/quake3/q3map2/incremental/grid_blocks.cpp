#include "grid_blocks.h"

#include <cstring>

#include "common/stable_hash.h"
#include "work_keys.h"

namespace q3 {

namespace {

// A grid point as the cache keeps it.
constexpr size_t kFloatsPerPoint = 3 + 3 + 3 + 1 + 18 + 1 + 2;

void putPoint(const GridSample& g, float* p) {
    auto v3 = [&](const glm::vec3& v) {
        *p++ = v.x;
        *p++ = v.y;
        *p++ = v.z;
    };
    v3(g.ambient);
    v3(g.directed);
    v3(g.dir);
    *p++ = g.valid ? 1.0f : 0.0f;
    for (const glm::vec3& f : g.cube) v3(f);
    *p++ = g.cubeFilled ? 1.0f : 0.0f;
    *p++ = g.fitError;
    *p++ = g.q3map2FitError;
}

void getPoint(const float* p, GridSample& g) {
    auto v3 = [&](glm::vec3& v) {
        v = glm::vec3(p[0], p[1], p[2]);
        p += 3;
    };
    v3(g.ambient);
    v3(g.directed);
    v3(g.dir);
    g.valid = *p++ != 0;
    for (glm::vec3& f : g.cube) v3(f);
    g.cubeFilled = *p++ != 0;
    g.fitError = *p++;
    g.q3map2FitError = *p++;
}

}  // namespace

CachedGridBlocks::CachedGridBlocks(IncrementalRun& run, const std::vector<Light>& lights)
    : run_(run), lightHashes_(lightHashes(lights)) {
    treeKey_ = lightTreeKey(lights, lightHashes_);
    StableHash all;
    all.text("every grid light").values(lightHashes_);
    allKey_ = all.get();
}

uint64_t CachedGridBlocks::key(size_t firstPoint, const std::vector<uint32_t>& lights, bool tree, bool all) const {
    StableHash h;
    h.text("grid block").value(run_.inputs).value(uint64_t(firstPoint)).value(tree ? treeKey_ : 0);
    h.value(all ? allKey_ : 0).value(uint64_t(lights.size()));
    // A marker and the cluster after it as they are; lights by their
    // parameters, not their numbers in the light list.
    bool clusterNext = false;
    for (uint32_t li : lights) {
        if (clusterNext || li == ~0u) {
            h.value(li);
            clusterNext = li == ~0u;
            continue;
        }
        h.value(lightHashes_[li]);
    }
    return h.get();
}

bool CachedGridBlocks::take(size_t firstPoint, uint64_t key, std::span<GridSample> out) {
    if (!run_.previous) return false;
    std::optional<CacheEntry> e = run_.previous->take(CachedWork::GridBlock, uint32_t(firstPoint), key);
    if (!e || e->width != out.size() || e->data.size() != out.size() * kFloatsPerPoint) return false;
    for (size_t i = 0; i < out.size(); ++i) getPoint(e->data.data() + i * kFloatsPerPoint, out[i]);
    std::lock_guard<std::mutex> lock(mutex_);
    ++reused_;
    kept_.push_back(std::move(*e));
    return true;
}

void CachedGridBlocks::keep(size_t firstPoint, uint64_t key, std::span<const GridSample> block) {
    CacheEntry e;
    e.key = key;
    e.kind = CachedWork::GridBlock;
    e.index = uint32_t(firstPoint);
    e.width = uint32_t(block.size());
    e.height = 1;
    e.data.resize(block.size() * kFloatsPerPoint);
    for (size_t i = 0; i < block.size(); ++i) putPoint(block[i], e.data.data() + i * kFloatsPerPoint);
    std::lock_guard<std::mutex> lock(mutex_);
    ++lit_;
    kept_.push_back(std::move(e));
}

void CachedGridBlocks::finish() {
    for (CacheEntry& e : kept_) run_.next.add(std::move(e));
    kept_.clear();
}

}  // namespace q3
