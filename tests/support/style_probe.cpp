#include "support/style_probe.h"

#include <fstream>
#include <iterator>
#include <sstream>

#include "common/strings.h"
#include "image/image.h"
#include "support/bsp_luxel_probe.h"

namespace q3test {

namespace {

std::string trimmed(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return {};
    const size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

}  // namespace

std::vector<StyleStageText> styleStagesOf(const std::string& script, const std::string& name) {
    std::vector<StyleStageText> out;
    std::istringstream in(script);
    std::string line;
    bool inShader = false;
    int depth = 0;
    StyleStageText stage;
    bool styled = false;
    while (std::getline(in, line)) {
        const std::string t = trimmed(line);
        if (!inShader) {
            inShader = q3::iequals(t, name);
            continue;
        }
        if (t.rfind("{", 0) == 0) {
            if (++depth == 2) {
                stage = StyleStageText{};
                styled = false;
            }
            continue;
        }
        if (t.rfind("}", 0) == 0) {
            if (depth == 2 && styled) out.push_back(stage);
            if (--depth == 0) break;
            continue;
        }
        if (depth != 2) continue;
        std::vector<std::string> w = q3::splitWhitespace(t);
        if (w.empty()) continue;
        if (q3::iequals(w[0], "map") && w.size() > 1) stage.map = w[1];
        if (q3::iequals(w[0], "rgbGen")) {
            const size_t c = t.find("// style ");
            if (c != std::string::npos) {
                styled = true;
                stage.style = std::atoi(t.c_str() + c + 9);
                stage.rgbGen = trimmed(t.substr(6, c - 6));
            }
        }
        if (q3::iequals(w[0], "tcMod") && w.size() >= 8 && q3::iequals(w[1], "transform")) {
            stage.ds = std::stof(w[6]);
            stage.dt = std::stof(w[7]);
        }
    }
    return out;
}

std::optional<StyledProbe> probeStyles(const q3::Bsp& bsp, const std::string& script,
                                       const std::filesystem::path& gameDir, const glm::vec3& point,
                                       const glm::vec3& normal) {
    std::optional<BspLuxelProbe> base = probeLightmap(bsp, point, normal);
    if (!base) return std::nullopt;
    StyledProbe out;
    out.surface = base->surface;
    out.staticValue = base->value;
    const q3::BspSurface& s = bsp.surfaces[size_t(base->surface)];
    const std::string name = bsp.shaders[size_t(s.shaderNum)].nameString();
    for (const StyleStageText& st : styleStagesOf(script, name)) {
        glm::vec3 rgb(0);
        const float ss = base->st[0] + st.ds, tt = base->st[1] + st.dt;
        if (st.map == "$lightmap") {
            rgb = samplePageBytes(bsp.lightmaps.data() + size_t(s.lightmapNum) * bsp.lightmapPageBytes(),
                                  bsp.lightmapPageSize, ss, tt);
        } else {
            std::ifstream f(gameDir / st.map, std::ios::binary);
            std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
            std::optional<q3::Image> img = q3::decodeImage(bytes, st.map);
            if (!img || img->width != img->height) return std::nullopt;
            std::vector<uint8_t> rgbPage(size_t(img->width) * size_t(img->height) * 3);
            for (size_t i = 0; i < size_t(img->width) * size_t(img->height); ++i)
                for (int c = 0; c < 3; ++c) rgbPage[i * 3 + size_t(c)] = img->rgba[i * 4 + size_t(c)];
            rgb = samplePageBytes(rgbPage.data(), img->width, ss, tt);
        }
        out.styles.push_back(st.style);
        out.values.push_back((rgb.x + rgb.y + rgb.z) / 3.0f);
    }
    return out;
}

}  // namespace q3test
