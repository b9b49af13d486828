#include "preview.h"
#include "common/memory_limit.h"

#include "archived_bsp.h"
#include "light_inputs.h"
#include "shader_usage.h"

#include "model_placement.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "bsp/bsp_file.h"
#include "bsp/entities.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "image/image.h"
#include "map_paths.h"
#include "preview_materials.h"
#include "preview_scene.h"
#include "shaders/shader_library.h"
#include "threads/thread_pool.h"
#include "vfs/vfs.h"

namespace q3 {

namespace {

// Where the camera goes when none is given: the intermission point with its
// angles, else the first spawn point at eye height (26 units up), else the
// middle of the world looking along +x.
std::optional<PreviewCamera> entityCamera(const std::vector<Entity>& ents, bool intermissionOnly) {
    auto cameraAt = [](const Entity& e, float up) {
        PreviewCamera c;
        auto o = e.vector3("origin");
        c.origin = glm::vec3(float((*o)[0]), float((*o)[1]), float((*o)[2]) + up);
        if (auto a = e.vector3("angles")) {
            c.pitchDegrees = float((*a)[0]);
            c.yawDegrees = float((*a)[1]);
        } else if (auto y = e.number("angle")) {
            c.yawDegrees = float(*y);
        }
        return c;
    };
    for (const Entity& e : ents)
        if (iequals(e.classname(), "info_player_intermission") && e.vector3("origin")) return cameraAt(e, 0);
    if (intermissionOnly) return std::nullopt;
    for (const Entity& e : ents) {
        std::string c = toLower(e.classname());
        if ((c == "info_player_deathmatch" || c == "info_player_start") && e.vector3("origin")) return cameraAt(e, 26);
    }
    return std::nullopt;
}

// The map's BSP from disk, or from the game's archives when only they hold
// it; nullopt (after the message) when neither does.
std::optional<Bsp> loadPreviewBsp(const MapPaths& paths, const CommandLine& cl, Log& log) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(paths.bsp, ec)) return readBspFile(paths.bsp);
    if (auto archived = findArchivedBsp(paths.bsp, cl.common.game, log, true))
        return parseBsp(archived->bytes, archived->origin);
    log.error(paths.bsp.string() + ": no such BSP file");
    return std::nullopt;
}

// The camera: -camera, else the map's intermission point or first spawn,
// else the world's centre; nullopt (after the message) when -camera
// intermission finds none.
std::optional<PreviewCamera> choosePreviewCamera(const PreviewOptions& o, const Bsp& bsp,
                                                 const std::vector<Entity>& ents, const MapPaths& paths, Log& log) {
    PreviewCamera cam;
    if (o.camera) {
        cam = *o.camera;
    } else if (auto c = entityCamera(ents, o.intermission)) {
        cam = *c;
    } else if (o.intermission) {
        log.error(paths.bsp.string() + ": no info_player_intermission to place the camera at (give -camera x y z yaw pitch)");
        return std::nullopt;
    } else if (!bsp.models.empty()) {
        const BspModel& w = bsp.models[0];
        cam.origin = glm::vec3((w.mins.x + w.maxs.x) / 2, (w.mins.y + w.maxs.y) / 2, (w.mins.z + w.maxs.z) / 2);
    }
    cam.fovXDegrees = o.fov;
    return cam;
}

}  // namespace

int previewMain(const CommandLine& cl, Log& log) {
    std::vector<std::string> errors;
    PreviewOptions o = parsePreviewOptions(cl.stageArgs, errors);
    for (const std::string& e : errors) log.error(e);
    if (!errors.empty()) return 2;
    auto t0 = std::chrono::steady_clock::now();
    MapPaths paths = mapPathsFor(o.map);
    try {
        std::optional<Bsp> loaded = loadPreviewBsp(paths, cl, log);
        if (!loaded) return 1;
        Bsp& bsp = *loaded;
        std::vector<Entity> ents = parseEntities(bsp.entityText(), paths.bsp.string() + " (entities)", log);
        placeModelsAtOrigins(bsp, ents);  // brush entities drawn where they stand, as the engine draws them
        std::optional<PreviewCamera> chosen = choosePreviewCamera(o, bsp, ents, paths, log);
        if (!chosen) return 1;
        const PreviewCamera cam = *chosen;
        if (!o.output.empty()) checkWritable(o.output);
        const std::filesystem::path sidecars = paths.bsp.parent_path() / paths.name;
        const int shift = o.settings.mapOverBrightBits - o.settings.overBrightBits;
        PreviewLighting lighting = o.source == PreviewSource::Rnm   ? rnmLighting(bsp, sidecars, shift)
                                   : o.source == PreviewSource::Hdr ? hdrLighting(bsp, sidecars, shift)
                                                                    : ldrLighting(bsp, shift);
        if (o.lightPages) {
            auto files = writeLightPages(bsp, sidecars, o.source != PreviewSource::Ldr, o.settings.exposure);
            const size_t pages = bsp.lightmapPageCount();
            log.info(format("preview: %zu lightmap page%s written to %s (%zu file%s)", pages, pages == 1 ? "" : "s",
                            sidecars.string().c_str(), files.size(), files.size() == 1 ? "" : "s"));
            if (o.output.empty()) return 0;
        }

        VfsConfig vc = makeVfsConfig(cl.common.game, paths.bsp, log);
        Vfs vfs = Vfs::mount(vc, log);
        ShaderLibrary shaders = ShaderLibrary::load(vfs, log, cl.common.shaderOrder, cl.common.profile->shaderDir);
        // As -light: a picture of untextured grey is no preview of the map.
        checkGameFilesFound(analyzeShaderUsage(bsp, shaders, vfs), shaders.files().size(), vc, vfs, cl.common.force,
                            "the picture would show untextured grey surfaces", "draw it");
        ImageCache images(vfs);
        PreviewMaterials mats(images, o.picmip, 1.0f / float(1 << o.settings.overBrightBits));
        mats.setWhiteImages(o.lightmapOnly);
        if (o.source == PreviewSource::Rnm) mats.enableBumps(vfs);
        std::vector<ShaderInfo> shaderInfos;
        for (const BspShader& s : bsp.shaders) shaderInfos.push_back(shaders.resolve(s.nameString()));
        std::vector<const PreviewMaterial*> materials(bsp.surfaces.size(), nullptr);
        std::vector<bool> drawn(bsp.surfaces.size(), false);
        for (size_t i = 0; i < bsp.surfaces.size(); ++i) {
            const BspSurface& s = bsp.surfaces[i];
            if (s.shaderNum < 0 || size_t(s.shaderNum) >= shaderInfos.size()) continue;
            const PreviewMaterial& m = mats.get(shaderInfos[size_t(s.shaderNum)], s.lightmapNum >= 0);
            if (!m.draw) continue;
            materials[i] = &m;
            drawn[i] = true;
        }
        PreviewScene scene = buildPreviewScene(bsp, drawn, lighting.vertexLight, o.backend);
        auto t1 = std::chrono::steady_clock::now();
        unsigned threads = unsigned(std::max(0, cl.common.threads));
        ThreadPool pool(threads);
        PreviewFrame frame = renderPreview(bsp, scene, materials, lighting, cam, o.settings, pool);
        auto t2 = std::chrono::steady_clock::now();
        writeFileAtomic(o.output, encodePngRgb(frame.width, frame.height, frame.rgb));
        double render = std::chrono::duration<double>(t2 - t1).count();
        log.info(format("preview: %s (%s) from (%.0f %.0f %.0f) yaw %.0f pitch %.0f, %dx%d, %zu triangles; setup %.2f s, "
                        "render %.2f s (%.2f M rays/s, %u threads); wrote %s",
                        paths.bsp.filename().string().c_str(), lighting.rnm() ? "rnm" : lighting.hdr ? "hdr" : "ldr", cam.origin.x, cam.origin.y, cam.origin.z,
                        cam.yawDegrees, cam.pitchDegrees, frame.width, frame.height, scene.triangles.size(),
                        std::chrono::duration<double>(t1 - t0).count(), render,
                        render > 0 ? double(frame.rays) / render / 1e6 : 0.0, pool.size(), o.output.c_str()));
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    return 0;
}

}  // namespace q3
