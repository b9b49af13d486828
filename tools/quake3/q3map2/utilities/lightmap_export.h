// q3map2 -export and -import: every lightmap page of a BSP (lump 14, deluxe
// pages included, at the game's page size) as maps/<map>/lightmap_NNNN.tga
// for editing in a paint program, and the edited pages back into the BSP.
// -import needs every page there and of the right size, else it names each
// problem and leaves the BSP as it was.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bsp/bsp_types.h"
#include "command_line.h"
#include "common/log.h"

namespace q3 {

// The page files of `bsp` (name and contents), for a folder of the caller's.
std::vector<std::pair<std::string, std::vector<uint8_t>>> exportedPages(const Bsp& bsp);

// Reads every page of `bsp` back from `dir`; false with `problems` filled
// (missing, unreadable or wrong-sized files) when any page cannot be taken,
// in which case `bsp` is unchanged.
bool importPages(Bsp& bsp, const std::filesystem::path& dir, std::vector<std::string>& problems);

int exportMain(const CommandLine& cl, Log& log);
int importMain(const CommandLine& cl, Log& log);

}  // namespace q3
