#include "preview.h"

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

std::optional<float> floatArg(const std::string& s) {
    auto v = parseNumber(s);
    if (!v) return std::nullopt;
    return float(*v);
}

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

}  // namespace

PreviewOptions parsePreviewOptions(const std::vector<std::string>& args, std::vector<std::string>& errors) {
    PreviewOptions o;
    std::vector<std::string> files;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string a = toLower(args[i]);
        auto need = [&](size_t n) {
            if (i + n < args.size()) return true;
            errors.push_back(format("%s needs %zu value%s", args[i].c_str(), n, n == 1 ? "" : "s"));
            i = args.size();
            return false;
        };
        if (a == "-camera") {
            if (i + 1 < args.size() && iequals(args[i + 1], "intermission")) {
                o.intermission = true;
                ++i;
                continue;
            }
            if (!need(5)) break;
            float v[5];
            bool ok = true;
            for (int k = 0; k < 5; ++k) {
                auto f = floatArg(args[i + 1 + size_t(k)]);
                ok = ok && f.has_value();
                v[k] = f.value_or(0);
            }
            if (!ok) errors.push_back("-camera wants x y z yaw pitch (numbers) or the word intermission");
            PreviewCamera c;
            c.origin = glm::vec3(v[0], v[1], v[2]);
            c.yawDegrees = v[3];
            c.pitchDegrees = v[4];
            o.camera = c;
            i += 5;
        } else if (a == "-size") {
            if (!need(1)) break;
            const std::string& s = args[++i];
            size_t x = s.find_first_of("xX");
            auto w = x == std::string::npos ? std::nullopt : parseInteger(s.substr(0, x));
            auto h = x == std::string::npos ? std::nullopt : parseInteger(s.substr(x + 1));
            if (!w || !h || *w < 1 || *h < 1 || *w > 16384 || *h > 16384)
                errors.push_back(format("-size \"%s\": give width x height, e.g. 640x360", s.c_str()));
            else {
                o.settings.width = int(*w);
                o.settings.height = int(*h);
            }
        } else if (a == "-fov") {
            if (!need(1)) break;
            auto f = floatArg(args[++i]);
            if (!f || *f <= 1 || *f >= 179) errors.push_back(format("-fov \"%s\": degrees between 1 and 179", args[i].c_str()));
            else o.fov = *f;
        } else if (a == "-samples") {
            if (!need(1)) break;
            auto n = parseInteger(args[++i]);
            if (!n || *n < 1 || *n > 16) errors.push_back(format("-samples \"%s\": 1 to 16 per pixel side", args[i].c_str()));
            else o.settings.samples = int(*n);
        } else if (a == "-lightmaponly") {
            o.lightmapOnly = true;
        } else if (a == "-picmip") {
            if (!need(1)) break;
            auto n = parseInteger(args[++i]);
            if (!n || *n < 0 || *n > 4) errors.push_back(format("-picmip \"%s\": 0 to 4", args[i].c_str()));
            else o.picmip = int(*n);
        } else if (a == "-overbrightbits" || a == "-mapoverbrightbits") {
            if (!need(1)) break;
            auto n = parseInteger(args[++i]);
            if (!n || *n < 0 || *n > 4) errors.push_back(format("%s \"%s\": 0 to 4", a.c_str(), args[i].c_str()));
            else if (a == "-overbrightbits") o.settings.overBrightBits = int(*n);
            else o.settings.mapOverBrightBits = int(*n);
        } else if (a == "-source") {
            if (!need(1)) break;
            std::string s = toLower(args[++i]);
            if (s == "ldr") o.source = PreviewSource::Ldr;
            else if (s == "hdr") o.source = PreviewSource::Hdr;
            else if (s == "rnm") o.source = PreviewSource::Rnm;
            else errors.push_back(format("-source %s: ldr (the BSP's lightmaps), hdr (the -hdr sidecars) or rnm (-rnm's basis lightmaps)", s.c_str()));
        } else if (a == "-exposure") {
            if (!need(1)) break;
            auto f = floatArg(args[++i]);
            if (!f || std::fabs(*f) > 32) errors.push_back(format("-exposure \"%s\": stops, -32 to 32", args[i].c_str()));
            else o.settings.exposure = *f;
        } else if (a == "-lightpages") {
            o.lightPages = true;
        } else if (a == "-trace") {
            if (!need(1)) break;
            std::string s = toLower(args[++i]);
            if (s == "embree") o.backend = TraceBackendKind::Embree;
            else if (s == "native") o.backend = TraceBackendKind::Native;
            else errors.push_back(format("-trace %s: embree or native", s.c_str()));
        } else if (!a.empty() && a[0] == '-') {
            errors.push_back(format("unknown preview option \"%s\" (q3map2 -help preview)", args[i].c_str()));
        } else {
            files.push_back(args[i]);
        }
    }
    if (files.size() == 2 || (o.lightPages && files.size() == 1)) {
        o.map = files[0];
        if (files.size() == 2) o.output = files[1];
    } else {
        errors.push_back("-preview needs the map and the picture: q3map2 -preview [options] maps/name.bsp out.png");
    }
    o.settings.samples = std::max(1, o.settings.samples);
    return o;
}

std::string previewHelp() {
    return "q3map2 -preview [options] <map.bsp> [<out.png>]: draws the lit map as ioquake3's renderer does\n"
           "  -camera x y z yaw pitch   eye and Quake angles (yaw 0 = +x, pitch > 0 looks down)\n"
           "  -camera intermission      the map's info_player_intermission (the default when it has one;\n"
           "                            else the first spawn point, 26 units up)\n"
           "  -size WxH                 picture size (default 640x360)\n"
           "  -fov F                    horizontal field of view in degrees (default 90)\n"
           "  -samples N                N x N rays a pixel (default 1)\n"
           "  -lightmaponly             white textures: the lighting alone (the engine's r_lightmap 1)\n"
           "  -picmip N                 the engine's r_picmip (default 0, OpenArena's; 1 halves textures)\n"
           "  -overbrightbits N         the engine's r_overBrightBits (default 1, a fullscreen client)\n"
           "  -mapoverbrightbits N      the engine's r_mapOverBrightBits (default 2)\n"
           "  -source ldr               the BSP's lightmaps and vertex colours, as the engine shows them (default)\n"
           "  -source hdr               the HDR sidecars of -light -hdr (maps/<map>/lm_NNNN.exr, vertexlight.q3lf),\n"
           "                            unclamped, then -exposure and a filmic shoulder instead of the clamp\n"
           "  -source rnm               the HDR sidecars with -rnm's basis lightmaps, recombined per pixel with each\n"
           "                            bumped shader's normal map (or SSBump image), as a renderer would\n"
           "  -exposure E               stops of exposure for -source hdr and rnm (default 0)\n"
           "  -lightpages               also write every lightmap page as a PNG in maps/<map>/ (lm_NNNN.png;\n"
           "                            with -source hdr or rnm lm_NNNN_hdr.png, and lm_NNNN_rnm.png: the basis\n"
           "                            pages in false colour); the picture is then optional\n"
           "  -trace embree|native      ray tracer (default embree)\n";
}

int previewMain(const CommandLine& cl, Log& log) {
    std::vector<std::string> errors;
    PreviewOptions o = parsePreviewOptions(cl.stageArgs, errors);
    for (const std::string& e : errors) log.error(e);
    if (!errors.empty()) return 2;
    auto t0 = std::chrono::steady_clock::now();
    MapPaths paths = mapPathsFor(o.map);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(paths.bsp, ec)) {
        log.error(paths.bsp.string() + ": no such BSP file");
        return 1;
    }
    try {
        Bsp bsp = readBspFile(paths.bsp);
        std::vector<Entity> ents = parseEntities(bsp.entityText(), paths.bsp.string() + " (entities)", log);
        PreviewCamera cam;
        if (o.camera) {
            cam = *o.camera;
        } else if (auto c = entityCamera(ents, o.intermission)) {
            cam = *c;
        } else if (o.intermission) {
            log.error(paths.bsp.string() + ": no info_player_intermission to place the camera at (give -camera x y z yaw pitch)");
            return 1;
        } else if (!bsp.models.empty()) {
            const BspModel& w = bsp.models[0];
            cam.origin = glm::vec3((w.mins.x + w.maxs.x) / 2, (w.mins.y + w.maxs.y) / 2, (w.mins.z + w.maxs.z) / 2);
        }
        cam.fovXDegrees = o.fov;
        if (!o.output.empty()) checkWritable(o.output);
        const std::filesystem::path sidecars = paths.bsp.parent_path() / paths.name;
        const int shift = o.settings.mapOverBrightBits - o.settings.overBrightBits;
        PreviewLighting lighting = o.source == PreviewSource::Rnm   ? rnmLighting(bsp, sidecars, shift)
                                   : o.source == PreviewSource::Hdr ? hdrLighting(bsp, sidecars, shift)
                                                                    : ldrLighting(bsp, shift);
        if (o.lightPages) {
            auto files = writeLightPages(bsp, sidecars, o.source != PreviewSource::Ldr, o.settings.exposure);
            log.info(format("preview: %zu lightmap page%s written to %s", files.size(), files.size() == 1 ? "" : "s",
                            sidecars.string().c_str()));
            if (o.output.empty()) return 0;
        }

        VfsConfig vc = makeVfsConfig(cl.common.game, paths.bsp, log);
        Vfs vfs = Vfs::mount(vc, log);
        ShaderLibrary shaders = ShaderLibrary::load(vfs, log, cl.common.shaderOrder);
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
        log.error(e.what());
        return 1;
    }
    return 0;
}

}  // namespace q3
