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
    return p;
}

}  // namespace q3
