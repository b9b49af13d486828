#include "bsp_shaders.h"

#include "common/strings.h"

namespace q3 {

ShaderFlags shaderFlags(const ShaderInfo& si) {
    using namespace flags;
    ShaderFlags f;
    struct Rule {
        SurfaceParm parm;
        int32_t contents, surface;
        bool clearSolid;
    };
    static const Rule rules[] = {
        {ParmWater, ContentsWater | ContentsTranslucent, 0, true},
        {ParmSlime, ContentsSlime | ContentsTranslucent, 0, true},
        {ParmLava, ContentsLava | ContentsTranslucent, 0, true},
        {ParmFog, ContentsFog | ContentsTranslucent, 0, true},
        {ParmPlayerClip, ContentsPlayerClip, SurfNoDraw, true},
        {ParmBotClip, ContentsBotClip, SurfNoDraw, true},
        {ParmAreaPortal, ContentsAreaPortal, SurfNoDraw, true},
        {ParmClusterPortal, ContentsClusterPortal, SurfNoDraw, true},
        {ParmDoNotEnter, ContentsDoNotEnter, SurfNoDraw, true},
        {ParmOrigin, ContentsOrigin, SurfNoDraw, true},
        {ParmNonSolid, 0, SurfNonSolid, true},
        {ParmTrans, ContentsTranslucent, 0, false},
        {ParmDetail, ContentsDetail, 0, false},
        {ParmStructural, ContentsStructural, 0, false},
        {ParmSky, 0, SurfSky, false},
        {ParmNoDraw, 0, SurfNoDraw, false},
        {ParmHint, 0, SurfHint | SurfNoDraw, false},
        {ParmSkip, 0, SurfSkip | SurfNoDraw, false},
        {ParmNoLightmap, 0, SurfNoLightmap, false},
        {ParmPointLight, 0, SurfPointLight, false},
        {ParmNoImpact, 0, SurfNoImpact, false},
        {ParmNoMarks, 0, SurfNoMarks, false},
        {ParmSlick, 0, SurfSlick, false},
        {ParmMetalSteps, 0, SurfMetalSteps, false},
        {ParmNoSteps, 0, SurfNoSteps, false},
        {ParmNoDlight, 0, SurfNoDlight, false},
        {ParmDust, 0, SurfDust, false},
        {ParmLightFilter, 0, SurfLightFilter, false},
        {ParmAlphaShadow, 0, SurfAlphaShadow, false},
    };
    bool clear = false;
    for (const Rule& r : rules) {
        if (!si.has(r.parm)) continue;
        f.contents |= r.contents;
        f.surface |= r.surface;
        clear |= r.clearSolid;
    }
    if (clear) f.contents &= ~ContentsSolid;
    return f;
}

int BspShaderTable::resolve(const std::string& nameIn) {
    std::string name = normalizeGamePath(nameIn);
    std::string key = toLower(name);
    auto it = bm_.shaderIndex.find(key);
    if (it != bm_.shaderIndex.end()) return it->second;
    BuildShader s;
    s.name = name;
    s.info = lib_.resolve(name);
    s.flags = shaderFlags(s.info);
    // The image whose size scales texture coordinates: the editor image
    // first (what the mapper aligned textures against), then the shader's
    // own name and its stage images.
    std::vector<std::string> candidates = {s.info.editorImage, name, s.info.implicitImage};
    for (const ShaderStage& st : s.info.stages)
        if (!st.normalMap && !st.lightmapStage) candidates.push_back(st.map);
    candidates.push_back(s.info.lightImage);
    for (const std::string& cand : candidates) {
        if (cand.empty() || cand[0] == '$' || cand[0] == '*') continue;
        auto img = images_.get(cand);
        if (img && img->width > 0) {
            s.imageWidth = img->width;
            s.imageHeight = img->height;
            s.imageFound = true;
            break;
        }
    }
    bool drawn = !(s.flags.surface & flags::SurfNoDraw);
    if (!s.info.fromScript && !s.imageFound && drawn)
        log_.warning(format("shader %s: no script and no image found; texture coordinates assume 64x64", name.c_str()));
    int index = int(bm_.shaders.size());
    bm_.shaders.push_back(std::move(s));
    bm_.shaderIndex[key] = index;
    return index;
}

}  // namespace q3
