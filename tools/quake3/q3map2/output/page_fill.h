// The texels of a lightmap page no lightmap uses: -fill grows the used
// texels' colours into them (each pass gives every unused texel with a used
// neighbour, left, right, above or below and wrapping round the page's
// edges, the mean of those neighbours as the pass before left them, until
// none is left; smoother for compressed pages), -fillpink paints them
// magenta (q3map2's).
#pragma once

#include <cstdint>
#include <vector>

namespace q3 {

// `used`: one flag per texel of the `size` x `size` RGB page.
void fillUnusedTexels(std::vector<uint8_t>& page, std::vector<uint8_t> used, int size);
void paintUnusedTexels(std::vector<uint8_t>& page, const std::vector<uint8_t>& used, int size, const uint8_t rgb[3]);

}  // namespace q3
