// Reproducible pseudo-random numbers from a key (SplitMix64's finaliser):
// samples that are seeded by what they are (a grid point and its try, a
// tree node, a luxel) give the same values at any thread count.
#pragma once

#include <cstdint>

namespace q3 {

inline uint64_t splitMix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// A value in [0, 1) from a key.
inline float hashUnit(uint64_t key) { return float(splitMix64(key) >> 40) / float(1ull << 24); }

}  // namespace q3
