// Every shader a game's scripts define, loaded through the VFS.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/log.h"
#include "shaders/shader_info.h"
#include "vfs/vfs.h"

namespace q3 {

class ShaderLibrary {
public:
    // Reads every scripts/*.shader file. Files named in scripts/shaderlist.txt
    // come first, in its order, then the rest alphabetically; when two files
    // define the same shader the first one read wins.
    static ShaderLibrary load(const Vfs& vfs, Log& log);

    // nullptr when no script defines `name`.
    const ShaderInfo* find(const std::string& name) const;
    // The scripted shader, or an implicit one whose image is the shader name
    // (as the engine does for plain textures).
    ShaderInfo resolve(const std::string& name) const;

    size_t size() const { return shaders_.size(); }
    size_t fileCount() const { return files_.size(); }
    size_t duplicateCount() const { return duplicates_; }
    const std::vector<std::string>& files() const { return files_; }

    // For tests: add parsed shaders as if read from a script.
    void add(std::vector<ShaderInfo> shaders);

private:
    std::unordered_map<std::string, ShaderInfo> shaders_;
    std::vector<std::string> files_;
    size_t duplicates_ = 0;
};

}  // namespace q3
