// The incremental relight's cache (incremental/light_cache.h), read back as
// a run would: selector byte 0 the bytes as they are; 1 the bytes with a
// checksum that matches appended, and the build and inputs the reader
// expects taken from their own header, so that the entries are parsed. The
// reader refuses or returns entries whose data has the size their header
// states.
#include "fuzz/fuzz_target.h"

#include <cstring>
#include <string>

#include "common/stable_hash.h"
#include "light_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    q3fuzz::Input in{data, size};
    const uint8_t which = in.takeByte() % 2;
    std::vector<uint8_t> bytes = in.rest();
    uint64_t build = 1, inputs = 2;
    if (which == 1) {
        if (bytes.size() >= 32) {
            std::memcpy(&build, bytes.data() + 16, 8);
            std::memcpy(&inputs, bytes.data() + 24, 8);
        }
        const uint64_t sum = q3::StableHash().bytes(bytes.data(), bytes.size()).get();
        const auto* s = reinterpret_cast<const uint8_t*>(&sum);
        bytes.insert(bytes.end(), s, s + 8);
    }
    const auto path = q3fuzz::scratchDir() / "cache.q3lc";
    q3fuzz::writeFile(path, bytes);
    std::string why;
    std::optional<q3::LightCache> c = q3::LightCache::read(path, build, inputs, why);
    if (!c && why.empty()) __builtin_trap();
    if (c) {
        // What it holds writes back and reads again as the same cache.
        const std::vector<uint8_t> again = c->bytes();
        q3fuzz::writeFile(path, again);
        std::optional<q3::LightCache> d = q3::LightCache::read(path, build, inputs, why);
        if (!d || d->size() != c->size() || d->bytes() != again) __builtin_trap();
    }
    return 0;
}
