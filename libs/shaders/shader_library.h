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

// Which definition wins when several scripts define one shader (-shaderorder).
enum class ShaderOrder {
    ShaderList,    // files named in scripts/shaderlist.txt first, in its order, then the rest
                   // alphabetically; the first definition read wins
    Alphabetical,  // every file alphabetically, the first definition wins (q3map2 reading every
                   // script, as with a shaderlist that names them all in order)
    Engine,        // every file alphabetically, the last file's definition wins (ioquake3)
};

class ShaderLibrary {
public:
    // Reads every scripts/*.shader file in `order`'s order; within one file
    // the first definition of a name wins.
    // `folder`: the game's script folder (scripts; shaders for the Raven games).
    static ShaderLibrary load(const Vfs& vfs, Log& log, ShaderOrder order = ShaderOrder::ShaderList,
                              const std::string& folder = "scripts");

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

    // Shaders defined more than once with different light (q3map_surfacelight,
    // q3map_lightRGB, q3map_lightImage, suns, sky light): per name, each
    // definition as "file:line what", the one used first.
    const std::vector<std::string>* lightConflict(const std::string& name) const;

private:
    std::unordered_map<std::string, ShaderInfo> shaders_;
    std::unordered_map<std::string, std::vector<std::string>> conflicts_;
    std::unordered_map<std::string, std::string> origins_;  // script game path -> where it was read
    std::vector<std::string> files_;
    size_t duplicates_ = 0;
};

}  // namespace q3
