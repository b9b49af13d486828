// Parses shader script text into ShaderInfo records.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/log.h"
#include "shaders/shader_info.h"

namespace q3 {

// Malformed text produces warnings with `file` and the line; the parser
// resynchronises at the next shader and never throws.
// `file` is the game path stored with each shader; `where`, when given, is
// how warnings name the file ("/path/pak0.pk3:scripts/x.shader").
// A shader's body (the text after its opening brace, through its closing
// one) as q3map2 keeps it: "\n{", then each brace on a line of its own and
// the other tokens of a script line joined by spaces, every line indented a
// tab per brace level, and a final newline. q3map2 names the custom shaders
// it derives from a shader by a hash of this text.
std::string collectShaderText(std::string_view body);

std::vector<ShaderInfo> parseShaderScript(const std::string& text, const std::string& file, Log& log,
                                          const std::string& where = {});

}  // namespace q3
