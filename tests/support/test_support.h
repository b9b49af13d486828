// Helpers shared by the tests: temporary directories, a small synthetic BSP,
// pk3 writing, and access to the OpenArena corpus from the Debian packages.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bsp/bsp_types.h"

namespace q3test {

class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

private:
    std::filesystem::path path_;
};

void writeFile(const std::filesystem::path& p, const std::string& text);
void writeFile(const std::filesystem::path& p, const std::vector<uint8_t>& bytes);
std::vector<uint8_t> readFile(const std::filesystem::path& p);

// Writes a zip archive (a pk3) holding `files` (game path -> contents).
void writePk3(const std::filesystem::path& p, const std::map<std::string, std::string>& files);

// A small valid BSP: one box brush, one lightmapped quad, one patch, a
// light grid and a lightmap page.
q3::Bsp makeSyntheticBsp();

// The OpenArena corpus: base path of the Debian packages, or empty when the
// packages are not installed.
std::filesystem::path openArenaBasePath();

struct CorpusEntry {
    std::filesystem::path pk3;
    std::string entry;  // "maps/oa_dm1.bsp"
};
// Every .bsp entry of every pk3 under the base path (including copies that a
// later pk3 overrides).
std::vector<CorpusEntry> corpusBspEntries();
std::vector<uint8_t> readPk3Entry(const std::filesystem::path& pk3, const std::string& entry);
// Extracts the winning copy of maps/<name>.bsp to <dir>/baseoa/maps/<name>.bsp.
std::filesystem::path extractCorpusMap(const std::string& name, const std::filesystem::path& dir);
// The copy in one given pk3 (e.g. "pak1-maps.pk3", the openarena-081-maps versions).
std::filesystem::path extractCorpusMapFrom(const std::string& pk3, const std::string& name,
                                           const std::filesystem::path& dir);

// Path of the built q3map2 binary (set by CMake).
std::filesystem::path q3map2Binary();

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};
RunResult runCommand(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env = {});

// Debian's OpenArena dedicated server (ioquake3), and a run of it that loads
// <homePath>/baseoa/maps/<map>.bsp, waits `frames` frames and quits. Each
// run listens on its own UDP port, so servers started by tests running in
// parallel do not collide ("bind: Address already in use").
const std::filesystem::path& openArenaServer();
RunResult runDedicatedServer(const std::filesystem::path& homePath, const std::string& map, int frames,
                             const std::vector<std::string>& extra = {});

}  // namespace q3test

#define SKIP_WITHOUT_CORPUS()                                                                \
    do {                                                                                     \
        if (q3test::openArenaBasePath().empty())                                             \
            GTEST_SKIP() << "OpenArena packages not installed (scripts/install-deps.sh)";    \
    } while (0)
