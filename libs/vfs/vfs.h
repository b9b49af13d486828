// A virtual file system with the engine's search rules: game directories
// under one or more base paths, loose files and *.pk3 archives, where later
// pk3 names beat earlier ones and loose files beat every pk3 of their
// directory. Game directories given later (fs_game) beat earlier ones
// (the base game), and later base paths beat earlier ones (like a home path).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/log.h"

namespace q3 {

struct VfsConfig {
    std::vector<std::filesystem::path> basePaths;  // lowest priority first
    std::vector<std::string> gameDirs;             // base game first, then fs_game dirs
    std::vector<std::filesystem::path> pakPaths;   // directories of pk3s, lowest priority
    // Glob patterns (fnmatch, case-insensitive) of pk3 names and directories
    // to leave out, as q3map2's -fs_forbiddenpath ("pak?.pk3").
    std::vector<std::string> forbidden;
};

class Vfs {
public:
    Vfs();
    ~Vfs();
    Vfs(Vfs&&) noexcept;
    Vfs& operator=(Vfs&&) noexcept;

    // Indexes every source; unreadable archives are warned about and skipped.
    static Vfs mount(const VfsConfig& config, Log& log);

    // Paths are game paths ("scripts/base.shader"), case-insensitive.
    bool exists(const std::string& path) const;
    std::optional<std::vector<uint8_t>> read(const std::string& path) const;
    // Where the winning copy lives: "<pk3>:<entry>" or a loose file path.
    std::string origin(const std::string& path) const;
    // Every file below `dir` (non-recursive when `recursive` is false) whose
    // name ends with `ext` (".shader"), sorted, each listed once.
    std::vector<std::string> list(const std::string& dir, const std::string& ext,
                                  bool recursive = false) const;

    struct Source {
        std::string description;  // archive path or directory
        bool archive = false;
        size_t files = 0;
    };
    const std::vector<Source>& sources() const;
    size_t fileCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The OpenArena and Quake 3 search set for a command line: base game from
// -game / -fs_basegame (baseq3; baseoa when only that exists), fs_game dirs,
// and base paths (guessed from the map's path when none is given).
struct GameSettings {
    std::string game = "quake3";
    std::string gameDir = "baseq3";  // the game's base folder
    std::string baseGame;            // -fs_basegame; empty: gameDir
    std::vector<std::string> fsGames;
    std::vector<std::filesystem::path> basePaths;
    std::vector<std::filesystem::path> homePaths;
    std::vector<std::filesystem::path> pakPaths;
    std::vector<std::string> forbidden;
};

VfsConfig makeVfsConfig(const GameSettings& settings, const std::filesystem::path& mapPath, Log& log);

}  // namespace q3
