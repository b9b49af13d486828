// q3map2's custom shaders: copies of a surface's shader with one piece of its
// text replaced (the lightmap stage's image for -extlmhacksize; light styles'
// stages later), each named <map>/<MD4 of its text in hex>, so a map built by
// either tool names them alike, and written together to
// <shader folder>/q3map2_<map>.shader beside the maps folder.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "shaders/shader_info.h"

namespace q3 {

// The text q3map2 derives a custom shader from: the script's text as it
// keeps it (ShaderInfo::q3map2Text), or for a shader without a script its
// default one (a lightmap stage, then the shader's image over it).
std::string customShaderSource(const ShaderInfo& si);

class CustomShaders {
public:
    explicit CustomShaders(std::string mapName) : mapName_(std::move(mapName)) {}

    // The name of the copy of `si` whose first `find` (in any case) is
    // `replace`; empty when the text has no `find` (the surface keeps its
    // own shader, as in q3map2). The same text gives the same name once.
    std::string make(const ShaderInfo& si, const std::string& find, const std::string& replace);

    bool empty() const { return order_.empty(); }
    // The script file: a comment naming the map, then every custom shader in
    // the order they were made (q3map2's order), each after a comment line
    // "// from <shader>" naming the shader it was made from, which a later
    // relight of the same BSP reads back (custom_shader_origins.h).
    std::string script() const;

private:
    std::string mapName_;
    std::vector<std::string> order_;
    std::map<std::string, std::string> text_;
    std::map<std::string, std::string> origin_;
};

}  // namespace q3
