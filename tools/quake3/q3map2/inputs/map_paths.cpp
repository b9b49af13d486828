#include "map_paths.h"

#include "common/strings.h"

namespace q3 {

MapPaths mapPathsFor(const std::filesystem::path& given) {
    MapPaths p;
    std::filesystem::path base = given;
    std::string ext = toLower(given.extension().string());
    if (ext == ".bsp" || ext == ".map" || ext == ".srf") base.replace_extension();
    p.bsp = base;
    p.bsp += ".bsp";
    p.map = base;
    p.map += ".map";
    p.srf = base;
    p.srf += ".srf";
    p.name = base.filename().string();
    // A folder given by mistake stays itself, so the reader says what it is.
    std::error_code ec;
    if (std::filesystem::is_directory(given, ec)) p.bsp = given;
    return p;
}

}  // namespace q3
