#include "luxel_pieces.h"

#include "common/stable_hash.h"
#include "light_cache.h"
#include "work_keys.h"

namespace q3 {

namespace {

// The cache's index of a piece: the pass above the raw lightmap's number.
uint32_t pieceIndex(uint32_t pass, uint32_t raw) { return (pass << 22) | raw; }

// A store as the cache keeps it: colour, then the direction (parts bit 0)
// and the three RNM basis colours (bit 1).
CacheEntry cachedStore(const LuxelStore& st, uint32_t index, uint64_t key) {
    CacheEntry e;
    e.key = key;
    e.kind = CachedWork::RawLight;
    e.index = index;
    e.width = uint32_t(st.width);
    e.height = uint32_t(st.height);
    e.parts = (st.directional() ? 1u : 0u) | (st.bumped() ? 2u : 0u);
    auto add = [&](const std::vector<glm::vec3>& v) {
        for (const glm::vec3& c : v) e.data.insert(e.data.end(), {c.x, c.y, c.z});
    };
    add(st.direct);
    if (st.directional()) add(st.dir);
    if (st.bumped())
        for (const auto& b : st.basis) add(b);
    return e;
}

// The store back from a cache entry; false when it does not fit (then the
// piece is lit).
bool restoreStore(const CacheEntry& e, const RawLightmap& raw, bool directional, LuxelStore& st) {
    const bool dir = (e.parts & 1u) != 0, bumped = (e.parts & 2u) != 0;
    const size_t n = raw.luxelCount();
    if (int(e.width) != raw.width || int(e.height) != raw.height || dir != directional || bumped != raw.flags.bumped ||
        e.data.size() != n * 3 * (1 + (dir ? 1 : 0) + (bumped ? 3 : 0)))
        return false;
    st.resize(raw.width, raw.height, directional, bumped);
    const float* p = e.data.data();
    auto take = [&](std::vector<glm::vec3>& v) {
        for (glm::vec3& c : v) {
            c = glm::vec3(p[0], p[1], p[2]);
            p += 3;
        }
    };
    take(st.direct);
    if (dir) take(st.dir);
    if (bumped)
        for (auto& b : st.basis) take(b);
    return true;
}

}  // namespace

LuxelPieces::LuxelPieces(IncrementalRun& run, const Illuminator& illum, size_t raws, uint32_t pass)
    : run_(run), illum_(illum), pass_(pass), lightHashes_(lightHashes(illum.lights())),
      treeKey_(lightTreeKey(illum.lights(), lightHashes_)), made_(raws), reused_(raws, 0) {}

bool LuxelPieces::fill(const RawLightmap& raw, uint32_t index, bool directional, LuxelStore& store,
                       const std::function<void(LuxelStore&)>& light) {
    // The same candidates the luxels are lit with (lightLuxelsDirect).
    const std::vector<uint32_t> cand = candidateLights(raw, illum_);
    const uint64_t key = rawLightKey(run_.inputs, pass_, index, lightHashes_, cand,
                                     cand.size() >= Illuminator::kMinCutLights ? treeKey_ : 0);
    const uint32_t at = pieceIndex(pass_, index);
    std::optional<CacheEntry> e;
    if (run_.previous) e = run_.previous->take(CachedWork::RawLight, at, key);
    if (e && restoreStore(*e, raw, directional, store)) {
        made_[index] = std::move(*e);
        reused_[index] = 1;
        return true;
    }
    light(store);
    made_[index] = cachedStore(store, at, key);
    return false;
}

namespace {

uint64_t termsKey(uint64_t inputs, uint32_t raw) { return StableHash().text("sample terms").value(inputs).value(raw).get(); }

}  // namespace

void takeSampleTerms(IncrementalRun& run, SampleTerms& terms) {
    if (!run.previous) return;
    for (uint32_t i = 0; i < terms.dirt.size(); ++i) {
        const std::optional<CacheEntry> e = run.previous->take(CachedWork::SampleTerms, i, termsKey(run.inputs, i));
        if (!e) continue;
        const size_t n = size_t(e->width) * size_t(e->height);
        const bool dirt = (e->parts & 1u) != 0, flood = (e->parts & 2u) != 0;
        if (e->data.size() != n * ((dirt ? 1 : 0) + (flood ? 3 : 0))) continue;
        const float* p = e->data.data();
        if (dirt) {
            terms.dirt[i].assign(p, p + n);
            terms.haveDirt[i] = 1;
            p += n;
        }
        if (flood) {
            terms.flood[i].resize(n);
            for (glm::vec3& c : terms.flood[i]) {
                c = glm::vec3(p[0], p[1], p[2]);
                p += 3;
            }
            terms.haveFlood[i] = 1;
        }
        ++run.termsReused;
    }
}

void keepSampleTerms(IncrementalRun& run, const SampleTerms& terms) {
    for (uint32_t i = 0; i < terms.dirt.size(); ++i) {
        const bool dirt = terms.haveDirt[i] != 0, flood = terms.haveFlood[i] != 0;
        if (!dirt && !flood) continue;
        CacheEntry e;
        e.key = termsKey(run.inputs, i);
        e.kind = CachedWork::SampleTerms;
        e.index = i;
        e.width = uint32_t(dirt ? terms.dirt[i].size() : terms.flood[i].size());
        e.height = 1;
        e.parts = (dirt ? 1u : 0u) | (flood ? 2u : 0u);
        if (dirt) e.data = terms.dirt[i];
        if (flood)
            for (const glm::vec3& c : terms.flood[i]) e.data.insert(e.data.end(), {c.x, c.y, c.z});
        if (dirt && flood && terms.flood[i].size() != terms.dirt[i].size()) continue;
        run.next.add(std::move(e));
    }
}

size_t LuxelPieces::commit() {
    size_t reused = 0;
    for (size_t i = 0; i < made_.size(); ++i) {
        run_.next.add(std::move(made_[i]));
        reused += reused_[i];
    }
    made_.clear();
    return reused;
}

}  // namespace q3
