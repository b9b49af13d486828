// The BSP stage: compiles a .map into an IBSP v46 file and its .srf.
#pragma once

#include <filesystem>

#include "bsp/bsp_types.h"
#include "bsp_options.h"
#include "command_line.h"
#include "common/log.h"

namespace q3 {

struct BspStageResult {
    Bsp bsp;
    std::string srfText;
    size_t surfaces = 0, brushes = 0, leafs = 0, hiddenSides = 0, outsidePieces = 0;
    bool leaked = false;
};

// Compiles the map in memory (the VFS is set up from `common` and the map's
// path). Throws MapError for unreadable map text.
BspStageResult compileMap(const std::filesystem::path& mapFile, const BspOptions& opt, const CommonOptions& common,
                          Log& log);

// -bsp: compile and write <map>.bsp and <map>.srf beside the .map.
int bspMain(const CommandLine& cl, Log& log);

}  // namespace q3
