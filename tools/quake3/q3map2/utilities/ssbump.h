// q3map2 -ssbump: a height map into a self-shadowed bump map (SSBump, after
// Green 2007), the image -rnm surfaces can name with q3map_ssbumpImage and a
// renderer reads in place of a normal map (docs/rnm.md).
//   q3map2 -ssbump [-height H] [-directions N] in.tga out.tga
//
// Each texel's channel i holds how much light from the whole sky above the
// surface reaches it, as seen by basis direction b_i (rnm_basis.h): over
// stratified directions w of the upper hemisphere, the sum of
// visible(w) max(0, n . w) max(0, b_i . w), divided by the same sum for a
// flat, open texel (n = z, everything visible). So a flat height field is 1
// (255) in every channel, a slope facing b_i raises channel i and lowers the
// others, and a texel in a bump's shadow from b_i's side loses channel i.
#pragma once

#include <string>
#include <vector>

#include "command_line.h"
#include "common/log.h"
#include "image/image.h"
#include "threads/thread_pool.h"

namespace q3 {

struct SsbumpOptions {
    float height = 8;    // texels of height for white (255)
    int directions = 128;  // hemisphere directions per texel
};

// Heights from the image's luminance; the image tiles (rays wrap around).
// Returns RGB bytes, width * height * 3.
std::vector<uint8_t> makeSsbump(const Image& heightMap, const SsbumpOptions& opt, ThreadPool& pool);

std::string ssbumpHelp();
int ssbumpMain(const CommandLine& cl, Log& log);

}  // namespace q3
