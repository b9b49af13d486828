// Every game q3map2 serves, as data: its folders, its BSP format and the
// light defaults -game gives (an explicit option overrides them). One
// table; -help lists it and docs/games.md shows it side by side.
#pragma once

#include <string>
#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

struct GameProfile {
    const char* name = "quake3";    // -game
    const char* gameDir = "baseq3"; // the base game's folder
    const char* homeDir = ".q3a";   // under $HOME
    const char* magic = "quake";    // a word in the map's path that locates the base path
    const char* shaderDir = "scripts";  // where the shader scripts are
    BspFormat format = BspFormat::Ibsp;
    int bspVersion = 46;
    // BSP stage limits and defaults.
    int maxLightmapSurfaceVerts = 64, maxSurfaceVerts = 999, maxSurfaceIndexes = 6000;
    bool emitFlares = false;
    bool keepLights = false;
    // Light defaults.
    bool wolfLight = false;      // linear falloff by default (-wolf)
    int lightmapSize = 128;      // the engine's page size: others go external
    float gamma = 1, exposure = 0, compensate = 1;
    float gridScale = 1, gridAmbientScale = 1;
    bool lightmapsRgb = false, texturesRgb = false, colorsRgb = false;  // sRGB lightmaps, textures, colours
    bool lightAngleHL = false;   // half-Lambert angle attenuation
    bool noStyles = false;
    bool patchShadows = false;
    bool deluxe = false;
    int deluxeMode = 0;          // 0 world space, 1 tangent space
    const char* note = "";       // what this build adds to q3map2's profile
};

// Every profile, in q3map2's order (quake3 first: the default).
const std::vector<GameProfile>& gameProfiles();

// The profile -game `name` selects (case does not matter), or null.
const GameProfile* findGameProfile(const std::string& name);

// "quake3, quakelive, ..." for messages.
std::string gameNames();

// docs/games.md: the profiles side by side.
std::string gameProfilesMarkdown();

}  // namespace q3
