// A BSP this stage lit before draws some surfaces with the custom shaders
// it made (light styles, -extlmhacksize: <map>/<32 hex digits>, written to
// scripts/q3map2_<map>.shader). Lit again, those surfaces must be lit and
// drawn as the shaders they were made from, or the old stages (old offsets,
// old pages) would stay: the script names each one's origin
// ("// from <shader>"), and the BSP's shader names are put back to them
// before anything reads them.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "bsp/bsp_types.h"
#include "common/log.h"

namespace q3 {

// custom shader name -> the shader it was made from, from a script's text.
std::map<std::string, std::string> customShaderOrigins(const std::string& scriptText);

// Renames the BSP's custom shaders of `mapName` back to their origins
// (script: the stage's custom shader file, if it exists). Returns how many
// lump entries were renamed; warns about custom shaders of the map whose
// origin is unknown (made by another tool: they keep their names).
size_t restoreCustomShaders(Bsp& bsp, const std::filesystem::path& script, const std::string& mapName, Log& log);

}  // namespace q3
