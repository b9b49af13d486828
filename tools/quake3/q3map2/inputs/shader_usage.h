// Which shaders a BSP uses, and where each one's script and image were
// found (or that they were not): shared by -info and the light stage.
#pragma once

#include <string>
#include <vector>

#include "bsp/bsp_types.h"
#include "image/image.h"
#include "shaders/shader_library.h"

namespace q3 {

struct ShaderUse {
    std::string name;
    int surfaceCount = 0;
    bool hasScript = false;
    std::string scriptFile;  // game path of the script
    std::string scriptOrigin;
    std::string imagePath;   // empty when no image was found
    std::string imageOrigin;
    bool needsImage = true;  // false for nodraw / sky / no-draw-style shaders
};

struct ShaderUsage {
    std::vector<ShaderUse> shaders;  // in BSP shader order
    size_t withScript = 0, implicitWithImage = 0, imagesFound = 0, imagesMissing = 0, unresolved = 0;
};

ShaderUsage analyzeShaderUsage(const Bsp& bsp, const ShaderLibrary& library, const Vfs& vfs);
std::string describeShaderUsage(const ShaderUsage& usage, bool listAll);

}  // namespace q3
