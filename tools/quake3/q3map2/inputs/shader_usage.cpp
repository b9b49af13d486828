#include "shader_usage.h"

#include "common/strings.h"

namespace q3 {

ShaderUsage analyzeShaderUsage(const Bsp& bsp, const ShaderLibrary& library, const Vfs& vfs) {
    ShaderUsage u;
    u.shaders.resize(bsp.shaders.size());
    for (const BspSurface& s : bsp.surfaces)
        if (s.shaderNum >= 0 && size_t(s.shaderNum) < u.shaders.size()) ++u.shaders[size_t(s.shaderNum)].surfaceCount;
    for (size_t i = 0; i < bsp.shaders.size(); ++i) {
        ShaderUse& su = u.shaders[i];
        su.name = bsp.shaders[i].nameString();
        ShaderInfo si = library.resolve(su.name);
        if (const ShaderInfo* found = library.find(su.name)) {
            su.hasScript = true;
            su.scriptFile = found->file;
            su.scriptOrigin = vfs.origin(found->file);
            ++u.withScript;
        }
        su.needsImage = su.surfaceCount > 0 && !(si.has(ParmNoDraw) || si.has(ParmSky) || istartsWith(su.name, "noshader") ||
                          (si.has(ParmNonSolid) && si.has(ParmTrans) && si.stages.empty() && su.hasScript));
        for (const std::string& cand : si.colorImageCandidates()) {
            if (auto p = findImagePath(vfs, cand)) {
                su.imagePath = *p;
                su.imageOrigin = vfs.origin(*p);
                break;
            }
        }
        if (!su.imagePath.empty()) {
            ++u.imagesFound;
            if (!su.hasScript) ++u.implicitWithImage;
        } else if (su.needsImage) {
            ++u.imagesMissing;
        }
        if (!su.hasScript && su.imagePath.empty()) ++u.unresolved;
    }
    return u;
}

std::string describeShaderUsage(const ShaderUsage& u, bool listAll) {
    std::string s = format("shaders: %zu used; %zu with a script, %zu implicit (texture only), %zu with neither\n",
                           u.shaders.size(), u.withScript, u.implicitWithImage, u.unresolved);
    s += format("images: %zu found, %zu missing where one is needed\n", u.imagesFound, u.imagesMissing);
    for (const ShaderUse& su : u.shaders) {
        bool problem = (!su.hasScript && su.imagePath.empty()) || (su.needsImage && su.imagePath.empty());
        if (!listAll && !problem) continue;
        s += format("  %-48s %4d surf  ", su.name.c_str(), su.surfaceCount);
        s += su.hasScript ? "script " + su.scriptOrigin : std::string("no script");
        s += ";  ";
        if (!su.imagePath.empty()) s += "image " + su.imageOrigin;
        else s += su.needsImage ? "image NOT FOUND" : "no image needed";
        s += "\n";
    }
    return s;
}

}  // namespace q3
