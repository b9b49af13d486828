// Shaders of a map being compiled: script lookup, flags for the shader lump,
// and the image size texture coordinates are divided by.
#pragma once

#include "bsp_build.h"
#include "common/log.h"
#include "image/image.h"
#include "shaders/shader_library.h"
#include "vfs/vfs.h"

namespace q3 {

class BspShaderTable {
public:
    BspShaderTable(BuildMap& bm, const ShaderLibrary& lib, ImageCache& images, Log& log)
        : bm_(bm), lib_(lib), images_(images), log_(log) {}
    // Index into BuildMap::shaders; warns once for a shader with neither a
    // script nor an image.
    int resolve(const std::string& name);

private:
    BuildMap& bm_;
    const ShaderLibrary& lib_;
    ImageCache& images_;
    Log& log_;
};

}  // namespace q3
