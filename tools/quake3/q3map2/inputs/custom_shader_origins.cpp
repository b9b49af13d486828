#include "custom_shader_origins.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/strings.h"

namespace q3 {

namespace {

// <map>/ then 32 hexadecimal digits: a name CustomShaders makes (and q3map2).
bool isCustomName(const std::string& name, const std::string& mapName) {
    const std::string prefix = toLower(mapName) + "/";
    if (name.size() != prefix.size() + 32 || toLower(name.substr(0, prefix.size())) != prefix) return false;
    return std::all_of(name.begin() + long(prefix.size()), name.end(),
                       [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });
}

std::string trimmed(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return {};
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// Surfaces drawn by a later entry of the same name and flags as an earlier
// one are drawn by the earlier; then the unreferenced entries at the end of
// the lump (where custom shaders were added) go, so a relit BSP's shader
// lump is the one it had before its first light run.
void dropDuplicateShaders(Bsp& bsp) {
    std::vector<int32_t> canonical(bsp.shaders.size());
    for (size_t k = 0; k < bsp.shaders.size(); ++k) {
        canonical[k] = int32_t(k);
        for (size_t j = 0; j < k; ++j)
            if (bsp.shaders[j].contentFlags == bsp.shaders[k].contentFlags &&
                bsp.shaders[j].surfaceFlags == bsp.shaders[k].surfaceFlags &&
                iequals(bsp.shaders[j].nameString(), bsp.shaders[k].nameString())) {
                canonical[k] = int32_t(j);
                break;
            }
    }
    std::vector<uint8_t> used(bsp.shaders.size(), 0);
    auto mark = [&](int32_t& s) {
        if (s < 0 || size_t(s) >= canonical.size()) return;
        s = canonical[size_t(s)];
        used[size_t(s)] = 1;
    };
    for (BspSurface& s : bsp.surfaces) mark(s.shaderNum);
    for (BspBrush& b : bsp.brushes) mark(b.shaderNum);
    for (BspBrushSide& s : bsp.brushSides) mark(s.shaderNum);
    while (!bsp.shaders.empty() && !used[bsp.shaders.size() - 1]) bsp.shaders.pop_back();
}

}  // namespace

std::map<std::string, std::string> customShaderOrigins(const std::string& scriptText) {
    std::map<std::string, std::string> out;
    std::istringstream in(scriptText);
    std::string line, from;
    while (std::getline(in, line)) {
        const std::string t = trimmed(line);
        if (t.rfind("// from ", 0) == 0) {
            from = trimmed(t.substr(8));
            continue;
        }
        if (!from.empty() && !t.empty()) out[toLower(t)] = from;
        from.clear();
    }
    return out;
}

size_t restoreCustomShaders(Bsp& bsp, const std::filesystem::path& script, const std::string& mapName, Log& log) {
    std::map<std::string, std::string> origins;
    std::ifstream f(script, std::ios::binary);
    if (f) origins = customShaderOrigins(std::string((std::istreambuf_iterator<char>(f)), {}));
    size_t renamed = 0, unknown = 0;
    for (BspShader& s : bsp.shaders) {
        const std::string name = s.nameString();
        if (!isCustomName(name, mapName)) continue;
        const auto it = origins.find(toLower(name));
        if (it == origins.end() || it->second.size() >= sizeof(s.name)) {
            ++unknown;
            continue;
        }
        std::memset(s.name, 0, sizeof(s.name));
        std::memcpy(s.name, it->second.data(), it->second.size());
        ++renamed;
    }
    if (renamed) dropDuplicateShaders(bsp);
    if (renamed)
        log.info(format("%zu custom shaders of an earlier light run put back to the shaders they were made from (%s)",
                        renamed, script.filename().string().c_str()));
    if (unknown)
        log.warning(format("%zu shaders of this BSP are custom shaders of an earlier light run (%s/...) whose "
                           "origin %s does not name: their surfaces keep them (compile the BSP again to relight "
                           "them as their own shaders)",
                           unknown, mapName.c_str(), script.string().c_str()));
    return renamed;
}

}  // namespace q3
