#include "surface_settings.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "bsp/srf_file.h"
#include "bsp/surface_triangles.h"
#include "common/strings.h"
#include "bump_sources.h"
#include "map_keys.h"

namespace q3 {

int dominantAxis(const glm::vec3& n) {
    // q3map2's order within a 0.0001 tolerance: z, then x, then y (a wall
    // at 45 degrees between x and y is projected along x).
    const float ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z), e = 0.0001f;
    if (az > ax - e && az > ay - e) return 2;
    if (ax > ay - e && ax > az - e) return 0;
    return 1;
}

SurfaceLighting lightingKind(const BspSurface& s, const ShaderInfo& si, bool noLightmaps) {
    if (s.surfaceType == SurfaceFlare || s.surfaceType == SurfaceBad) return SurfaceLighting::None;
    if (s.surfaceType == SurfaceTriangles || s.surfaceType == SurfaceFoliage) return SurfaceLighting::Vertex;
    if (si.has(ParmNoLightmap) || si.has(ParmPointLight) || noLightmaps) return SurfaceLighting::Vertex;
    return SurfaceLighting::Lightmap;
}

namespace {

glm::vec3 averageNormal(const Bsp& b, const BspSurface& s) {
    glm::vec3 n(0);
    // A face's plane as the BSP stage wrote it: q3map2's BSP stage takes
    // its lightmap axis from that plane, however thin the face's triangles
    // (a sliver's first triangle may face anywhere).
    const Vec3f& plane = s.lightmapVecs[2];
    if (s.surfaceType == SurfacePlanar && (plane.x != 0 || plane.y != 0 || plane.z != 0)) {
        const glm::vec3 p(plane.x, plane.y, plane.z);
        const float l = glm::length(p);
        if (l > 1e-6f) return p / l;
    }
    if (s.surfaceType == SurfacePlanar) {
        // The plane of the first non-degenerate triangle.
        bool found = false;
        forEachIndexedTriangle(b, s, [&](const SurfaceTriangle& t) {
            const Vec3f &a = t.v[0]->xyz, &c = t.v[1]->xyz, &d = t.v[2]->xyz;
            glm::vec3 e1(c.x - a.x, c.y - a.y, c.z - a.z), e2(d.x - a.x, d.y - a.y, d.z - a.z);
            glm::vec3 cr = glm::cross(e1, e2);
            if (!(glm::length(cr) > 1e-3f)) return true;
            n = glm::normalize(cr);
            // Winding order varies; agree with the vertex normals.
            const Vec3f& vn = t.v[0]->normal;
            if (glm::dot(n, glm::vec3(vn.x, vn.y, vn.z)) < 0) n = -n;
            found = true;
            return false;
        });
        if (found) return n;
    }
    for (int i = 0; i < s.numVerts; ++i) {
        const Vec3f& vn = b.drawVerts[size_t(s.firstVert + i)].normal;
        n += glm::vec3(vn.x, vn.y, vn.z);
    }
    float l = glm::length(n);
    return l > 1e-6f ? n / l : glm::vec3(0, 0, 1);
}

}  // namespace

SurfaceRules SurfaceRules::from(const LightOptions& opt, const WorldSettings& world) {
    SurfaceRules r;
    r.noLightmaps = opt.noLightmaps;
    r.sampleSize = opt.sampleSize;
    r.sampleScale = opt.sampleScale;
    r.minSampleSize = opt.minSampleSize;
    r.shade = opt.shade;
    r.shadeAngle = opt.shadeAngle;
    r.rnm = opt.rnm;
    r.worldSampleSize = world.sampleSize;
    return r;
}

namespace {

// Sample size: the shader's, else the .srf's, else the owning entity's key,
// worldspawn's, -samplesize; without a .srf times the entity's scale; then
// times -samplescale and no smaller than -minsamplesize.
int sampleSizeOf(const ShaderInfo& si, const SurfaceExtra* extra, const Entity* ent, const SurfaceRules& rules) {
    double size = 0;
    if (si.lightmapSampleSize > 0) size = si.lightmapSampleSize;
    else if (extra && extra->sampleSize > 0) size = extra->sampleSize;
    else {
        if (ent) size = kSampleSize.number(*ent).value_or(0);
        if (size <= 0) size = rules.worldSampleSize;
        if (size <= 0) size = rules.sampleSize;
        if (ent) {
            double scale = kLightmapScale.number(*ent).value_or(0);
            if (scale > 0) size *= scale;
        }
    }
    size *= rules.sampleScale > 0 ? rules.sampleScale : 1;
    return std::max({1, rules.minSampleSize, static_cast<int>(std::lround(size))});
}

// The projection axis: q3map_lightmapAxis, else the .srf's, else the
// normal's dominant axis; a lightmapped patch with an axis (the one the BSP
// stage records) is projected along it like a face.
void projection(const Bsp& b, const BspSurface& s, const ShaderInfo& si, const SurfaceExtra* extra, SurfaceSettings& ss) {
    glm::vec3 axisVec = ss.planeNormal;
    if (si.lightmapAxis) axisVec = {(*si.lightmapAxis)[0], (*si.lightmapAxis)[1], (*si.lightmapAxis)[2]};
    else if (extra && (extra->lightmapAxis.x != 0 || extra->lightmapAxis.y != 0 || extra->lightmapAxis.z != 0))
        axisVec = {extra->lightmapAxis.x, extra->lightmapAxis.y, extra->lightmapAxis.z};
    ss.axis = dominantAxis(axisVec);
    if (s.surfaceType != SurfacePatch || ss.lighting != SurfaceLighting::Lightmap) return;
    const Vec3f& plane = s.lightmapVecs[2];
    const bool flat = plane.x != 0 || plane.y != 0 || plane.z != 0;
    Vec3f axis{0, 0, 0};
    if (si.lightmapAxis) axis = {(*si.lightmapAxis)[0], (*si.lightmapAxis)[1], (*si.lightmapAxis)[2]};
    else if (extra) axis = extra->lightmapAxis;
    else if (flat) axis = srfPlaneAxis(plane);
    else axis = srfCurvedPatchAxis(&b.drawVerts[size_t(s.firstVert)], size_t(s.numVerts));
    ss.projectedPatch = axis.x != 0 || axis.y != 0 || axis.z != 0;
    if (ss.projectedPatch) {
        ss.axis = dominantAxis({axis.x, axis.y, axis.z});
        if (flat) ss.planeNormal = glm::normalize(glm::vec3(plane.x, plane.y, plane.z));
    }
}

}  // namespace

std::vector<SurfaceSettings> resolveSurfaceSettings(const LightInputs& in, const SurfaceRules& rules,
                                                   const ModelEntities& models, const ShadowCasting& casting, Log& log) {
    const Bsp& b = in.bsp;
    std::vector<SurfaceSettings> out(b.surfaces.size());
    std::unordered_map<const ShaderInfo*, BumpSource> bumps;  // per shader, for -rnm
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        const BspSurface& s = b.surfaces[i];
        SurfaceSettings& ss = out[i];
        ss.shader = &in.surfaceShaders[size_t(s.shaderNum)];
        const ShaderInfo& si = *ss.shader;
        ss.model = models.surfaceModel[i];
        ss.entity = ss.model >= 0 ? models.modelEntity[size_t(ss.model)] : 0;
        const Entity* ent = size_t(ss.entity) < in.entities.size() ? &in.entities[size_t(ss.entity)] : nullptr;
        const SurfaceExtra* extra = in.haveSrf && i < in.extras.surfaces.size() ? &in.extras.surfaces[i] : nullptr;

        ss.lighting = lightingKind(s, si, rules.noLightmaps);
        ss.collisionOnly = (b.shaders[size_t(s.shaderNum)].surfaceFlags & flags::SurfNoDraw) != 0 &&
                           ss.lighting == SurfaceLighting::Lightmap;
        ss.castShadows = casting.surfaceCasts[i] != 0;
        if (extra) ss.receiveShadows = extra->receiveShadows > 0;
        else if (ent && ss.entity != 0)
            ss.receiveShadows = kReceiveShadows.number(*ent).value_or(kDefaultReceiveShadows) > 0;
        ss.sampleSize = sampleSizeOf(si, extra, ent, rules);
        ss.planeNormal = averageNormal(b, s);
        projection(b, s, si, extra, ss);

        // As q3map2: phong shading only with -shade (or -shadeangle), at the
        // shader's q3map_shadeAngle, else -shadeangle's (0 by default: none).
        if (rules.shade) ss.shadeAngleDegrees = si.shadeAngleDegrees ? *si.shadeAngleDegrees : rules.shadeAngle;

        if (rules.rnm && in.vfs &&
            (ss.lighting == SurfaceLighting::Lightmap || ss.lighting == SurfaceLighting::Vertex)) {
            auto found = bumps.find(&si);
            if (found == bumps.end()) found = bumps.emplace(&si, bumpSource(si, *in.vfs)).first;
            if (found->second.bumped) {
                TextureAxes axes = textureAxes(b, s);
                ss.bumped = true;
                ss.ssbump = found->second.ssbump;
                ss.bumpImage = found->second.image;
                ss.texS = axes.s;
                ss.texT = axes.t;
            }
        }
    }
    if (!in.haveSrf) log.verbose(format("surface settings derived for %zu surfaces without a .srf", out.size()));
    return out;
}

std::vector<SurfaceSettings> resolveSurfaceSettings(const LightInputs& in, const LightOptions& opt, Log& log) {
    const ModelEntities models = modelEntities(in.bsp, in.entities);
    return resolveSurfaceSettings(in, SurfaceRules::from(opt, readWorldSettings(in.entities)), models,
                                  decideShadowCasting(in, models, opt.patchShadows), log);
}

bool vertexLightWanted(const SurfaceSettings& ss) {
    return ss.lighting != SurfaceLighting::None && !(ss.shader && ss.shader->noVertexLight);
}

}  // namespace q3
