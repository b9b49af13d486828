#include "fixaas.h"

#include <fstream>
#include <iterator>

#include "common/md4.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "map_paths.h"

namespace q3 {

namespace {

// The bot library keeps the header after its first 8 bytes scrambled: byte i
// of that part is XORed with i * 119.
std::array<uint8_t, 4> storedChecksum(const std::vector<uint8_t>& bspBytes) {
    uint32_t c = blockChecksum(bspBytes.data(), bspBytes.size());
    std::array<uint8_t, 4> out{};
    for (int i = 0; i < 4; ++i) out[size_t(i)] = uint8_t(uint8_t(c >> (8 * i)) ^ uint8_t(i * 119));
    return out;
}

bool isAas(const std::vector<uint8_t>& aas) {
    return aas.size() >= 12 && aas[0] == 'E' && aas[1] == 'A' && aas[2] == 'A' && aas[3] == 'S';
}

std::vector<uint8_t> readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot be read");
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

std::vector<std::filesystem::path> aasFilesFor(const std::filesystem::path& bsp) {
    std::vector<std::filesystem::path> out;
    std::string stem = (bsp.parent_path() / bsp.stem()).string();
    for (const char* suffix : {".aas", "_b0.aas", "_b1.aas"}) {
        std::filesystem::path p = stem + suffix;
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec)) out.push_back(p);
    }
    return out;
}

bool aasMatches(const std::vector<uint8_t>& aas, const std::vector<uint8_t>& bspBytes) {
    if (!isAas(aas)) return false;
    auto c = storedChecksum(bspBytes);
    return std::equal(c.begin(), c.end(), aas.begin() + 8);
}

std::vector<uint8_t> withBspChecksum(std::vector<uint8_t> aas, const std::vector<uint8_t>& bspBytes) {
    if (!isAas(aas)) throw std::runtime_error("not an AAS file (no EAAS header)");
    auto c = storedChecksum(bspBytes);
    std::copy(c.begin(), c.end(), aas.begin() + 8);
    return aas;
}

int fixAasMain(const CommandLine& cl, Log& log) {
    if (cl.files.size() != 1) {
        log.error("-fixaas takes one map: q3map2 -fixaas maps/name.bsp");
        return 2;
    }
    MapPaths paths = mapPathsFor(cl.files.front());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(paths.bsp, ec)) {
        log.error(paths.bsp.string() + ": no such BSP file");
        return 1;
    }
    std::vector<uint8_t> bsp = readAll(paths.bsp);
    std::vector<std::filesystem::path> files = aasFilesFor(paths.bsp);
    if (files.empty()) {
        log.warning(format("no %s.aas, %s_b0.aas or %s_b1.aas beside %s: nothing to fix", paths.name.c_str(),
                           paths.name.c_str(), paths.name.c_str(), paths.bsp.string().c_str()));
        return 0;
    }
    for (const std::filesystem::path& f : files) {
        std::vector<uint8_t> aas = readAll(f);
        if (aasMatches(aas, bsp)) {
            log.info(f.string() + ": already matches " + paths.bsp.filename().string());
            continue;
        }
        try {
            writeFileAtomic(f, withBspChecksum(std::move(aas), bsp));
        } catch (const std::runtime_error& e) {
            log.error(f.string() + ": " + e.what());
            return 1;
        }
        log.info(f.string() + ": checksum of " + paths.bsp.filename().string() + " written");
    }
    return 0;
}

}  // namespace q3
