#include "vfs/vfs.h"

#include <fnmatch.h>
#include <unzip.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <mutex>

#include "common/strings.h"

namespace fs = std::filesystem;

namespace q3 {

namespace {

struct Archive {
    std::string path;
    unzFile handle = nullptr;
    std::mutex mutex;  // minizip handles are not thread-safe
    ~Archive() {
        if (handle) unzClose(handle);
    }
};

struct FileEntry {
    int source = -1;          // index into sources
    int archive = -1;         // index into archives, -1 for a loose file
    unz64_file_pos pos{};     // entry position inside the archive
    uint64_t size = 0;
    std::string realPath;     // loose file path or entry name inside the archive
};

}  // namespace

struct Vfs::Impl {
    std::vector<Source> sources;
    std::vector<std::unique_ptr<Archive>> archives;
    std::unordered_map<std::string, FileEntry> files;

    void addEntry(const std::string& key, FileEntry e) { files[key] = std::move(e); }
    void mountArchive(const fs::path& path, Log& log);
    void mountDirectory(const fs::path& dir);
    void mountGameDir(const fs::path& dir, Log& log);
    std::vector<std::string> forbidden;
    bool isForbidden(const fs::path& p) const {
        std::string name = p.filename().string();
        for (const std::string& pat : forbidden)
            if (fnmatch(pat.c_str(), name.c_str(), FNM_CASEFOLD) == 0) return true;
        return false;
    }
};

Vfs::Vfs() : impl_(std::make_unique<Impl>()) {}
Vfs::~Vfs() = default;
Vfs::Vfs(Vfs&&) noexcept = default;
Vfs& Vfs::operator=(Vfs&&) noexcept = default;

void Vfs::Impl::mountArchive(const fs::path& path, Log& log) {
    auto ar = std::make_unique<Archive>();
    ar->path = path.string();
    ar->handle = unzOpen64(ar->path.c_str());
    if (!ar->handle) {
        log.warning(format("%s: not a readable zip archive; skipped", ar->path.c_str()));
        return;
    }
    int sourceIndex = int(sources.size());
    int archiveIndex = int(archives.size());
    size_t count = 0;
    for (int rc = unzGoToFirstFile(ar->handle); rc == UNZ_OK; rc = unzGoToNextFile(ar->handle)) {
        unz_file_info64 info;
        char name[1024];
        if (unzGetCurrentFileInfo64(ar->handle, &info, name, sizeof(name), nullptr, 0, nullptr, 0) !=
            UNZ_OK)
            break;
        std::string entry(name);
        if (entry.empty() || entry.back() == '/') continue;
        FileEntry fe;
        fe.source = sourceIndex;
        fe.archive = archiveIndex;
        unzGetFilePos64(ar->handle, &fe.pos);
        fe.size = info.uncompressed_size;
        fe.realPath = entry;
        addEntry(normalizeGamePath(entry), std::move(fe));
        ++count;
    }
    sources.push_back({ar->path, true, count});
    archives.push_back(std::move(ar));
}

void Vfs::Impl::mountDirectory(const fs::path& dir) {
    int sourceIndex = int(sources.size());
    size_t count = 0;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        std::string rel = fs::relative(it->path(), dir, ec).generic_string();
        if (ec || iendsWith(rel, ".pk3")) continue;
        FileEntry fe;
        fe.source = sourceIndex;
        fe.size = it->file_size(ec);
        fe.realPath = it->path().string();
        addEntry(normalizeGamePath(rel), std::move(fe));
        ++count;
    }
    sources.push_back({dir.string(), false, count});
}

void Vfs::Impl::mountGameDir(const fs::path& dir, Log& log) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec) || isForbidden(dir)) return;
    std::vector<fs::path> pk3s;
    for (const auto& de : fs::directory_iterator(dir, ec))
        if (de.is_regular_file(ec) && iendsWith(de.path().filename().string(), ".pk3") && !isForbidden(de.path()))
            pk3s.push_back(de.path());
    // The engine sorts pk3 names and lets later ones win.
    std::sort(pk3s.begin(), pk3s.end(),
              [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
    for (const fs::path& p : pk3s) mountArchive(p, log);
    mountDirectory(dir);
}

Vfs Vfs::mount(const VfsConfig& config, Log& log) {
    Vfs vfs;
    vfs.impl_->forbidden = config.forbidden;
    for (const fs::path& pak : config.pakPaths) vfs.impl_->mountGameDir(pak, log);
    for (const std::string& game : config.gameDirs) {
        bool found = false;
        for (const fs::path& base : config.basePaths) {
            std::error_code ec;
            found |= fs::is_directory(base / game, ec);
            vfs.impl_->mountGameDir(base / game, log);
        }
        if (!found && !config.basePaths.empty()) {
            std::string bases;
            for (const fs::path& base : config.basePaths) bases += (bases.empty() ? "" : ", ") + base.string();
            log.warning(format("game directory %s is under none of the base paths (%s): shaders and textures are "
                               "looked up in the others only (it matters if the map uses files of %s; give "
                               "-fs_basepath the folder that holds %s/)",
                               game.c_str(), bases.c_str(), game.c_str(), game.c_str()));
        }
    }
    return vfs;
}

bool Vfs::exists(const std::string& path) const {
    return impl_->files.count(normalizeGamePath(path)) != 0;
}

std::optional<std::vector<uint8_t>> Vfs::read(const std::string& path) const {
    auto it = impl_->files.find(normalizeGamePath(path));
    if (it == impl_->files.end()) return std::nullopt;
    const FileEntry& fe = it->second;
    if (fe.archive < 0) {
        std::ifstream in(fe.realPath, std::ios::binary);
        if (!in) return std::nullopt;
        return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
    Archive& ar = *impl_->archives[size_t(fe.archive)];
    std::lock_guard lock(ar.mutex);
    unz64_file_pos pos = fe.pos;
    if (unzGoToFilePos64(ar.handle, &pos) != UNZ_OK) return std::nullopt;
    if (unzOpenCurrentFile(ar.handle) != UNZ_OK) return std::nullopt;
    std::vector<uint8_t> data(size_t(fe.size));
    size_t got = 0;
    while (got < data.size()) {
        unsigned chunk = unsigned(std::min<size_t>(data.size() - got, 1u << 30));
        int n = unzReadCurrentFile(ar.handle, data.data() + got, chunk);
        if (n <= 0) break;
        got += size_t(n);
    }
    int closeRc = unzCloseCurrentFile(ar.handle);  // checks the CRC
    if (got != data.size() || closeRc != UNZ_OK) return std::nullopt;
    return data;
}

std::string Vfs::origin(const std::string& path) const {
    auto it = impl_->files.find(normalizeGamePath(path));
    if (it == impl_->files.end()) return {};
    const FileEntry& fe = it->second;
    if (fe.archive < 0) return fe.realPath;
    return impl_->archives[size_t(fe.archive)]->path + ":" + fe.realPath;
}

std::vector<std::string> Vfs::list(const std::string& dir, const std::string& ext, bool recursive) const {
    std::string prefix = normalizeGamePath(dir);
    if (!prefix.empty() && prefix.back() != '/') prefix += '/';
    std::string lext = toLower(ext);
    std::vector<std::string> out;
    for (const auto& kv : impl_->files) {
        const std::string& k = kv.first;
        if (k.compare(0, prefix.size(), prefix) != 0) continue;
        if (!recursive && k.find('/', prefix.size()) != std::string::npos) continue;
        if (!lext.empty() && !iendsWith(k, lext)) continue;
        out.push_back(k);
    }
    std::sort(out.begin(), out.end());
    return out;
}

const std::vector<Vfs::Source>& Vfs::sources() const { return impl_->sources; }
size_t Vfs::fileCount() const { return impl_->files.size(); }


VfsConfig makeVfsConfig(const GameSettings& s, const fs::path& mapPath, Log& log) {
    VfsConfig cfg;
    cfg.basePaths = s.basePaths;
    for (const fs::path& b : s.basePaths) {
        std::error_code ec;
        if (!fs::is_directory(b, ec))
            log.warning(format("-fs_basepath %s: no such directory (shaders and textures under it are not found)",
                               b.string().c_str()));
    }
    cfg.pakPaths = s.pakPaths;
    cfg.forbidden = s.forbidden;
    std::string guessedGameDir;
    // <base>/<game>/maps/<name>.bsp: the game directory and base path of the map.
    fs::path abs = fs::absolute(mapPath).lexically_normal();
    if (abs.has_parent_path() && iequals(abs.parent_path().filename().string(), "maps")) {
        fs::path gameDir = abs.parent_path().parent_path();
        guessedGameDir = gameDir.filename().string();
        if (cfg.basePaths.empty() && gameDir.has_parent_path()) {
            cfg.basePaths.push_back(gameDir.parent_path());
            log.verbose(format("VFS: base path %s guessed from the map path",
                               gameDir.parent_path().string().c_str()));
        }
    }
    for (const fs::path& h : s.homePaths) cfg.basePaths.push_back(h);

    std::string base = s.baseGame;
    if (base.empty()) {
        base = s.gameDir;
        // OpenArena installs have no baseq3: use baseoa when it is the one present.
        std::error_code ec;
        bool haveBase = false, haveOa = false;
        for (const fs::path& b : cfg.basePaths) {
            haveBase |= fs::is_directory(b / base, ec);
            haveOa |= fs::is_directory(b / "baseoa", ec);
        }
        if (!haveBase && haveOa && base == "baseq3") {
            log.verbose("VFS: no baseq3 directory, using OpenArena's baseoa as the base game");
            base = "baseoa";
        }
    }
    cfg.gameDirs.push_back(base);
    for (const std::string& g : s.fsGames)
        if (std::find(cfg.gameDirs.begin(), cfg.gameDirs.end(), g) == cfg.gameDirs.end())
            cfg.gameDirs.push_back(g);
    if (!guessedGameDir.empty() &&
        std::find(cfg.gameDirs.begin(), cfg.gameDirs.end(), guessedGameDir) == cfg.gameDirs.end())
        cfg.gameDirs.push_back(guessedGameDir);
    return cfg;
}

}  // namespace q3
