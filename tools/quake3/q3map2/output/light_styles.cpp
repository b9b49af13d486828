#include "light_styles.h"

#include "common/strings.h"

namespace q3 {

namespace {

bool reaches(const LuxelStore& st) {
    for (const glm::vec3& c : st.light)
        if (c.x != 0 || c.y != 0 || c.z != 0) return true;
    return false;
}

}  // namespace

std::vector<std::vector<StyleSlot>> assignStyleSlots(const LightmapLayout& layout,
                                                     const std::vector<StyleLight>& layers, Log& log) {
    std::vector<std::vector<StyleSlot>> slots(layout.raws.size());
    size_t dropped = 0;
    for (size_t r = 0; r < layout.raws.size(); ++r)
        for (size_t k = 0; k < layers.size(); ++k) {
            if (r >= layers[k].stores.size() || !reaches(layers[k].stores[r])) continue;
            if (slots[r].size() + 1 >= size_t(kMaxLightmapStyles)) {
                if (dropped++ < 20) {
                    const uint32_t si = layout.raws[r].surfaces.empty() ? 0 : layout.raws[r].surfaces.front();
                    log.warning(format("lightmap of surface %u: hit the per-surface style limit (%d); style %d is "
                                       "left out of it",
                                       si, kMaxLightmapStyles, layers[k].style));
                }
                continue;
            }
            slots[r].push_back({layers[k].style, k});
        }
    if (dropped > 20) log.warning(format("%zu styled lightmaps left out in all (per-surface style limit)", dropped));
    return slots;
}

std::string styleStagesText(const std::vector<StyleStage>& stages) {
    std::string out = "\n\t// Q3Map2 custom lightstyle stage(s)\n";
    for (const StyleStage& s : stages) {
        out += "\t{\n\t\tmap " + s.map + "\n\t\tblendFunc GL_SRC_ALPHA GL_ONE\n";
        if (s.depthEqual) out += "\t\tdepthFunc equal\n";
        if (!s.rgbGen.empty()) out += format("\t\trgbGen %s // style %d\n", s.rgbGen.c_str(), s.style);
        if (!s.alphaGen.empty()) out += format("\t\talphaGen %s // style %d\n", s.alphaGen.c_str(), s.style);
        out += "\t\ttcGen lightmap\n";
        if (s.ds != 0 || s.dt != 0) out += format("\t\ttcMod transform 1 0 0 1 %1.5f %1.5f\n", double(s.ds), double(s.dt));
        out += "\t}\n";
    }
    return out;
}

std::string styleRgbGen(const Entity& world, int style) {
    std::string v = world.value(format("_style%drgbgen", style));
    return v.empty() ? "wave noise 0.5 1 0 5.37" : v;
}

std::string styleAlphaGen(const Entity& world, int style) { return world.value(format("_style%dalphagen", style)); }

}  // namespace q3
