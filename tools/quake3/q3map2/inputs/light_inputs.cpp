#include "light_inputs.h"

#include "archived_bsp.h"
#include "custom_shader_origins.h"
#include "world_settings.h"

#include "bsp/bsp_file.h"
#include "common/strings.h"
#include "shader_usage.h"
#include <filesystem>

namespace q3 {

LightInputs loadLightInputs(const std::filesystem::path& mapArg, const CommonOptions& common, Log& log) {
    LightInputs in;
    in.paths = mapPathsFor(mapArg);
    std::error_code ec;
    if (std::filesystem::is_directory(in.paths.bsp, ec))
        throw std::runtime_error(format("%s: is a folder, not a BSP file", in.paths.bsp.string().c_str()));
    if (!std::filesystem::is_regular_file(in.paths.bsp, ec)) {
        std::string hint = iequals(mapArg.extension().string(), ".map") ? " (compile the .map with -bsp first)" : "";
        if (auto archived = findArchivedBsp(in.paths.bsp, common.game, log, false))
            hint += extractHint(*archived, in.paths.bsp);
        throw std::runtime_error(format("%s: no such BSP file%s", in.paths.bsp.string().c_str(), hint.c_str()));
    }
    in.bsp = readBspFile(in.paths.bsp);
    in.bsp.lightmapPageSize = common.profile->lightmapSize;
    restoreCustomShaders(in.bsp,
                         in.paths.bsp.parent_path().parent_path() / common.profile->shaderDir /
                             ("q3map2_" + in.paths.name + ".shader"),
                         in.paths.name, log);
    warnFormatMismatch(in.bsp, *common.profile, in.paths.bsp, log);
    in.entities = parseEntities(in.bsp.entityText(), in.paths.bsp.string() + " (entities)", log);
    in.placement = placeModelsAtOrigins(in.bsp, in.entities);
    if (!in.placement.models.empty())
        log.info(format("%zu brush models with an origin lit where their entities stand", in.placement.models.size()));
    in.lights = resolveLightEntities(in.entities, in.paths.map, readWorldSettings(in.entities).keepLights, log,
                                     isRaven(in.bsp.format));
    noteMapNewerThanBsp(in, log);
    if (auto srf = readSrfFile(in.paths.srf, log)) {
        in.extras = std::move(*srf);
        in.haveSrf = true;
    } else {
        // The normal case for a BSP that did not come with its build folder.
        log.info(format("note: no %s beside the BSP: surface sample sizes and lightmap axes come from shaders, "
                        "entity keys and planes",
                        in.paths.srf.filename().string().c_str()));
    }
    if (in.lights.lightCount == 0 && in.lights.lightSource.rfind("the BSP", 0) == 0)
        log.info(format("note: 0 light entities: the BSP has none (q3map2's BSP stage strips them unless worldspawn "
                        "has \"_keepLights\" \"1\") and there is no %s beside it, so only shaders (surface lights, "
                        "suns, sky light) light the map. Put the map's source %s next to the BSP to use its lights.",
                        in.paths.map.filename().string().c_str(), in.paths.map.filename().string().c_str()));
    VfsConfig vfsConfig = makeVfsConfig(common.game, in.paths.bsp, log);
    in.vfs = std::make_unique<Vfs>(Vfs::mount(vfsConfig, log));
    in.shaders = ShaderLibrary::load(*in.vfs, log, common.shaderOrder, common.profile->shaderDir);
    in.images = std::make_unique<ImageCache>(*in.vfs);
    ShaderUsage usage = analyzeShaderUsage(in.bsp, in.shaders, *in.vfs);
    for (const ShaderUse& su : usage.shaders) {
        // A shader only brush sides use (q3map2's "noshader", textures/NULL)
        // is never lit or drawn, so its missing image is no news.
        if (!su.hasScript && su.imagePath.empty()) {
            std::string msg = format("shader %s (%d surfaces): no script and no image found; lit as plain grey",
                                     su.name.c_str(), su.surfaceCount);
            if (su.surfaceCount > 0) log.warning(msg);
            else log.verbose(msg);
        }
        in.surfaceShaders.push_back(in.shaders.resolve(su.name));
        // A shader the map draws whose scripts disagree on its light.
        if (su.surfaceCount > 0)
            if (const auto* c = in.shaders.lightConflict(su.name)) {
                std::string defs;
                for (size_t k = 0; k < c->size(); ++k) defs += (k ? "; " : "") + (*c)[k] + (k == 0 ? " (used)" : "");
                log.warning(format("shader %s (%d surfaces) is defined %zu times with different light: %s "
                                   "(-shaderorder decides which is used)",
                                   su.name.c_str(), su.surfaceCount, c->size(), defs.c_str()));
            }
    }
    checkGameFilesFound(usage, in.shaders.files().size(), vfsConfig, *in.vfs, common.force);
    return in;
}

void noteMapNewerThanBsp(const LightInputs& in, Log& log) {
    if (in.lights.lightSource != in.paths.map.string()) return;
    std::error_code ec1, ec2;
    const auto mapTime = std::filesystem::last_write_time(in.paths.map, ec1);
    const auto bspTime = std::filesystem::last_write_time(in.paths.bsp, ec2);
    if (ec1 || ec2 || mapTime <= bspTime) return;
    log.info(format("note: %s was changed after %s was last written: its light entities are lit as they are now; "
                    "if brushes moved too, compile again with -bsp (the BSP's geometry is the old one)",
                    in.paths.map.filename().string().c_str(), in.paths.bsp.filename().string().c_str()));
}

void warnFormatMismatch(const Bsp& bsp, const GameProfile& game, const std::filesystem::path& file, Log& log) {
    if (bsp.format == game.format && bsp.version == game.bspVersion) return;
    // q3map2 refuses such a file; this stage lights it and writes it back
    // in its own format, with the light defaults of the -game given.
    log.warning(format("%s is %s version %d, but -game %s writes %s version %d: lit with %s's light defaults and "
                       "written back as %s %d (is -game right?)",
                       file.string().c_str(), bspFormatName(bsp.format), bsp.version, game.name,
                       bspFormatName(game.format), game.bspVersion, game.name, bspFormatName(bsp.format), bsp.version));
}

void checkGameFilesFound(const ShaderUsage& usage, size_t scriptFiles, const VfsConfig& config, const Vfs& vfs,
                         bool force, const char* consequence, const char* forceDoes) {
    size_t drawn = 0, unresolved = 0;
    for (const ShaderUse& su : usage.shaders) {
        if (!su.needsImage) continue;
        drawn += size_t(su.surfaceCount);
        if (!su.hasScript && su.imagePath.empty()) unresolved += size_t(su.surfaceCount);
    }
    bool noScripts = scriptFiles == 0 && unresolved > 0;
    bool mostMissing = drawn > 0 && unresolved * 2 > drawn;
    if (force || (!noScripts && !mostMissing)) return;
    std::string searched;
    for (const std::string& g : config.gameDirs)
        for (const std::filesystem::path& b : config.basePaths)
            searched += "\n  " + (b / g).string() + (std::filesystem::is_directory(b / g) ? "" : " (no such folder)");
    if (searched.empty()) searched = "\n  (no base path: give -fs_basepath)";
    throw std::runtime_error(format(
        "%zu of %zu drawn surfaces use shaders with neither a script nor an image (%zu shader scripts and %zu files "
        "found in all): the game's files were not found, and %s. Searched:%s\nGive -fs_basepath <the engine's folder> "
        "and -fs_game <mod> as the game runs the map, or -force to %s anyway.",
        unresolved, drawn, scriptFiles, vfs.fileCount(), consequence, searched.c_str(), forceDoes));
}

int firstShaderIndex(const Bsp& bsp, int shaderNum) {
    if (shaderNum < 0 || size_t(shaderNum) >= bsp.shaders.size()) return shaderNum;
    const std::string name = toLower(bsp.shaders[size_t(shaderNum)].nameString());
    for (int k = 0; k < shaderNum; ++k)
        if (toLower(bsp.shaders[size_t(k)].nameString()) == name) return k;
    return shaderNum;
}

}  // namespace q3
