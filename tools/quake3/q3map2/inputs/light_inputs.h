// Everything the light stage reads before it lights anything: the BSP, its
// shaders through the VFS, the .srf surface extras and the light entities.
#pragma once

#include <memory>
#include <optional>

#include "bsp/bsp_types.h"
#include "bsp/entities.h"
#include "bsp/map_lights.h"
#include "bsp/srf_file.h"
#include "command_line.h"
#include "image/image.h"
#include "map_paths.h"
#include "model_placement.h"
#include "shaders/shader_library.h"
#include "vfs/vfs.h"

namespace q3 {

struct LightInputs {
    MapPaths paths;
    Bsp bsp;
    std::vector<Entity> entities;  // BSP entities, lights resolved per q3map2's rule
    ModelPlacement placement;      // brush models moved to their entity's origin (bsp is in world space)
    LightEntitySet lights;
    SurfaceExtras extras;
    bool haveSrf = false;
    std::unique_ptr<Vfs> vfs;  // stable address: the image cache refers to it
    ShaderLibrary shaders;
    std::vector<ShaderInfo> surfaceShaders;  // per BSP shader index
    std::unique_ptr<ImageCache> images;
};

// Throws BspError (bad BSP) or std::runtime_error (missing file); warns once
// for a missing .srf and for each shader with neither script nor image.
// Throws, before anything is lit, when the game's files were evidently not
// found (`force`, -force, goes on).
LightInputs loadLightInputs(const std::filesystem::path& mapArg, const CommonOptions& common, Log& log);

struct ShaderUsage;
// The game's files were not found when shader scripts are missing altogether
// while some shader needs one, or when most drawn surfaces use shaders with
// neither a script nor an image. Throws std::runtime_error naming every
// folder searched, unless `force`.
// A note when the light entities come from a .map changed after the BSP
// was last written (an edit since the BSP stage ran).
void noteMapNewerThanBsp(const LightInputs& in, Log& log);

void checkGameFilesFound(const ShaderUsage& usage, size_t scriptFiles, const VfsConfig& config, const Vfs& vfs,
                         bool force,
                         const char* consequence = "lighting now would replace the map's light with grey surfaces "
                                                   "and no surface lights",
                         const char* forceDoes = "light it");

// The first entry of the BSP's shader lump with the same name as entry
// `shaderNum` (names compared in any case): one index per shader, whatever
// flags its entries carry (a sky's suns and its surfaces meet by it).
int firstShaderIndex(const Bsp& bsp, int shaderNum);

// A warning when the BSP's format or version is not the one -game writes.
void warnFormatMismatch(const Bsp& bsp, const GameProfile& game, const std::filesystem::path& file, Log& log);

}  // namespace q3
