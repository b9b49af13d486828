// Parses shader script text into ShaderInfo records.
#pragma once

#include <string>
#include <vector>

#include "common/log.h"
#include "shaders/shader_info.h"

namespace q3 {

// Malformed text produces warnings with `file` and the line; the parser
// resynchronises at the next shader and never throws.
std::vector<ShaderInfo> parseShaderScript(const std::string& text, const std::string& file, Log& log);

}  // namespace q3
