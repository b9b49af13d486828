// A 64-bit hash that is the same on every run and machine of one byte
// order (no per-process seed): keys of cached work, checksums of files
// this project writes. Not cryptographic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hash_unit.h"

namespace q3 {

class StableHash {
public:
    StableHash& bytes(const void* data, size_t size) {
        const auto* p = static_cast<const uint8_t*>(data);
        size_t i = 0;
        for (; i + 8 <= size; i += 8) {
            uint64_t w;
            std::memcpy(&w, p + i, 8);
            mix(w);
        }
        uint64_t tail = 0;
        for (size_t k = 0; i + k < size; ++k) tail |= uint64_t(p[i + k]) << (8 * k);
        mix(tail ^ (uint64_t(size) << 56));
        return *this;
    }
    template <class T>
    StableHash& value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        return bytes(&v, sizeof(T));
    }
    template <class T>
    StableHash& values(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        value(uint64_t(v.size()));
        return bytes(v.data(), v.size() * sizeof(T));
    }
    StableHash& text(std::string_view s) {
        value(uint64_t(s.size()));
        return bytes(s.data(), s.size());
    }
    uint64_t get() const { return splitMix64(h_ ^ count_); }

private:
    void mix(uint64_t w) {
        h_ = splitMix64(h_ ^ splitMix64(w + count_));
        ++count_;
    }
    uint64_t h_ = 0x6a09e667f3bcc908ull;
    uint64_t count_ = 0;
};

}  // namespace q3
