#include "custom_shaders.h"

#include <algorithm>
#include <cctype>

#include "common/md4.h"
#include "common/strings.h"

namespace q3 {

std::string customShaderSource(const ShaderInfo& si) {
    if (!si.q3map2Text.empty()) return si.q3map2Text;
    return "\n{ // Q3Map2 defaulted\n\t{\n\t\tmap $lightmap\n\t\trgbGen identity\n\t}\n\tq3map_styleMarker\n\t{\n\t\tmap " +
           si.name + ".tga\n\t\tblendFunc GL_DST_COLOR GL_ZERO\n\t\trgbGen identity\n\t}\n}\n";
}

namespace {

size_t findNoCase(const std::string& text, const std::string& find) {
    auto it = std::search(text.begin(), text.end(), find.begin(), find.end(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
    });
    return it == text.end() ? std::string::npos : size_t(it - text.begin());
}

}  // namespace

std::string CustomShaders::make(const ShaderInfo& si, const std::string& find, const std::string& replace) {
    const std::string source = customShaderSource(si);
    const size_t at = findNoCase(source, find);
    if (at == std::string::npos) return {};
    const std::string text = source.substr(0, at) + replace + source.substr(at + find.size());
    const auto digest = md4(reinterpret_cast<const uint8_t*>(text.data()), text.size());
    std::string name = mapName_ + "/";
    for (uint8_t b : digest) name += format("%02X", unsigned(b));
    if (text_.emplace(name, text).second) {
        order_.push_back(name);
        origin_[name] = si.name;
    }
    return name;
}

std::string CustomShaders::script() const {
    std::string out = "// Shaders the light stage made for maps/" + mapName_ +
                      ".bsp; every relight writes this file again.\n\n";
    for (const std::string& name : order_) out += "// from " + origin_.at(name) + "\n" + name + text_.at(name) + "\n";
    return out;
}

}  // namespace q3
