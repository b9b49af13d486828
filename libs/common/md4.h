// MD4 (RFC 1320), and the 32-bit block checksum Quake 3 derives from it: the
// four little-endian words of the digest XORed together. The engine checks a
// map's bot navigation file (.aas) against this checksum of the BSP.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace q3 {

std::array<uint8_t, 16> md4(const uint8_t* data, size_t size);
uint32_t blockChecksum(const uint8_t* data, size_t size);

}  // namespace q3
