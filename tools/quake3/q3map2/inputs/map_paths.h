// The files that belong to one map: name.bsp, name.map, name.srf.
#pragma once

#include <filesystem>
#include <string>

namespace q3 {

struct MapPaths {
    std::filesystem::path bsp, map, srf;
    std::string name;  // file stem, e.g. "oa_dm1"
};

// Accepts map.bsp, map.map or map (no extension): the BSP is always the one
// beside the given file.
MapPaths mapPathsFor(const std::filesystem::path& given);

}  // namespace q3
