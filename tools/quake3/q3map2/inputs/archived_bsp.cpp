#include "archived_bsp.h"

#include "common/strings.h"

namespace q3 {

std::optional<ArchivedBsp> findArchivedBsp(const std::filesystem::path& bsp, const GameSettings& game, Log& log,
                                           bool read) {
    std::error_code ec;
    if (std::filesystem::exists(bsp, ec)) return std::nullopt;
    // The search quietly: a missing map is the message here, not the paths.
    CaptureLog quiet;
    const Vfs vfs = Vfs::mount(makeVfsConfig(game, bsp, quiet), quiet);
    const std::string entry = "maps/" + bsp.stem().string() + ".bsp";
    if (!vfs.exists(entry)) return std::nullopt;
    ArchivedBsp out;
    out.origin = vfs.origin(entry);
    if (out.origin.find(".pk3:") == std::string::npos) return std::nullopt;
    if (read) {
        auto bytes = vfs.read(entry);
        if (!bytes) return std::nullopt;
        out.bytes = std::move(*bytes);
        log.info(format("%s is not on disk: read from %s", bsp.string().c_str(), out.origin.c_str()));
    }
    return out;
}

std::string extractHint(const ArchivedBsp& a, const std::filesystem::path& bsp) {
    const size_t colon = a.origin.find(".pk3:");
    const std::string pk3 = a.origin.substr(0, colon + 4), entry = a.origin.substr(colon + 5);
    const std::string dir = bsp.parent_path().empty() ? "." : bsp.parent_path().string();
    return format("; the map is inside %s (%s): extract it to light a copy, for example unzip -j %s %s -d %s",
                  pk3.c_str(), entry.c_str(), pk3.c_str(), entry.c_str(), dir.c_str());
}

}  // namespace q3
