// A map given by a path that does not exist on disk but whose BSP the
// game's archives hold (maps/oa_dm1.bsp inside OpenArena's pak1-maps.pk3):
// found through the same search as the game's other files, so -info and
// -preview read it from there and -light says how to extract it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/log.h"
#include "vfs/vfs.h"

namespace q3 {

struct ArchivedBsp {
    std::string origin;          // "<pk3>:maps/<name>.bsp"
    std::vector<uint8_t> bytes;  // filled when asked for
};

// maps/<stem>.bsp among the game's files (none when the path exists, or no
// source holds it, or only a loose file elsewhere does).
std::optional<ArchivedBsp> findArchivedBsp(const std::filesystem::path& bsp, const GameSettings& game, Log& log,
                                           bool read);

// The hint for a missing BSP the archives hold: where it is and the command
// that extracts it beside the given path.
std::string extractHint(const ArchivedBsp& a, const std::filesystem::path& bsp);

}  // namespace q3
