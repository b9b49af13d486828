#include "bsp_surfaces.h"

#include "map_keys.h"

#include <array>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "bsp/patch_mesh.h"
#include "bsp_texture.h"
#include "common/strings.h"
#include "model/model_file.h"

namespace q3 {

namespace {

// Sample size and shadow flags from the shader, the owning entity, the
// worldspawn and the command line, as the light stage will read them.
void surfaceSettings(const BuildMap& bm, BuildSurface& s, const SurfaceOptions& opt, int defaultCast) {
    const ShaderInfo& si = bm.shaders[size_t(s.shader)].info;
    const MapEntity& ent = bm.map.entities[size_t(s.entity)];
    const MapEntity& world = bm.map.entities.front();
    double size = si.lightmapSampleSize;
    if (size <= 0) size = kSampleSize.number(ent).value_or(0);
    if (size <= 0) size = kSampleSize.number(world).value_or(0);
    if (size <= 0) size = opt.sampleSize;
    // The owning entity's scale (worldspawn's for world surfaces), as the
    // light stage applies it without a .srf.
    if (size > 0) {
        const double scale = kLightmapScale.number(ent).value_or(0);
        if (scale > 0) size *= scale;
    }
    s.sampleSize = size > 0 ? std::max(1, int(std::lround(size))) : 0;
    s.castShadows = int(kCastShadows.number(ent).value_or(defaultCast));
    s.receiveShadows = int(kReceiveShadows.number(ent).value_or(kDefaultReceiveShadows));
}

BspDrawVert makeVert(const glm::dvec3& p, const glm::dvec3& n) {
    BspDrawVert v{};
    v.xyz = {float(p.x), float(p.y), float(p.z)};
    v.normal = {float(n.x), float(n.y), float(n.z)};
    for (uint8_t& c : v.color) c = 255;
    return v;
}

}  // namespace

int owningEntity(const BuildMap& bm, int e) {
    return iequals(bm.map.entities[size_t(e)].classname(), "func_group") ? 0 : e;
}

void buildFaceSurfaces(BuildMap& bm, const std::vector<FacePiece>& faces, const SurfaceOptions& opt) {
    for (const FacePiece& f : faces) {
        const BuildBrush& b = bm.brushes[size_t(f.brush)];
        const BuildSide& side = b.sides[size_t(f.side)];
        const BuildShader& sh = bm.shaders[size_t(side.shader)];
        glm::dvec3 n = bm.planes.normal(side.planeNum);
        TextureVecs tv = quakeTextureVecs(n, *side.source);
        BuildSurface s;
        s.shader = side.shader;
        s.entity = b.entity;
        s.type = SurfacePlanar;
        s.planeNormal = n;
        for (const glm::dvec3& p : f.winding) {
            BspDrawVert v = makeVert(p, n);
            tv.st(p, sh.imageWidth, sh.imageHeight, v.st);
            s.verts.push_back(v);
        }
        // Windings turn clockwise seen from the front, as the engine expects.
        for (size_t i = 1; i + 1 < s.verts.size(); ++i)
            s.indexes.insert(s.indexes.end(), {0, int32_t(i), int32_t(i + 1)});
        surfaceSettings(bm, s, opt, b.entity == 0 ? kModelCastShadows : kBrushEntityCastShadows);
        bm.surfaces.push_back(std::move(s));
    }
}

void buildPatchSurfaces(BuildMap& bm, const ShaderResolver& shaders, const SurfaceOptions& opt) {
    for (size_t ei = 0; ei < bm.map.entities.size(); ++ei) {
        for (const MapPatch& mp : bm.map.entities[ei].patches) {
            BuildSurface s;
            s.shader = shaders(mp.shader);
            if (bm.shaders[size_t(s.shader)].flags.surface & flags::SurfNoDraw) continue;
            s.entity = owningEntity(bm, int(ei));
            s.type = SurfacePatch;
            s.patchWidth = mp.width;
            s.patchHeight = mp.height;
            auto at = [&](int r, int c) {
                r = std::clamp(r, 0, mp.height - 1);
                c = std::clamp(c, 0, mp.width - 1);
                return mp.points[size_t(r * mp.width + c)].xyz;
            };
            for (int r = 0; r < mp.height; ++r) {
                for (int c = 0; c < mp.width; ++c) {
                    // Normal from the grid's neighbours: columns then rows, the
                    // side the engine's patch normals face. Collapsed edges
                    // fall back to the next row or column.
                    glm::dvec3 du = at(r, c + 1) - at(r, c - 1), dv = at(r + 1, c) - at(r - 1, c);
                    for (int k = 1; glm::length(du) < 1e-6 && k < mp.height; ++k)
                        du = at(r + k, c + 1) - at(r + k, c - 1);
                    for (int k = 1; glm::length(dv) < 1e-6 && k < mp.width; ++k)
                        dv = at(r + 1, c + k) - at(r - 1, c + k);
                    glm::dvec3 n = glm::cross(du, dv);
                    double len = glm::length(n);
                    n = len > 1e-9 ? n / len : glm::dvec3(0, 0, 1);
                    const MapPatchPoint& q = mp.points[size_t(r * mp.width + c)];
                    BspDrawVert v = makeVert(q.xyz, n);
                    v.st[0] = float(q.st[0]);
                    v.st[1] = float(q.st[1]);
                    s.verts.push_back(v);
                }
            }
            s.longestCurve = std::max(patchLongestCurve(s.verts.data(), mp.width, mp.height, true),
                                      patchLongestCurve(s.verts.data(), mp.width, mp.height, false));
            surfaceSettings(bm, s, opt, s.entity == 0 ? kModelCastShadows : kBrushEntityCastShadows);
            bm.surfaces.push_back(std::move(s));
        }
    }
}

namespace {

// A misc_model's model read from the game files; none (with a warning) when
// the entity names none, names a format this stage cannot read, or the file
// is missing or bad.
std::optional<Model> readEntityModel(const MapEntity& e, size_t ei, const Vfs& vfs, Log& log) {
    std::string path = normalizeGamePath(e.value("model"));
    std::string where = format("entity %zu (misc_model, line %d)", ei, e.line);
    if (path.empty()) {
        log.warning(where + ": no \"model\" key; skipped");
        return std::nullopt;
    }
    const std::string ext = toLower(extensionOf(path));
    if (ext != ".obj" && ext != ".md3" && ext != ".ase" && ext != ".lwo") {
        log.warning(format("%s: model %s: this BSP stage reads .md3, .ase, .lwo and .obj models; skipped",
                           where.c_str(), path.c_str()));
        return std::nullopt;
    }
    auto bytes = vfs.read(path);
    if (!bytes) {
        log.warning(format("%s: model %s not found; skipped", where.c_str(), path.c_str()));
        return std::nullopt;
    }
    try {
        return loadModel(*bytes, path);
    } catch (const ModelError& err) {
        log.warning(format("%s: %s; skipped", where.c_str(), err.what()));
        return std::nullopt;
    }
}

// Placement: scale, then roll (x), pitch (y) and yaw (z), then origin.
struct ModelPlacement {
    glm::dvec3 origin{0}, scale{1};
    double pitch = 0, yaw = 0, roll = 0;  // radians

    glm::dvec3 rotate(glm::dvec3 v) const {
        const double p = pitch, y = yaw, r = roll;
        v = glm::dvec3(v.x, std::cos(r) * v.y - std::sin(r) * v.z, std::sin(r) * v.y + std::cos(r) * v.z);
        v = glm::dvec3(std::cos(p) * v.x + std::sin(p) * v.z, v.y, -std::sin(p) * v.x + std::cos(p) * v.z);
        return glm::dvec3(std::cos(y) * v.x - std::sin(y) * v.y, std::sin(y) * v.x + std::cos(y) * v.y, v.z);
    }
    glm::dvec3 place(const glm::vec3& xyz) const { return rotate(glm::dvec3(xyz) * scale) + origin; }
};

ModelPlacement readPlacement(const MapEntity& e) {
    glm::dvec3 origin(0), scale(1), ang(0);
    auto vec = [&](const char* key, glm::dvec3& out) {
        auto w = splitWhitespace(e.value(key));
        if (w.size() == 3)
            for (int i = 0; i < 3; ++i) out[i] = parseNumber(w[size_t(i)]).value_or(out[i]);
    };
    vec("origin", origin);
    if (e.has("modelscale")) scale = glm::dvec3(parseNumber(e.value("modelscale")).value_or(1));
    vec("modelscale_vec", scale);
    if (e.has("angle")) ang.y = parseNumber(e.value("angle")).value_or(0);
    vec("angles", ang);  // pitch yaw roll
    ModelPlacement at;
    at.origin = origin;
    at.scale = scale;
    at.pitch = glm::radians(ang.x);
    at.yaw = glm::radians(ang.y);
    at.roll = glm::radians(ang.z);
    return at;
}

using MaterialRemaps = std::vector<std::pair<std::string, std::string>>;

// "_remap" "from;to" (from may be *) renames model materials.
MaterialRemaps materialRemaps(const MapEntity& e) {
    MaterialRemaps remaps;
    for (const auto& kv : e.keys)
        if (istartsWith(kv.first, "_remap"))
            if (auto semi = kv.second.find(';'); semi != std::string::npos)
                remaps.emplace_back(kv.second.substr(0, semi), kv.second.substr(semi + 1));
    return remaps;
}

std::string remappedShader(const ModelSurface& ms, const MaterialRemaps& remaps) {
    std::string shader = ms.material.empty() ? "noshader" : ms.material;
    for (const auto& rm : remaps)
        if (rm.first == "*" || iequals(rm.first, ms.material)) shader = rm.second;
    return shader;
}

// One triangle soup per facing (+-x, +-y, +-z), each projected along its own
// axis into its lightmap, so the faces of a solid model do not land on the
// same luxels.
std::array<BuildSurface, 6> facingGroups(const ModelSurface& ms, const ModelPlacement& at) {
    std::array<BuildSurface, 6> groups;
    for (size_t t = 0; t + 2 < ms.indexes.size(); t += 3) {
        // Model faces turn counter-clockwise seen from the front; the
        // engine's turn clockwise, so each triangle is reversed.
        uint32_t tri[3] = {ms.indexes[t], ms.indexes[t + 2], ms.indexes[t + 1]};
        glm::dvec3 pos[3];
        for (int k = 0; k < 3; ++k) pos[k] = at.place(ms.verts[tri[k]].xyz);
        glm::dvec3 faceN = glm::cross(pos[2] - pos[0], pos[1] - pos[0]);
        double fl = glm::length(faceN);
        if (fl < 1e-9) continue;
        faceN /= fl;
        int axis = 0;
        for (int a = 1; a < 3; ++a)
            if (std::fabs(faceN[a]) > std::fabs(faceN[axis]) + 1e-9) axis = a;
        BuildSurface& s = groups[size_t(axis * 2 + (faceN[axis] < 0 ? 1 : 0))];
        s.lightmapAxis = glm::dvec3(0);
        s.lightmapAxis[axis] = faceN[axis] < 0 ? -1 : 1;
        for (int k = 0; k < 3; ++k) {
            const ModelVertex& mv = ms.verts[tri[k]];
            glm::dvec3 n = faceN;
            if (glm::length(mv.normal) > 1e-6) n = glm::normalize(at.rotate(glm::dvec3(mv.normal) / at.scale));
            BspDrawVert v = makeVert(pos[k], n);
            v.st[0] = mv.st.x;
            v.st[1] = mv.st.y;
            s.indexes.push_back(int32_t(s.verts.size()));
            s.verts.push_back(v);
        }
    }
    return groups;
}

// Gives a group its plane when all its vertexes lie within 0.1 units of the
// plane of its first triangle with an area.
void setPlaneWhenFlat(BuildSurface& s) {
    const Vec3f& a = s.verts[0].xyz;
    glm::dvec3 p0(a.x, a.y, a.z), n(0);
    for (size_t t = 0; t + 2 < s.verts.size() && glm::length(n) == 0; t += 3) {
        const Vec3f &b = s.verts[t + 1].xyz, &c = s.verts[t + 2].xyz, &d = s.verts[t].xyz;
        glm::dvec3 pd(d.x, d.y, d.z);
        glm::dvec3 cr = glm::cross(glm::dvec3(c.x, c.y, c.z) - pd, glm::dvec3(b.x, b.y, b.z) - pd);
        if (glm::length(cr) > 1e-9) n = glm::normalize(cr);
    }
    bool flat = glm::length(n) > 0;
    for (const BspDrawVert& v : s.verts)
        if (std::fabs(glm::dot(n, glm::dvec3(v.xyz.x, v.xyz.y, v.xyz.z) - p0)) > 0.1) flat = false;
    if (flat) s.planeNormal = n;
}

// Adds the non-empty facing groups of misc_model `me` as world surfaces.
void addFacingGroups(BuildMap& bm, std::array<BuildSurface, 6>& groups, int shaderIndex, const MapEntity& me,
                     const SurfaceOptions& opt) {
    // As in q3map2: a model is a vertex-lit triangle soup unless its
    // spawnflags have bit 4 or its shader q3map_forceMeta; then each
    // facing group gets a lightmap like a brush face (planar when all
    // its triangles share one plane).
    int spawnflags = int(parseNumber(me.value("spawnflags")).value_or(0));
    bool forceMeta = (spawnflags & 4) || bm.shaders[size_t(shaderIndex)].info.keys.count("q3map_forcemeta");
    for (BuildSurface& s : groups) {
        if (s.indexes.empty()) continue;
        s.shader = shaderIndex;
        s.entity = 0;
        s.type = forceMeta ? SurfacePlanar : SurfaceTriangles;
        s.fromModel = true;
        if (forceMeta) setPlaneWhenFlat(s);
        surfaceSettings(bm, s, opt, kModelCastShadows);
        // Shadow keys of the misc_model itself (it is part of the world).
        s.castShadows = int(kCastShadows.number(me).value_or(kModelCastShadows));
        s.receiveShadows = int(kReceiveShadows.number(me).value_or(kDefaultReceiveShadows));
        bm.surfaces.push_back(std::move(s));
    }
}

}  // namespace

void buildModelSurfaces(BuildMap& bm, const ShaderResolver& shaders, const Vfs& vfs, const SurfaceOptions& opt,
                        Log& log) {
    for (size_t ei = 0; ei < bm.map.entities.size(); ++ei) {
        const MapEntity& e = bm.map.entities[ei];
        if (!iequals(e.classname(), "misc_model")) continue;
        std::optional<Model> model = readEntityModel(e, ei, vfs, log);
        if (!model) continue;
        const ModelPlacement at = readPlacement(e);
        const MaterialRemaps remaps = materialRemaps(e);
        for (const ModelSurface& ms : model->surfaces) {
            int shaderIndex = shaders(remappedShader(ms, remaps));
            if (bm.shaders[size_t(shaderIndex)].flags.surface & flags::SurfNoDraw) continue;
            std::array<BuildSurface, 6> groups = facingGroups(ms, at);
            addFacingGroups(bm, groups, shaderIndex, e, opt);
        }
    }
}

}  // namespace q3
