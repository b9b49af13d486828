#include "bsp.h"
#include "common/memory_limit.h"

#include "command_line.h"
#include "map_keys.h"

#include <chrono>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "bsp/bsp_raven.h"
#include "bsp/entities.h"
#include "bsp/srf_file.h"
#include "bsp_brushes.h"
#include "bsp_faces.h"
#include "bsp_origin_brushes.h"
#include "bsp_shaders.h"
#include "bsp_surfaces.h"
#include "bsp_tree_build.h"
#include "common/progress.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "map_paths.h"

namespace q3 {

namespace {

Vec3f v3(const glm::dvec3& v) { return {float(v.x), float(v.y), float(v.z)}; }

void boundsOf(const BuildSurface& s, glm::dvec3& mins, glm::dvec3& maxs) {
    for (const BspDrawVert& v : s.verts) {
        glm::dvec3 p(v.xyz.x, v.xyz.y, v.xyz.z);
        mins = glm::min(mins, p);
        maxs = glm::max(maxs, p);
    }
}

// q3map2's rule for which surfaces get a lightmap: planar faces and patches
// whose shader does not ask for vertex light (nolightmap, pointlight).
bool lightmapped(const BuildSurface& s, const BuildShader& sh) {
    if (s.type != SurfacePlanar && s.type != SurfacePatch) return false;
    return !sh.info.has(ParmNoLightmap) && !sh.info.has(ParmPointLight);
}

// A patch whose control points all lie on one plane (within q3map2's 0.1
// units): its normal, else zero.
glm::dvec3 flatPatchNormal(const BuildSurface& s) {
    for (const BspDrawVert& v : s.verts) {
        glm::dvec3 n(v.normal.x, v.normal.y, v.normal.z);
        if (glm::length(n) == 0) continue;
        double d = glm::dot(n, glm::dvec3(v.xyz.x, v.xyz.y, v.xyz.z));
        for (const BspDrawVert& w : s.verts)
            if (std::fabs(glm::dot(n, glm::dvec3(w.xyz.x, w.xyz.y, w.xyz.z)) - d) > 0.1) return glm::dvec3(0);
        return n;
    }
    return glm::dvec3(0);
}

// The shader lump entry a brush's contents are read from: a side whose
// shader has exactly the brush's contents, else its first side's.
int contentShader(const BuildMap& bm, const BuildBrush& b) {
    for (const BuildSide& s : b.sides)
        if (!s.bevel && bm.shaders[size_t(s.shader)].flags.contents == b.contents) return s.shader;
    return b.shader;
}

}  // namespace

namespace {

// The map as the options leave it: -nodetail drops detail brushes,
// -nocurves patches.
MapFile readFilteredMap(const std::filesystem::path& mapFile, const BspOptions& opt) {
    MapFile map = readMapFile(mapFile);
    if (opt.noDetail)
        for (MapEntity& e : map.entities)
            e.brushes.erase(std::remove_if(e.brushes.begin(), e.brushes.end(),
                                           [](const MapBrush& b) {
                                               for (const MapBrushSide& s : b.sides)
                                                   if (s.contents & flags::ContentsDetail) return true;
                                               return false;
                                           }),
                            e.brushes.end());
    if (opt.noCurves)
        for (MapEntity& e : map.entities) e.patches.clear();
    return map;
}

// Model numbers: the world 0, then each entity with brushes or patches; the
// surfaces and brushes are ordered by model. Returns each entity's model
// (-1: none).
std::vector<int> orderByModel(BuildMap& bm) {
    for (size_t ei = 1; ei < bm.map.entities.size(); ++ei) {
        const MapEntity& e = bm.map.entities[ei];
        if (owningEntity(bm, int(ei)) != int(ei)) continue;
        if (!e.brushes.empty() || !e.patches.empty()) bm.modelEntities.push_back(int(ei));
    }
    std::vector<int> modelOf(bm.map.entities.size(), -1);
    modelOf[0] = 0;
    for (size_t m = 0; m < bm.modelEntities.size(); ++m) modelOf[size_t(bm.modelEntities[m])] = int(m + 1);
    auto modelRank = [&](int entity) { return modelOf[size_t(entity)] < 0 ? 1 << 30 : modelOf[size_t(entity)]; };
    std::stable_sort(bm.surfaces.begin(), bm.surfaces.end(), [&](const BuildSurface& a, const BuildSurface& b) {
        return modelRank(a.entity) < modelRank(b.entity);
    });
    std::stable_sort(bm.brushes.begin(), bm.brushes.end(), [&](const BuildBrush& a, const BuildBrush& b) {
        return modelRank(a.entity) < modelRank(b.entity);
    });
    return modelOf;
}

// Shaders, planes, the tree's nodes and leafs, and the brushes.
void emitTreeAndBrushes(const BuildMap& bm, const BuiltTree& tree, Bsp& out) {
    for (const BuildShader& sh : bm.shaders) {
        BspShader s{};
        std::snprintf(s.name, sizeof(s.name), "%s", sh.name.c_str());
        s.surfaceFlags = sh.flags.surface;
        s.contentFlags = sh.flags.contents;
        out.shaders.push_back(s);
    }
    out.planes = bm.planes.all();
    for (const TreeNode& n : tree.nodes) {
        BspNode o{};
        o.planeNum = n.planeNum;
        o.children[0] = n.children[0];
        o.children[1] = n.children[1];
        for (int i = 0; i < 3; ++i) {
            o.mins[i] = int32_t(std::floor(n.mins[i])) - 1;
            o.maxs[i] = int32_t(std::ceil(n.maxs[i])) + 1;
        }
        out.nodes.push_back(o);
    }
    int cluster = 0;
    for (const TreeLeaf& l : tree.leafs) {
        BspLeaf o{};
        o.cluster = l.opaque ? -1 : cluster++;
        o.area = l.opaque ? -1 : 0;
        for (int i = 0; i < 3; ++i) {
            o.mins[i] = int32_t(std::floor(l.mins[i])) - 1;
            o.maxs[i] = int32_t(std::ceil(l.maxs[i])) + 1;
        }
        o.firstLeafSurface = int32_t(out.leafSurfaces.size());
        o.numLeafSurfaces = int32_t(l.surfaces.size());
        out.leafSurfaces.insert(out.leafSurfaces.end(), l.surfaces.begin(), l.surfaces.end());
        o.firstLeafBrush = int32_t(out.leafBrushes.size());
        o.numLeafBrushes = int32_t(l.brushes.size());
        out.leafBrushes.insert(out.leafBrushes.end(), l.brushes.begin(), l.brushes.end());
        out.leafs.push_back(o);
    }
    for (const BuildBrush& b : bm.brushes) {
        BspBrush o{int32_t(out.brushSides.size()), int32_t(b.sides.size()), contentShader(bm, b)};
        for (const BuildSide& s : b.sides) out.brushSides.push_back({s.planeNum, s.shader});
        out.brushes.push_back(o);
    }
}

// Surfaces, drawverts and indexes, and the .srf record of each surface.
SurfaceExtras emitSurfaces(const BuildMap& bm, Bsp& out) {
    SurfaceExtras extras;
    extras.defaults.sampleSize = 16;
    for (const BuildSurface& s : bm.surfaces) {
        const BuildShader& sh = bm.shaders[size_t(s.shader)];
        BspSurface o{};
        o.shaderNum = s.shader;
        o.fogNum = -1;
        o.surfaceType = s.type;
        o.firstVert = int32_t(out.drawVerts.size());
        o.numVerts = int32_t(s.verts.size());
        o.firstIndex = int32_t(out.drawIndexes.size());
        o.numIndexes = int32_t(s.indexes.size());
        // As q3map2's BSP stage: every surface waits for the light stage.
        o.lightmapNum = kLightmapByVertex;
        if (s.type == SurfacePatch) {
            glm::dvec3 mins(1e30), maxs(-1e30);
            boundsOf(s, mins, maxs);
            o.lightmapVecs[0] = v3(mins);
            o.lightmapVecs[1] = v3(maxs);
            o.lightmapVecs[2] = v3(flatPatchNormal(s));
            o.patchWidth = s.patchWidth;
            o.patchHeight = s.patchHeight;
        } else if (s.type == SurfacePlanar) {
            o.lightmapVecs[2] = v3(s.planeNormal);
        }
        out.drawVerts.insert(out.drawVerts.end(), s.verts.begin(), s.verts.end());
        out.drawIndexes.insert(out.drawIndexes.end(), s.indexes.begin(), s.indexes.end());
        out.surfaces.push_back(o);

        // The .srf as q3map2's BSP stage fills it: vertex-lit surfaces have
        // no sample size or axis; lightmapped ones the shader's axis, else
        // the plane's, else (curved patches) the axis all normals face.
        SurfaceExtra se = extras.defaults;
        se.shader = sh.name;
        se.entity = s.entity;
        se.castShadows = s.castShadows;
        se.receiveShadows = s.receiveShadows;
        se.longestCurve = s.longestCurve;
        if (lightmapped(s, sh)) {
            se.sampleSize = s.sampleSize > 0 ? s.sampleSize : extras.defaults.sampleSize;
            glm::dvec3 axis = s.lightmapAxis;
            if (sh.info.lightmapAxis) {
                const auto& a = *sh.info.lightmapAxis;
                axis = glm::dvec3(a[0], a[1], a[2]);
            }
            se.lightmapAxis = v3(axis);
            if (glm::length(axis) == 0 && s.type == SurfacePlanar) {
                se.lightmapAxis = srfPlaneAxis(v3(s.planeNormal));
            } else if (glm::length(axis) == 0 && s.type == SurfacePatch) {
                glm::dvec3 flat = flatPatchNormal(s);
                se.lightmapAxis = glm::length(flat) > 0 ? srfPlaneAxis(v3(flat)) : srfCurvedPatchAxis(s.verts.data(), s.verts.size());
            }
        } else {
            se.sampleSize = 0;
            se.lightmapAxis = {0, 0, 0};
        }
        se.type = s.type;
        se.vertexCount = int(s.verts.size());
        se.indexCount = int(s.indexes.size());
        se.planar = s.type == SurfacePlanar && glm::length(s.planeNormal) > 0;
        extras.surfaces.push_back(se);
    }
    return extras;
}

void emitModels(const BuildMap& bm, Bsp& out) {
    auto addModel = [&](int entity) {
        BspModel m{};
        glm::dvec3 mins(1e30), maxs(-1e30);
        m.firstSurface = -1;
        m.firstBrush = -1;
        for (size_t i = 0; i < bm.surfaces.size(); ++i)
            if (bm.surfaces[i].entity == entity) {
                if (m.firstSurface < 0) m.firstSurface = int32_t(i);
                ++m.numSurfaces;
                boundsOf(bm.surfaces[i], mins, maxs);
            }
        for (size_t i = 0; i < bm.brushes.size(); ++i)
            if (bm.brushes[i].entity == entity) {
                if (m.firstBrush < 0) m.firstBrush = int32_t(i);
                ++m.numBrushes;
                mins = glm::min(mins, bm.brushes[i].mins);
                maxs = glm::max(maxs, bm.brushes[i].maxs);
            }
        if (m.firstSurface < 0) m.firstSurface = int32_t(out.surfaces.size());
        if (m.firstBrush < 0) m.firstBrush = int32_t(out.brushes.size());
        if (mins.x > maxs.x) mins = maxs = glm::dvec3(0);
        m.mins = v3(mins);
        m.maxs = v3(maxs);
        out.models.push_back(m);
    };
    addModel(0);
    for (int e : bm.modelEntities) addModel(e);
}

// The Raven formats' switchable lights, as q3map2 numbers them: every light
// with a targetname keeps its entity (the game switches it) and gets style
// 32 + j, one j per pair of targetname and style in the map's order, its
// own style kept as switch_style (when not 0). At most 32 such pairs. The
// style is read as the light stage reads it (_style, then style) and the
// new one written to both keys: q3map2 reads and writes only "style" here,
// so a switchable light given _style is baked in one style and switched in
// another.
void switchLightStyle(Entity& light, std::vector<std::pair<std::string, int>>& switched, const std::string& source) {
    const int style = int(kLightStyle.number(light).value_or(0));
    if (style < 0 || style >= kStyleNone)
        throw std::runtime_error(format("%s: light with targetname \"%s\": invalid light style %d", source.c_str(),
                                        light.value("targetname").c_str(), style));
    const std::pair<std::string, int> key{light.value("targetname"), style};
    auto it = std::find(switched.begin(), switched.end(), key);
    if (it == switched.end()) {
        if (switched.size() == kMaxSwitchedLights)
            throw std::runtime_error(format("%s: more than %zu lights with targetnames (the format's switched light "
                                            "styles): give fewer lights a targetname",
                                            source.c_str(), kMaxSwitchedLights));
        switched.push_back(key);
        it = switched.end() - 1;
    }
    const std::string now = std::to_string(kMaxSwitchedLights + size_t(it - switched.begin()));
    light.set("style", now);
    if (light.has("_style")) light.set("_style", now);
    if (style != 0) light.set("switch_style", std::to_string(style));
}

void emitEntities(const BuildMap& bm, const std::vector<int>& modelOf, bool keepLightsOption, bool raven,
                  const std::string& source, const std::vector<std::string>& stageArgs, Bsp& out) {
    // Entities: lights stay in the .map (the light stage reads them there)
    // unless worldspawn or -keeplights (the game's default) keeps them, or
    // in the Raven formats they have a targetname (switchable lights);
    // misc_model and func_group are consumed.
    const MapEntity& world = bm.map.entities.front();
    const bool keepLights = keepLightsOption || kKeepLights.number(world).value_or(0) != 0;
    std::vector<Entity> ents;
    std::vector<std::pair<std::string, int>> switched;
    for (size_t ei = 0; ei < bm.map.entities.size(); ++ei) {
        const MapEntity& e = bm.map.entities[ei];
        std::string cls = e.classname();
        if (ei > 0 && (iequals(cls, "func_group") || iequals(cls, "misc_model"))) continue;
        const bool light = ei > 0 && istartsWith(cls, "light");
        Entity o;
        o.pairs = e.keys;
        const bool switchable = light && raven && !o.value("targetname").empty();
        if (light && !keepLights && !switchable) continue;
        if (switchable) switchLightStyle(o, switched, source);
        // As q3map2: the option marks the worldspawn, so the light stage
        // takes the lights from the BSP.
        if (ei == 0 && keepLightsOption) o.set(kKeepLights.names.front(), "1");
        if (ei == 0) recordCommandLine(o, "-bsp", stageArgs);
        if (ei > 0 && modelOf[ei] > 0) o.set("model", format("*%d", modelOf[ei]));
        ents.push_back(std::move(o));
    }
    out.setEntityText(unparseEntities(ents));
}

}  // namespace

BspStageResult compileMap(const std::filesystem::path& mapFile, const BspOptions& opt, const CommonOptions& common,
                          Log& log) {
    BspStageResult result;
    BuildMap bm;
    bm.map = readFilteredMap(mapFile, opt);
    const std::string source = mapFile.string();
    Vfs vfs = Vfs::mount(makeVfsConfig(common.game, mapFile, log), log);
    ShaderLibrary lib = ShaderLibrary::load(vfs, log, common.shaderOrder, common.profile->shaderDir);
    ImageCache images(vfs);
    BspShaderTable table(bm, lib, images, log);
    ShaderResolver resolve = [&](const std::string& n) { return table.resolve(n); };

    buildBrushes(bm, resolve, source, log);
    if (applyOriginBrushes(bm, log)) {
        bm.brushes.clear();
        buildBrushes(bm, resolve, source, log);
    }
    // Brush sides marked detail in the file make the brush detail.
    for (BuildBrush& b : bm.brushes)
        for (const BuildSide& s : b.sides)
            if (s.source && (s.source->contents & flags::ContentsDetail)) b.contents |= flags::ContentsDetail;

    FaceStats fs;
    std::vector<FacePiece> faces = visibleFaces(bm, fs, log);
    if (fs.leaked && opt.leakTest) throw std::runtime_error(source + ": the map leaks (-leaktest)");
    SurfaceOptions sopt;
    sopt.sampleSize = opt.sampleSize;
    buildFaceSurfaces(bm, faces, sopt);
    buildPatchSurfaces(bm, resolve, sopt);
    buildModelSurfaces(bm, resolve, vfs, sopt, log);
    std::vector<int> modelOf = orderByModel(bm);

    glm::dvec3 wmins(1e30), wmaxs(-1e30);
    for (const BuildBrush& b : bm.brushes)
        if (b.entity == 0) wmins = glm::min(wmins, b.mins), wmaxs = glm::max(wmaxs, b.maxs);
    for (const BuildSurface& s : bm.surfaces)
        if (s.entity == 0) boundsOf(s, wmins, wmaxs);
    if (wmins.x > wmaxs.x) throw std::runtime_error(source + ": the world has no brushes, patches or models");
    BuiltTree tree = buildTree(bm, wmins, wmaxs);

    Bsp& out = result.bsp;
    emitTreeAndBrushes(bm, tree, out);
    SurfaceExtras extras = emitSurfaces(bm, out);
    emitModels(bm, out);
    // The game's format: IBSP 46 or 47, or the Raven layout with every
    // style slot unused until the light stage fills slot 0.
    emitEntities(bm, modelOf, opt.keepLights, isRaven(common.profile->format), source, opt.recordedArgs, out);
    out.format = common.profile->format;
    out.version = common.profile->bspVersion;
    if (isRaven(out.format)) addStaticRavenData(out);
    result.srfText = formatSrf(extras, "surface extras for " + mapFile.filename().string() +
                                           ", written by the q3light BSP stage");
    result.surfaces = out.surfaces.size();
    result.brushes = out.brushes.size();
    result.leafs = out.leafs.size();
    result.hiddenSides = fs.hidden;
    result.outsidePieces = fs.outside;
    result.leaked = fs.leaked;
    log.verbose(format("bsp: %zu sides drawn of which %zu hidden, %zu cut; %zu outside pieces dropped; tree depth "
                       "%d, %zu empty and %zu opaque leafs",
                       fs.sides, fs.hidden, fs.fragmented, fs.outside, tree.depth, tree.emptyLeafs, tree.opaqueLeafs));
    return result;
}

int bspMain(const CommandLine& cl, Log& log) {
    BspParseResult parsed = parseBspOptions(cl.stageArgs, bspDefaults(*cl.common.profile));
    for (const std::string& w : parsed.warnings) log.warning(w);
    for (const std::string& e : parsed.errors) log.error(e);
    if (!parsed.errors.empty()) return 2;
    for (const std::string& n : parsed.notes) log.info("note: " + n);
    if (cl.files.size() != 1) {
        log.error("-bsp needs exactly one .map file (try -help bsp)");
        return 2;
    }
    std::filesystem::path given = cl.files.front();
    MapPaths paths = mapPathsFor(given);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(paths.map, ec)) {
        log.error(paths.map.string() + ": no such map file");
        return 1;
    }
    auto start = std::chrono::steady_clock::now();
    RunSummary summary;
    BspStageResult r;
    try {
        StageTimer t(summary, "compile");
        BspOptions withRecord = parsed.options;
        withRecord.recordedArgs = cl.stageArgs;
        r = compileMap(paths.map, withRecord, cl.common, log);
    } catch (const MapError& e) {
        log.error(errorMessage(e));
        return 1;
    }
    std::vector<std::string> problems = validateBsp(r.bsp, paths.bsp.string());
    for (const std::string& p : problems) log.error("internal: the compiled BSP is invalid: " + p);
    if (!problems.empty()) return 1;
    {
        StageTimer t(summary, "write");
        std::vector<uint8_t> srf(r.srfText.begin(), r.srfText.end());
        AtomicFileSet files(WriteFaults{});
        files.add(paths.bsp, serializeBsp(r.bsp));
        files.add(paths.srf, srf);
        files.commit();
    }
    summary.addCount("surfaces", r.surfaces);
    summary.addCount("brushes", r.brushes);
    summary.addCount("leafs", r.leafs);
    summary.addCount("hidden sides", r.hiddenSides);
    summary.addCount("outside pieces dropped", r.outsidePieces);
    log.info(summary.text());
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    log.info(format("wrote %s and %s (%.2f s)%s", paths.bsp.string().c_str(), paths.srf.string().c_str(), secs,
                    r.leaked ? "; the map leaks" : ""));
    return 0;
}

}  // namespace q3
