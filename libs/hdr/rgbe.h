// ColorRGBExp32: three 8-bit mantissas and a shared signed 8-bit exponent,
// value = mantissa * 2^exponent, with the largest mantissa in 128..255
// (mantissas truncated). Relative error of each channel is below 1/128 of
// the largest channel; values too small for exponent -128 lose precision
// gracefully and become zero below 2^-128.
#pragma once

#include <array>
#include <cstdint>

namespace q3 {

std::array<uint8_t, 4> encodeRgbe(float r, float g, float b);
std::array<float, 3> decodeRgbe(const std::array<uint8_t, 4>& v);

}  // namespace q3
