// The incremental relight's cache file (docs/formats.md, "lightcache"):
// pieces of a light run's work (a raw lightmap's direct light, ...), each
// under the key of everything it was computed from, so that a later run
// whose key for the same piece matches takes it instead of computing it.
// The file names the build that wrote it and the inputs every piece shares;
// one from another build, for other inputs, truncated or corrupt is refused
// as a whole with the reason, and the run lights everything.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace q3 {

enum class CachedWork : uint32_t {
    RawLight = 1,   // a raw lightmap's light in one pass (static style): colour, direction, RNM basis
    GridBlock = 2,  // a block of light grid points (static style), finished
    SampleTerms = 3,  // a raw lightmap's dirt and floodlight (which no light changes)
};

struct CacheEntry {
    uint64_t key = 0;
    CachedWork kind = CachedWork::RawLight;
    uint32_t index = 0;            // which piece (pass << 22 | raw lightmap; a grid block's first point)
    uint32_t width = 0, height = 0;
    uint32_t parts = 0;            // what `data` holds beyond the colour (kind-specific bits)
    std::vector<float> data;
};

class LightCache {
public:
    static constexpr uint32_t kFormatVersion = 1;

    LightCache(uint64_t build, uint64_t inputs) : build_(build), inputs_(inputs) {}

    // The cache at `path` if it was written by build `build` for inputs
    // `inputs` and is whole; else nothing, `why` saying what was wrong.
    static std::optional<LightCache> read(const std::filesystem::path& path, uint64_t build, uint64_t inputs,
                                          std::string& why);
    std::vector<uint8_t> bytes() const;

    // The piece stored for (kind, index) under `key`, if any, moved out of
    // the cache (each piece is taken once; safe from several threads at
    // once, each taking its own pieces).
    std::optional<CacheEntry> take(CachedWork kind, uint32_t index, uint64_t key);
    void add(CacheEntry e);  // not from several threads at once
    size_t size() const { return entries_.size(); }

private:
    uint64_t build_, inputs_;
    std::map<std::pair<uint32_t, uint32_t>, CacheEntry> entries_;
};

// An identity of the running program: its executable's contents, so that a
// cache from any other build is never taken.
uint64_t buildIdentity();

}  // namespace q3
