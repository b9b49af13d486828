// q3map2 -fixaas: after a BSP changes (a relight does), the bot navigation
// files beside it (name.aas, name_b0.aas, name_b1.aas) still carry the old
// BSP's checksum, and the game refuses them ("aas file ... is out of date").
// This stage writes the BSP's checksum into them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "command_line.h"
#include "common/log.h"

namespace q3 {

int fixAasMain(const CommandLine& cl, Log& log);

// The .aas files beside a BSP (name.aas, name_b0.aas, name_b1.aas) that exist.
std::vector<std::filesystem::path> aasFilesFor(const std::filesystem::path& bsp);

// True when `aas` records the checksum of `bspBytes`.
bool aasMatches(const std::vector<uint8_t>& aas, const std::vector<uint8_t>& bspBytes);

// `aas` with the checksum of `bspBytes` written in (bytes 8..11 of the
// header, stored the way the bot library reads them back). Throws
// std::runtime_error when `aas` is not an AAS file.
std::vector<uint8_t> withBspChecksum(std::vector<uint8_t> aas, const std::vector<uint8_t>& bspBytes);

}  // namespace q3
