#include <atomic>
#include "support/test_support.h"

#include <sys/wait.h>
#include <unistd.h>
#include <unzip.h>
#include <zip.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

namespace fs = std::filesystem;

namespace q3test {

TempDir::TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "q3light-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

void writeFile(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

void writeFile(const fs::path& p, const std::vector<uint8_t>& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<uint8_t> readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writePk3(const fs::path& p, const std::map<std::string, std::string>& files) {
    fs::create_directories(p.parent_path());
    zipFile z = zipOpen64(p.string().c_str(), APPEND_STATUS_CREATE);
    if (!z) throw std::runtime_error("zipOpen64 failed");
    for (const auto& [name, data] : files) {
        zip_fileinfo info{};
        zipOpenNewFileInZip64(z, name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED,
                              Z_DEFAULT_COMPRESSION, 0);
        zipWriteInFileInZip(z, data.data(), unsigned(data.size()));
        zipCloseFileInZip(z);
    }
    zipClose(z, nullptr);
}

q3::Bsp makeSyntheticBsp() {
    using namespace q3;
    Bsp b;
    b.setEntityText("{\n\"classname\" \"worldspawn\"\n\"message\" \"synthetic\"\n}\n"
                    "{\n\"classname\" \"light\"\n\"origin\" \"0 0 64\"\n\"light\" \"300\"\n}\n");
    BspShader sh{};
    std::strcpy(sh.name, "textures/base_wall/concrete");
    sh.contentFlags = 1;
    b.shaders.push_back(sh);
    std::strcpy(sh.name, "textures/common/caulk");
    b.shaders.push_back(sh);
    // Box brush from -128 to 128.
    const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (auto& v : n) b.planes.push_back({{v[0], v[1], v[2]}, 128});
    b.brushes.push_back({0, 6, 0});
    for (int i = 0; i < 6; ++i) b.brushSides.push_back({i, i == 4 ? 0 : 1});
    // Tree: one node splitting on plane 4; leaf 0 is the conventional error leaf.
    b.nodes.push_back({4, {-2, -3}, {-128, -128, -128}, {128, 128, 128}});
    b.leafs.push_back({-1, -1, {0, 0, 0}, {0, 0, 0}, 0, 0, 0, 0});
    b.leafs.push_back({-1, 0, {-128, -128, 128}, {128, 128, 256}, 0, 0, 0, 0});
    b.leafs.push_back({0, 0, {-128, -128, -128}, {128, 128, 128}, 0, 2, 0, 1});
    b.leafSurfaces = {0, 1};
    b.leafBrushes = {0};
    // Surface 0: a quad on the floor, lightmapped.
    for (int i = 0; i < 4; ++i) {
        BspDrawVert v{};
        v.xyz = {i & 1 ? 64.f : -64.f, i & 2 ? 64.f : -64.f, -128.f};
        v.st[0] = v.xyz.x / 128;
        v.st[1] = v.xyz.y / 128;
        v.lightmap[0] = i & 1 ? 0.5f : 0.0f;
        v.lightmap[1] = i & 2 ? 0.5f : 0.0f;
        v.normal = {0, 0, 1};
        v.color[0] = v.color[1] = v.color[2] = v.color[3] = 255;
        b.drawVerts.push_back(v);
    }
    b.drawIndexes = {0, 1, 2, 2, 1, 3};
    BspSurface s{};
    s.shaderNum = 0;
    s.fogNum = -1;
    s.surfaceType = SurfacePlanar;
    s.firstVert = 0;
    s.numVerts = 4;
    s.firstIndex = 0;
    s.numIndexes = 6;
    s.lightmapNum = 0;
    s.lightmapWidth = s.lightmapHeight = 9;
    s.lightmapOrigin = {-64, -64, -128};
    s.lightmapVecs[0] = {1, 0, 0};
    s.lightmapVecs[1] = {0, 1, 0};
    s.lightmapVecs[2] = {0, 0, 1};
    b.surfaces.push_back(s);
    // Surface 1: a 3x3 patch, vertex lit.
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            BspDrawVert v{};
            v.xyz = {float(x * 32 - 32), 100.f, float(y * 32 - 100)};
            v.normal = {0, -1, 0};
            b.drawVerts.push_back(v);
        }
    BspSurface p{};
    p.shaderNum = 0;
    p.fogNum = -1;
    p.surfaceType = SurfacePatch;
    p.firstVert = 4;
    p.numVerts = 9;
    p.lightmapNum = kLightmapByVertex;
    p.patchWidth = p.patchHeight = 3;
    b.surfaces.push_back(p);
    b.models.push_back({{-128, -128, -128}, {128, 128, 128}, 0, 2, 0, 1});
    b.lightmaps.assign(kLightmapPageBytes, 64);
    b.lightGrid.assign(8 * 3, 32);
    return b;
}

fs::path openArenaBasePath() {
    const fs::path p = "/usr/share/games/openarena";
    std::error_code ec;
    return fs::exists(p / "baseoa" / "pak1-maps.pk3", ec) ? p : fs::path();
}

std::vector<CorpusEntry> corpusBspEntries() {
    std::vector<CorpusEntry> out;
    fs::path base = openArenaBasePath();
    if (base.empty()) return out;
    std::vector<fs::path> pk3s;
    for (const auto& gameDir : fs::directory_iterator(base))
        if (gameDir.is_directory())
            for (const auto& f : fs::directory_iterator(gameDir.path()))
                if (f.path().extension() == ".pk3") pk3s.push_back(f.path());
    std::sort(pk3s.begin(), pk3s.end());
    for (const fs::path& pk3 : pk3s) {
        unzFile z = unzOpen64(pk3.string().c_str());
        if (!z) continue;
        for (int rc = unzGoToFirstFile(z); rc == UNZ_OK; rc = unzGoToNextFile(z)) {
            char name[1024];
            unz_file_info64 info;
            unzGetCurrentFileInfo64(z, &info, name, sizeof(name), nullptr, 0, nullptr, 0);
            std::string n(name);
            if (n.size() > 4 && n.compare(n.size() - 4, 4, ".bsp") == 0) out.push_back({pk3, n});
        }
        unzClose(z);
    }
    return out;
}

std::vector<uint8_t> readPk3Entry(const fs::path& pk3, const std::string& entry) {
    unzFile z = unzOpen64(pk3.string().c_str());
    if (!z) throw std::runtime_error("cannot open " + pk3.string());
    std::vector<uint8_t> data;
    if (unzLocateFile(z, entry.c_str(), 0) == UNZ_OK) {
        unz_file_info64 info;
        unzGetCurrentFileInfo64(z, &info, nullptr, 0, nullptr, 0, nullptr, 0);
        data.resize(size_t(info.uncompressed_size));
        unzOpenCurrentFile(z);
        int got = unzReadCurrentFile(z, data.data(), unsigned(data.size()));
        unzCloseCurrentFile(z);
        if (got != int(data.size())) data.clear();
    }
    unzClose(z);
    if (data.empty()) throw std::runtime_error("cannot read " + entry + " from " + pk3.string());
    return data;
}

fs::path extractCorpusMap(const std::string& name, const fs::path& dir) {
    std::string entry = "maps/" + name + ".bsp";
    fs::path winner;
    for (const CorpusEntry& e : corpusBspEntries())
        if (e.entry == entry && e.pk3.parent_path().filename() == "baseoa") winner = e.pk3;  // sorted: last wins
    if (winner.empty()) throw std::runtime_error("corpus has no " + entry);
    fs::path out = dir / "baseoa" / "maps" / (name + ".bsp");
    writeFile(out, readPk3Entry(winner, entry));
    return out;
}

fs::path extractCorpusMapFrom(const std::string& pk3, const std::string& name, const fs::path& dir) {
    fs::path archive = openArenaBasePath() / "baseoa" / pk3;
    fs::path out = dir / "baseoa" / "maps" / (name + ".bsp");
    writeFile(out, readPk3Entry(archive, "maps/" + name + ".bsp"));
    return out;
}

fs::path q3map2Binary() { return Q3MAP2_BINARY; }

const std::filesystem::path& openArenaServer() {
    static const std::filesystem::path server = "/usr/games/openarena-server";
    return server;
}

RunResult runDedicatedServer(const std::filesystem::path& homePath, const std::string& map, int frames,
                             const std::vector<std::string>& extra) {
    static std::atomic<int> runs{0};
    const int port = 30000 + int(getpid() % 1000) * 16 + (runs++ % 16);
    std::vector<std::string> argv = {"/usr/bin/timeout", "60", openArenaServer().string(), "+set", "net_port",
                                     std::to_string(port), "+set", "fs_homepath", homePath.string(), "+set", "sv_pure",
                                     "0", "+set", "bot_enable", "0"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    for (const std::string& a : {std::string("+map"), map, std::string("+wait"), std::to_string(frames), std::string("+quit")})
        argv.push_back(a);
    return runCommand(argv);
}

RunResult runCommand(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env) {
    int pipefd[2];
    if (pipe(pipefd) != 0) throw std::runtime_error("pipe failed");
    pid_t pid = fork();
    if (pid == 0) {
        dup2(pipefd[1], 1);
        dup2(pipefd[1], 2);
        close(pipefd[0]);
        close(pipefd[1]);
        for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    close(pipefd[1]);
    RunResult r;
    char buf[4096];
    ssize_t n;
    while ((n = read(pipefd[0], buf, sizeof(buf))) > 0) r.output.append(buf, size_t(n));
    close(pipefd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

}  // namespace q3test
