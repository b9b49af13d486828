#include "archived_bsp.h"
#include "common/memory_limit.h"
#include "info.h"

#include "map_keys.h"
#include "world_settings.h"

#include <map>

#include "bsp/bsp_file.h"
#include "bsp/bsp_info.h"
#include "bsp/entities.h"
#include "bsp/map_lights.h"
#include "common/strings.h"
#include "map_paths.h"
#include "shader_usage.h"

namespace q3 {

namespace {

std::string describeEntities(const std::vector<Entity>& ents) {
    std::map<std::string, int> byClass;
    for (const Entity& e : ents) ++byClass[e.classname()];
    std::string s = format("entities: %zu\n", ents.size());
    for (const auto& kv : byClass) s += format("  %-32s %d\n", kv.first.c_str(), kv.second);
    if (!ents.empty()) {
        if (const std::string* v = ents.front().find("_q3map2_cmdline"))
            s += format("  worldspawn _q3map2_cmdline = \"%s\"\n", v->c_str());
        for (const MapKey* k : mapKeys())
            if (k->scope == KeyScope::World || k->scope == KeyScope::Entity)
                if (const char* name = k->present(ents.front()))
                    s += format("  worldspawn %s = \"%s\"\n", name, ents.front().value(name).c_str());
    }
    return s;
}

}  // namespace

int infoMain(const CommandLine& cl, Log& log) {
    if (cl.files.empty()) {
        log.error("-info needs at least one BSP file");
        return 2;
    }
    bool listAll = true;  // every shader, with where it was found
    for (const std::string& a : cl.stageArgs) {
        if (iequals(a, "-shaders")) listAll = true;
        else log.warning(format("-info: option %s is not known; ignored", a.c_str()));
    }
    int failures = 0;
    for (const std::string& f : cl.files) {
        MapPaths paths = mapPathsFor(f);
        Bsp bsp;
        try {
            if (auto archived = findArchivedBsp(paths.bsp, cl.common.game, log, true))
                bsp = parseBsp(archived->bytes, archived->origin);
            else
                bsp = readBspFile(paths.bsp);
        } catch (const BspError& e) {
            log.error(errorMessage(e));
            ++failures;
            continue;
        }
        std::string out = describeBsp(bsp, paths.bsp.string());
        std::vector<Entity> ents = parseEntities(bsp.entityText(), paths.bsp.string() + " (entities)", log);
        out += describeEntities(ents);
        LightEntitySet lights = resolveLightEntities(ents, paths.map, readWorldSettings(ents).keepLights, log);
        out += format("light entities: %zu, from %s\n", lights.lightCount, lights.lightSource.c_str());
        std::error_code ec;
        out += format(".srf: %s\n", std::filesystem::exists(paths.srf, ec) ? paths.srf.string().c_str()
                                                                             : "not found (defaults will be derived)");

        VfsConfig vc = makeVfsConfig(cl.common.game, paths.bsp, log);
        Vfs vfs = Vfs::mount(vc, log);
        std::string dirs;
        for (const auto& g : vc.gameDirs) dirs += (dirs.empty() ? "" : ", ") + g;
        out += format("vfs: %zu sources, %zu files (game dirs: %s)\n", vfs.sources().size(), vfs.fileCount(),
                      dirs.c_str());
        for (const auto& src : vfs.sources())
            if (src.files > 0) out += format("  %-60s %6zu files\n", src.description.c_str(), src.files);
        ShaderLibrary lib = ShaderLibrary::load(vfs, log, cl.common.shaderOrder, cl.common.profile->shaderDir);
        out += format("shader scripts: %zu files, %zu shaders (%zu duplicate definitions ignored)\n",
                      lib.fileCount(), lib.size(), lib.duplicateCount());
        ShaderUsage usage = analyzeShaderUsage(bsp, lib, vfs);
        out += describeShaderUsage(usage, listAll || log.isVerbose());
        log.info(out);
    }
    return failures ? 1 : 0;
}

}  // namespace q3
