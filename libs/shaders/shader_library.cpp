#include "shaders/shader_library.h"

#include <algorithm>

#include "common/strings.h"
#include "common/tokenizer.h"
#include "shaders/shader_parser.h"

namespace q3 {

namespace {

// What a definition says about light, as text to compare and to show.
std::string lightOf(const ShaderInfo& si) {
    std::string s;
    if (si.surfaceLight > 0) s += format("surfacelight %g", si.surfaceLight);
    if (si.lightRGB) s += format(" lightRGB %g %g %g", (*si.lightRGB)[0], (*si.lightRGB)[1], (*si.lightRGB)[2]);
    if (!si.lightImage.empty()) s += " lightImage " + si.lightImage;
    for (const SunParams& sun : si.suns) s += format(" sun %g", sun.intensity);
    for (const SkyLightParams& sky : si.skyLights) s += format(" skylight %g", sky.value);
    return s.empty() ? "no light" : (s[0] == ' ' ? s.substr(1) : s);
}

}  // namespace

ShaderLibrary ShaderLibrary::load(const Vfs& vfs, Log& log, ShaderOrder order, const std::string& folder) {
    ShaderLibrary lib;
    std::vector<std::string> all = vfs.list(folder, ".shader");
    std::vector<std::string> ordered;
    if (order == ShaderOrder::Engine) std::reverse(all.begin(), all.end());
    if (order == ShaderOrder::ShaderList)
        if (auto list = vfs.read(folder + "/shaderlist.txt")) {
        std::string text(list->begin(), list->end());
        Tokenizer tok(text);
        std::string t;
        while (tok.next(t)) {
            std::string path = folder + "/" + normalizeGamePath(t) + ".shader";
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
        lib.origins_[f] = vfs.origin(f);
        lib.add(parseShaderScript(text, f, log, vfs.origin(f)));
    }
    return lib;
}

void ShaderLibrary::add(std::vector<ShaderInfo> shaders) {
    for (ShaderInfo& si : shaders) {
        std::string key = si.name;
        auto kept = shaders_.find(key);
        if (kept != shaders_.end()) {
            ++duplicates_;
            const std::string a = lightOf(kept->second), b = lightOf(si);
            if (a != b) {
                // Name each script where it was read (the archive and its path).
                auto where = [&](const std::string& file) {
                    auto o = origins_.find(file);
                    return o != origins_.end() && !o->second.empty() ? o->second : file;
                };
                auto& c = conflicts_[key];
                if (c.empty())
                    c.push_back(format("%s:%d %s", where(kept->second.file).c_str(), kept->second.line, a.c_str()));
                c.push_back(format("%s:%d %s", where(si.file).c_str(), si.line, b.c_str()));
            }
            continue;
        }
        shaders_.emplace(std::move(key), std::move(si));
    }
}

const std::vector<std::string>* ShaderLibrary::lightConflict(const std::string& name) const {
    auto it = conflicts_.find(normalizeGamePath(stripExtension(name)));
    return it == conflicts_.end() ? nullptr : &it->second;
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
