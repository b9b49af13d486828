#include "shaders/shader_library.h"

#include <algorithm>

#include "common/strings.h"
#include "common/tokenizer.h"
#include "shaders/shader_parser.h"

namespace q3 {

ShaderLibrary ShaderLibrary::load(const Vfs& vfs, Log& log) {
    ShaderLibrary lib;
    std::vector<std::string> all = vfs.list("scripts", ".shader");
    std::vector<std::string> ordered;
    if (auto list = vfs.read("scripts/shaderlist.txt")) {
        std::string text(list->begin(), list->end());
        Tokenizer tok(text);
        std::string t;
        while (tok.next(t)) {
            std::string path = "scripts/" + normalizeGamePath(t) + ".shader";
            if (std::find(all.begin(), all.end(), path) != all.end() &&
                std::find(ordered.begin(), ordered.end(), path) == ordered.end())
                ordered.push_back(path);
        }
    }
    for (const std::string& f : all)
        if (std::find(ordered.begin(), ordered.end(), f) == ordered.end()) ordered.push_back(f);

    for (const std::string& f : ordered) {
        auto bytes = vfs.read(f);
        if (!bytes) {
            log.warning(format("%s: cannot read shader script", vfs.origin(f).c_str()));
            continue;
        }
        std::string text(bytes->begin(), bytes->end());
        lib.files_.push_back(f);
        lib.add(parseShaderScript(text, f, log, vfs.origin(f)));
    }
    return lib;
}

void ShaderLibrary::add(std::vector<ShaderInfo> shaders) {
    for (ShaderInfo& si : shaders) {
        std::string key = si.name;
        if (shaders_.count(key)) {
            ++duplicates_;
            continue;
        }
        shaders_.emplace(std::move(key), std::move(si));
    }
}

const ShaderInfo* ShaderLibrary::find(const std::string& name) const {
    auto it = shaders_.find(normalizeGamePath(stripExtension(name)));
    if (it == shaders_.end()) it = shaders_.find(normalizeGamePath(name));
    return it == shaders_.end() ? nullptr : &it->second;
}

ShaderInfo ShaderLibrary::resolve(const std::string& name) const {
    if (const ShaderInfo* si = find(name)) return *si;
    ShaderInfo implicit;
    implicit.name = normalizeGamePath(stripExtension(name));
    return implicit;
}

}  // namespace q3
