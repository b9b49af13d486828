#include "lightmap_export.h"
#include "common/memory_limit.h"

#include <fstream>
#include <iterator>

#include "bsp/bsp_file.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "image/lightmap_pages.h"
#include "map_paths.h"

namespace q3 {

std::vector<std::pair<std::string, std::vector<uint8_t>>> exportedPages(const Bsp& bsp) {
    std::vector<std::pair<std::string, std::vector<uint8_t>>> out;
    for (size_t p = 0; p < bsp.lightmapPageCount(); ++p)
        out.emplace_back(lightmapPageFileName(p),
                         encodeLightmapPage(bsp.lightmaps.data() + p * bsp.lightmapPageBytes(), bsp.lightmapPageSize));
    return out;
}

bool importPages(Bsp& bsp, const std::filesystem::path& dir, std::vector<std::string>& problems) {
    std::vector<uint8_t> pages = bsp.lightmaps;
    for (size_t p = 0; p < bsp.lightmapPageCount(); ++p) {
        const std::filesystem::path file = dir / lightmapPageFileName(p);
        std::ifstream in(file, std::ios::binary);
        if (!in) {
            problems.push_back(file.string() + ": missing (every page of the BSP must be there)");
            continue;
        }
        const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
        std::string error;
        const std::vector<uint8_t> rgb = decodeLightmapPage(bytes, file.string(), bsp.lightmapPageSize, error);
        if (rgb.empty()) {
            problems.push_back(file.string() + ": " + error);
            continue;
        }
        std::copy(rgb.begin(), rgb.end(), pages.begin() + long(p * bsp.lightmapPageBytes()));
    }
    if (!problems.empty()) return false;
    bsp.lightmaps = std::move(pages);
    return true;
}

namespace {

// The BSP of a one-map stage, read for the game's page size; null after an
// error is logged.
std::optional<Bsp> stageBsp(const CommandLine& cl, const char* stage, MapPaths& paths, Log& log) {
    if (cl.files.size() != 1) {
        log.error(format("%s takes one map: q3map2 %s maps/name.bsp", stage, stage));
        return std::nullopt;
    }
    paths = mapPathsFor(cl.files.front());
    try {
        Bsp bsp = readBspFile(paths.bsp);
        bsp.lightmapPageSize = cl.common.profile->lightmapSize;
        if (bsp.lightmaps.empty()) {
            log.error(paths.bsp.string() + ": no lightmap pages in the BSP (lump 14 is empty: light it first, or its "
                                           "lightmaps are external)");
            return std::nullopt;
        }
        if (bsp.lightmaps.size() % bsp.lightmapPageBytes() != 0) {
            log.error(format("%s: lump 14 holds %zu bytes, not whole %d x %d pages (is -game right?)",
                             paths.bsp.string().c_str(), bsp.lightmaps.size(), bsp.lightmapPageSize,
                             bsp.lightmapPageSize));
            return std::nullopt;
        }
        return bsp;
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return std::nullopt;
    }
}

}  // namespace

int exportMain(const CommandLine& cl, Log& log) {
    MapPaths paths;
    std::optional<Bsp> bsp = stageBsp(cl, "-export", paths, log);
    if (!bsp) return 1;
    const std::filesystem::path dir = paths.bsp.parent_path() / paths.name;
    AtomicFileSet files(WriteFaults{});
    for (const auto& [name, bytes] : exportedPages(*bsp)) files.add(dir / name, bytes);
    try {
        files.commit();
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    log.info(format("%zu lightmap pages written to %s (lightmap_0000.tga ...)", bsp->lightmapPageCount(),
                    dir.string().c_str()));
    return 0;
}

int importMain(const CommandLine& cl, Log& log) {
    MapPaths paths;
    std::optional<Bsp> bsp = stageBsp(cl, "-import", paths, log);
    if (!bsp) return 1;
    const std::filesystem::path dir = paths.bsp.parent_path() / paths.name;
    std::vector<std::string> problems;
    if (!importPages(*bsp, dir, problems)) {
        for (const std::string& p : problems) log.error(p);
        log.error(paths.bsp.string() + ": not changed");
        return 1;
    }
    try {
        writeFileAtomic(paths.bsp, serializeBsp(*bsp));
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    log.info(format("%zu lightmap pages read from %s into %s", bsp->lightmapPageCount(), dir.string().c_str(),
                    paths.bsp.string().c_str()));
    return 0;
}

}  // namespace q3
