// Parses shader script text into ShaderInfo records.
#pragma once

#include <string>
#include <vector>

#include "common/log.h"
#include "shaders/shader_info.h"

namespace q3 {

// Malformed text produces warnings with `file` and the line; the parser
// resynchronises at the next shader and never throws.
// `file` is the game path stored with each shader; `where`, when given, is
// how warnings name the file ("/path/pak0.pk3:scripts/x.shader").
std::vector<ShaderInfo> parseShaderScript(const std::string& text, const std::string& file, Log& log,
                                          const std::string& where = {});

}  // namespace q3
