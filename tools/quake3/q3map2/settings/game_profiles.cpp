#include "game_profiles.h"

#include "common/strings.h"

namespace q3 {

namespace {

// The profiles as q3map2 defines them, in its order; each starts from
// quake3's values and sets what differs. First quake3 to etut.
void idTechProfiles(std::vector<GameProfile>& t) {
    auto add = [&](GameProfile g) { t.push_back(g); };
    GameProfile g;
    add(g);  // quake3
    g = {};
    g.name = "quakelive", g.homeDir = ".quakelive", g.bspVersion = 47;
    add(g);
    g = {};
    g.name = "nexuiz", g.gameDir = "data", g.homeDir = ".nexuiz", g.magic = "nexuiz";
    g.maxLightmapSurfaceVerts = 999, g.noStyles = true, g.keepLights = true;
    add(g);
    g = {};
    g.name = "xonotic", g.gameDir = "data", g.homeDir = ".xonotic", g.magic = "xonotic";
    g.maxLightmapSurfaceVerts = g.maxSurfaceVerts = g.maxSurfaceIndexes = 1048575;
    g.lightmapsRgb = g.texturesRgb = g.colorsRgb = true;
    g.noStyles = g.keepLights = true, g.patchShadows = true, g.deluxe = true;
    add(g);
    g = {};
    g.name = "tremulous", g.gameDir = "base", g.homeDir = ".tremulous", g.magic = "tremulous";
    add(g);
    g = {};
    g.name = "unvanquished", g.gameDir = "pkg", g.homeDir = ".local/share/unvanquished", g.magic = "unvanquished";
    g.maxLightmapSurfaceVerts = g.maxSurfaceVerts = g.maxSurfaceIndexes = 1048575, g.keepLights = true;
    add(g);
    g = {};
    g.name = "tenebrae", g.gameDir = "base", g.homeDir = ".tenebrae", g.magic = "tenebrae";
    g.maxLightmapSurfaceVerts = g.maxSurfaceVerts = 1024, g.maxSurfaceIndexes = 6144;
    g.lightmapSize = 512, g.gamma = 2.0f, g.noStyles = true, g.deluxe = true;
    add(g);
    g = {};
    g.name = "wolf", g.gameDir = "main", g.homeDir = ".wolf", g.magic = "wolf", g.bspVersion = 47, g.wolfLight = true;
    add(g);
    g = {};
    g.name = "et", g.gameDir = "etmain", g.homeDir = ".etwolf", g.magic = "et", g.bspVersion = 47, g.wolfLight = true;
    g.maxLightmapSurfaceVerts = g.maxSurfaceVerts = 1024, g.maxSurfaceIndexes = 6144;
    add(g);
    g = {};
    g.name = "etut", g.gameDir = "etut", g.homeDir = ".etwolf", g.magic = "et", g.bspVersion = 47;
    g.maxLightmapSurfaceVerts = g.maxSurfaceVerts = 1024, g.maxSurfaceIndexes = 6144;
    g.gamma = 2.2f, g.lightmapsRgb = true;
    add(g);
}

// Then ef to ja, and this build's own.
void otherProfiles(std::vector<GameProfile>& t) {
    auto add = [&](GameProfile g) { t.push_back(g); };
    GameProfile g;
    g.name = "ef", g.gameDir = "baseef", g.homeDir = ".ef", g.magic = "elite";
    add(g);
    g = {};
    g.name = "qfusion", g.gameDir = "base", g.homeDir = ".qfusion", g.magic = "qfusion";
    g.format = BspFormat::Fbsp, g.bspVersion = 1;
    g.maxLightmapSurfaceVerts = g.maxSurfaceVerts = 65535, g.maxSurfaceIndexes = 393210;
    g.lightmapSize = 512, g.lightmapsRgb = g.texturesRgb = g.colorsRgb = true, g.lightAngleHL = true;
    g.noStyles = g.keepLights = true, g.patchShadows = true, g.deluxe = true;
    add(g);
    g = {};
    g.name = "reaction", g.gameDir = "Boomstick", g.homeDir = ".Reaction", g.magic = "reaction";
    add(g);
    g = {};
    g.name = "darkplaces", g.gameDir = "id1", g.homeDir = ".darkplaces", g.magic = "darkplaces";
    g.maxLightmapSurfaceVerts = 999, g.exposure = 200, g.gridScale = 0.3f, g.gridAmbientScale = 0.6f;
    g.noStyles = g.keepLights = true;
    add(g);
    g = {};
    g.name = "dq", g.gameDir = "basedq", g.homeDir = ".dq", g.magic = "dq";
    g.gamma = 1.2f, g.exposure = 200, g.gridScale = 0.3f, g.gridAmbientScale = 0.6f;
    g.noStyles = g.keepLights = true, g.patchShadows = true, g.deluxe = true, g.deluxeMode = 1;
    add(g);
    g = {};
    g.name = "prophecy", g.gameDir = "base", g.homeDir = ".prophecy", g.magic = "prophecy";
    g.exposure = 200, g.gridScale = 0.4f, g.gridAmbientScale = 0.6f;
    g.noStyles = g.keepLights = true, g.patchShadows = true, g.deluxe = true;
    add(g);
    g = {};
    g.name = "sof2", g.gameDir = "base", g.homeDir = ".sof2", g.magic = "soldier";
    g.format = BspFormat::Rbsp, g.bspVersion = 1, g.emitFlares = true, g.shaderDir = "shaders";
    add(g);
    g.name = "jk2", g.homeDir = ".jk2", g.magic = "GameData";
    add(g);
    g.name = "ja", g.homeDir = ".ja";
    add(g);
    // This build's: OpenArena, Quake 3's light in its own folder.
    g = {};
    g.name = "oa", g.gameDir = "baseoa", g.homeDir = ".openarena", g.magic = "openarena";
    g.note = "this build's (q3map2 has none): OpenArena, quake3's light defaults; also -game openarena";
    add(g);
}

std::vector<GameProfile> buildProfiles() {
    std::vector<GameProfile> t;
    idTechProfiles(t);
    otherProfiles(t);
    return t;
}

}  // namespace

const std::vector<GameProfile>& gameProfiles() {
    static const std::vector<GameProfile> table = buildProfiles();
    return table;
}

const GameProfile* findGameProfile(const std::string& name) {
    const std::string n = iequals(name, "openarena") ? "oa" : iequals(name, "q3") ? "quake3" : name;
    for (const GameProfile& g : gameProfiles())
        if (iequals(n, g.name)) return &g;
    return nullptr;
}

std::string gameNames() {
    std::string out;
    for (const GameProfile& g : gameProfiles()) out += (out.empty() ? "" : ", ") + std::string(g.name);
    return out;
}

namespace {

std::string onOff(bool v) { return v ? "on" : "-"; }
std::string num(double v, double quake3) { return v == quake3 ? "-" : format("%g", v); }

}  // namespace

std::string gameProfilesMarkdown() {
    const GameProfile q3;
    std::string s =
        "# Games\n\n"
        "`-game <name>` picks the game: the folder the base game's files are in, the home folder, the BSP format "
        "the map must have, and the light defaults below. An option given on the command line overrides the "
        "game's default (`-gridscale` and `-gridambientscale` multiply it, as in q3map2); `-fs_game` only adds "
        "search folders. `-` is quake3's value.\n\n"
        "This file is generated from the profiles (`tools/quake3/q3map2/settings/game_profiles.cpp`) by "
        "`q3map2 -help games`; a test keeps it equal to that output.\n\n"
        "| -game | folder | home | BSP | lightmap | gamma | exposure | grid scale, ambient | sRGB light, textures, colours "
        "| wolf light | half-Lambert | no styles | keep lights | patch shadows | deluxe (mode) | surface verts, indexes |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const GameProfile& g : gameProfiles()) {
        const std::string grid = g.gridScale == q3.gridScale && g.gridAmbientScale == q3.gridAmbientScale
                                     ? "-"
                                     : format("%g, %g", double(g.gridScale), double(g.gridAmbientScale));
        const bool anySrgb = g.lightmapsRgb || g.texturesRgb || g.colorsRgb;
        const std::string srgb =
            anySrgb ? format("%s, %s, %s", g.lightmapsRgb ? "on" : "off", g.texturesRgb ? "on" : "off",
                             g.colorsRgb ? "on" : "off")
                    : "-";
        const bool limits = g.maxLightmapSurfaceVerts != q3.maxLightmapSurfaceVerts ||
                            g.maxSurfaceVerts != q3.maxSurfaceVerts || g.maxSurfaceIndexes != q3.maxSurfaceIndexes;
        s += format("| `%s` | %s | %s | %s %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                    g.name, g.gameDir, g.homeDir, bspFormatName(g.format), g.bspVersion,
                    num(g.lightmapSize, q3.lightmapSize).c_str(), num(g.gamma, q3.gamma).c_str(),
                    num(g.exposure, q3.exposure).c_str(), grid.c_str(), srgb.c_str(), onOff(g.wolfLight).c_str(),
                    onOff(g.lightAngleHL).c_str(), onOff(g.noStyles).c_str(), onOff(g.keepLights).c_str(),
                    onOff(g.patchShadows).c_str(),
                    g.deluxe ? format("on (%d)", g.deluxeMode).c_str() : "-",
                    limits ? format("%d, %d, %d", g.maxLightmapSurfaceVerts, g.maxSurfaceVerts, g.maxSurfaceIndexes).c_str()
                           : "-");
    }
    s += "\nNotes:\n\n";
    for (const GameProfile& g : gameProfiles())
        if (*g.note) s += format("- `%s`: %s.\n", g.name, g.note);
    s += "- The lightmap column is the engine's page size: a different `-lightmapsize` writes external pages.\n"
         "- sof2, jk2 and ja also emit flares in the BSP stage; their shaders live in `shaders/`, not `scripts/`.\n"
         "- The surface limits are those of q3map2's BSP stage when it merges surfaces (-meta: vertices of a lightmapped "
         "surface, of any surface, indexes); this build's -bsp makes no merged surfaces.\n"
         "- q3map2's game table also names patch subdivisions (4 for several games), but its stages start from 8 "
         "whatever the game, so the profiles leave it out.\n"
         "- An IBSP 46 map lit with a 47 game (or the other way round), or a Raven map with an IBSP game, is lit "
         "with the game's light defaults and written back in its own format and version, with a warning; "
         "q3map2 refuses it.\n";
    return s;
}

}  // namespace q3
