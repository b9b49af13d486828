#include "common/md4.h"

#include <cstring>
#include <vector>

namespace q3 {

namespace {

inline uint32_t rotl(uint32_t x, int s) { return (x << s) | (x >> (32 - s)); }

void compress(uint32_t h[4], const uint8_t block[64]) {
    uint32_t x[16];
    for (int i = 0; i < 16; ++i)
        x[i] = uint32_t(block[i * 4]) | uint32_t(block[i * 4 + 1]) << 8 | uint32_t(block[i * 4 + 2]) << 16 |
               uint32_t(block[i * 4 + 3]) << 24;
    uint32_t v[4] = {h[0], h[1], h[2], h[3]};
    // Each step updates one of a, b, c, d in turn (a, d, c, b), using the
    // other three in the order that role rotation gives.
    auto step = [&](int n, uint32_t f, int k, uint32_t add, int s) {
        int a = (4 - n % 4) % 4;
        v[a] = rotl(v[a] + f + x[k] + add, s);
    };
    auto roles = [&](int n, uint32_t& b, uint32_t& c, uint32_t& d) {
        int a = (4 - n % 4) % 4;
        b = v[(a + 1) % 4];
        c = v[(a + 2) % 4];
        d = v[(a + 3) % 4];
    };
    static const int s1[4] = {3, 7, 11, 19}, s2[4] = {3, 5, 9, 13}, s3[4] = {3, 9, 11, 15};
    static const int k2[16] = {0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15};
    static const int k3[16] = {0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15};
    uint32_t b, c, d;
    for (int n = 0; n < 16; ++n) {
        roles(n, b, c, d);
        step(n, (b & c) | (~b & d), n, 0, s1[n % 4]);
    }
    for (int n = 0; n < 16; ++n) {
        roles(n, b, c, d);
        step(n, (b & c) | (b & d) | (c & d), k2[n], 0x5a827999u, s2[n % 4]);
    }
    for (int n = 0; n < 16; ++n) {
        roles(n, b, c, d);
        step(n, b ^ c ^ d, k3[n], 0x6ed9eba1u, s3[n % 4]);
    }
    for (int i = 0; i < 4; ++i) h[i] += v[i];
}

void md4Words(const uint8_t* data, size_t size, uint32_t h[4]) {
    h[0] = 0x67452301u;
    h[1] = 0xefcdab89u;
    h[2] = 0x98badcfeu;
    h[3] = 0x10325476u;
    size_t full = size / 64;
    for (size_t i = 0; i < full; ++i) compress(h, data + i * 64);
    // The tail: 0x80, zeros to 56 mod 64, then the length in bits (64-bit LE).
    uint8_t tail[128] = {};
    size_t rest = size - full * 64;
    std::memcpy(tail, data + full * 64, rest);
    tail[rest] = 0x80;
    size_t tailSize = rest < 56 ? 64 : 128;
    uint64_t bits = uint64_t(size) * 8;
    for (int i = 0; i < 8; ++i) tail[tailSize - 8 + size_t(i)] = uint8_t(bits >> (8 * i));
    for (size_t off = 0; off < tailSize; off += 64) compress(h, tail + off);
}

}  // namespace

std::array<uint8_t, 16> md4(const uint8_t* data, size_t size) {
    uint32_t h[4];
    md4Words(data, size, h);
    std::array<uint8_t, 16> out{};
    for (int i = 0; i < 16; ++i) out[size_t(i)] = uint8_t(h[i / 4] >> (8 * (i % 4)));
    return out;
}

uint32_t blockChecksum(const uint8_t* data, size_t size) {
    uint32_t h[4];
    md4Words(data, size, h);
    return h[0] ^ h[1] ^ h[2] ^ h[3];
}

}  // namespace q3
