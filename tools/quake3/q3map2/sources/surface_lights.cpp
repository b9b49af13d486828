// Lights that shaders create: suns, sky domes and q3map_surfacelight areas.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>
#include <optional>
#include <random>

#include "bsp/patch_mesh.h"
#include "bsp/surface_triangles.h"
#include "common/strings.h"
#include "directions.h"
#include "light_sources.h"
#include "sun_lights.h"

namespace q3 {

namespace {

constexpr float kPi = 3.14159265358979323846f;

glm::vec3 normalizeColor(glm::vec3 c) {
    float m = std::max({c.x, c.y, c.z});
    return m > 0 ? c / m : glm::vec3(1);
}

// A sun's direction from its script's degrees, in double precision as q3map2
// takes it: straight down (elevation 90) is then (6e-17, 0, 1), not the
// (-4e-8, 0, 1) of single precision, which tilts a ray grazing a wall's
// plane to the other side of it.
glm::vec3 sunDirection(double yawDegrees, double elevationDegrees) {
    const double pi = 3.14159265358979323846;
    return sphericalDirection(yawDegrees * pi / 180.0, elevationDegrees * pi / 180.0);
}

}  // namespace

namespace {

using Polygon = std::vector<glm::vec3>;

// Splits `w` by the plane axis = dist into front (>=) and back parts.
void clipAxial(const Polygon& w, int axis, float dist, Polygon& front, Polygon& back) {
    const float eps = 0.125f;
    front.clear();
    back.clear();
    for (size_t i = 0; i < w.size(); ++i) {
        const glm::vec3 &a = w[i], &b = w[(i + 1) % w.size()];
        float da = a[axis] - dist, db = b[axis] - dist;
        if (da >= -eps) front.push_back(a);
        if (da <= eps) back.push_back(a);
        if ((da > eps && db < -eps) || (da < -eps && db > eps)) {
            glm::vec3 m = a + (b - a) * (da / (da - db));
            front.push_back(m);
            back.push_back(m);
        }
    }
}

float polygonArea(const Polygon& w) {
    glm::vec3 s(0);
    for (size_t i = 2; i < w.size(); ++i) s += glm::cross(w[i - 1] - w[0], w[i] - w[0]);
    return 0.5f * glm::length(s);
}

struct AreaSource {
    const ShaderInfo* si;
    glm::vec3 color;
    float value;
    float backsplashFraction, backsplashDistance;
    int32_t surface;
    bool twoSided;
};

void emitArea(std::vector<Light>& out, const AreaSource& src, const Polygon& w, const glm::vec3& normalHint,
              const SourceSettings& opt, float subdivide, int depth) {
    if (w.size() < 3) return;
    glm::vec3 mins(1e30f), maxs(-1e30f);
    for (const glm::vec3& p : w) {
        mins = glm::min(mins, p);
        maxs = glm::max(maxs, p);
    }
    if (depth < 24)
        for (int axis = 0; axis < 3; ++axis)
            if (maxs[axis] - mins[axis] > subdivide) {
                Polygon f, b;
                clipAxial(w, axis, (maxs[axis] + mins[axis]) * 0.5f, f, b);
                emitArea(out, src, f, normalHint, opt, subdivide, depth + 1);
                emitArea(out, src, b, normalHint, opt, subdivide, depth + 1);
                return;
            }
    float area = polygonArea(w);
    if (area < 1.0f || area > 20000000.0f) return;
    glm::vec3 n = normalHint;
    Light l;
    l.type = LightType::Area;
    // Store the winding with its right-hand normal along the facing.
    l.winding = w;
    if (glm::dot(glm::cross(w[1] - w[0], w[2] - w[0]), n) < 0) std::reverse(l.winding.begin(), l.winding.end());
    l.photons = src.value * area * kAreaScale * opt.areaScale * opt.scale;
    l.falloffTolerance = opt.falloffTolerance;
    l.add = src.value * kFormFactorValueScale * kAreaScale * opt.areaScale * opt.scale;
    l.color = src.color;
    l.normal = n;
    l.origin = (mins + maxs) * 0.5f + n;
    l.planeDist = glm::dot(l.origin, n);
    l.area = area;
    for (const glm::vec3& p : w) l.radius = std::max(l.radius, glm::length(p - l.origin));
    l.twoSided = src.twoSided;
    l.emitterSurface = src.surface;
    l.filterRadius = std::max(0.0f, src.si->lightFilterRadius.value_or(0.0f));
    l.style = opt.noStyles || src.si->lightStyle >= kStyleNone ? 0 : src.si->lightStyle;
    out.push_back(l);
    if (src.backsplashFraction > 0 && !src.si->has(ParmSky)) {
        Light s = l;
        s.photons = l.photons * 7.0f * src.backsplashFraction;
        s.add = l.add * 7.0f * src.backsplashFraction;
        s.winding.clear();
        for (auto it = w.rbegin(); it != w.rend(); ++it) s.winding.push_back(*it + n * src.backsplashDistance);
        if (glm::dot(glm::cross(s.winding[1] - s.winding[0], s.winding[2] - s.winding[0]), -n) < 0)
            std::reverse(s.winding.begin(), s.winding.end());
        s.origin = l.origin + n * src.backsplashDistance;
        s.radius = 0;
        for (const glm::vec3& p : s.winding) s.radius = std::max(s.radius, glm::length(p - s.origin));
        s.normal = -n;
        s.planeDist = glm::dot(s.origin, s.normal);
        s.twoSided = false;
        s.emitterSurface = -1;
        out.push_back(std::move(s));
    }
}

glm::vec3 vec(const Vec3f& v) { return {v.x, v.y, v.z}; }

}  // namespace

glm::vec3 shaderLightColor(const ShaderInfo& si, ImageCache& images, bool srgbColors) {
    if (si.lightRGB)
        return normalizeColor(decodedColor({(*si.lightRGB)[0], (*si.lightRGB)[1], (*si.lightRGB)[2]}, srgbColors));
    for (const std::string& c : si.colorImageCandidates())
        if (auto img = images.get(c)) return normalizeColor({img->averageColor[0], img->averageColor[1], img->averageColor[2]});
    return glm::vec3(1);
}

namespace {

// A shader's suns (unless `noShaderSun`) and sky domes, once per shader.
void shaderSkies(const ShaderInfo& si, int shaderNum, int skyIndex, const SourceSettings& opt, bool noShaderSun,
                 ImageCache& images, std::vector<Light>& out, Log* log) {
    std::mt19937 rng(uint32_t(0x5eed0000u + uint32_t(shaderNum)));
    // As in q3map2, a shader's suns and sky domes are filtered over its light
    // filter radius (q3map_lightmapFilterRadius's second value): a sun by the
    // radius read before its line, shared among its samples; a dome by the
    // shader's final one.
    // Unless -onesky, they reach only through the shader's own sky surfaces.
    const int sky = opt.oneSky ? -1 : skyIndex;
    auto filtered = [&out, sky, &opt](size_t from, float radius, int style) {
        for (size_t k = from; k < out.size(); ++k) {
            out[k].filterRadius = radius;
            out[k].skyShader = sky;
            out[k].style = opt.noStyles ? 0 : style;
        }
    };
    if (!noShaderSun)
        for (const SunParams& sun : si.suns) {
            const int samples = std::max(1, sun.samples);
            const size_t from = out.size();
            appendSuns(out, sunDirection(sun.yawDegrees, sun.elevationDegrees),
                       normalizeColor(decodedColor({sun.color[0], sun.color[1], sun.color[2]}, opt.srgbColors)),
                       sun.intensity * opt.scale / float(samples) * opt.skyScale, sun.devianceDegrees * kPi / 180.0f,
                       samples, rng);
            filtered(from, sun.filterRadius / float(samples), sun.style);
        }
    const glm::vec3 skyColor = shaderLightColor(si, images, opt.srgbColors);
    for (const SkyLightParams& dome : si.skyLights) {
        const size_t from = out.size();
        SkyLightParams scaled = dome;
        scaled.value = dome.value * opt.scale;
        // The sky box: skyParms' far box, unless "-" or "full".
        std::optional<SkyProbes> probes;
        if (dome.sampleColor && !si.skyParms.empty() && si.skyParms[0] != "-" && toLower(si.skyParms[0]) != "full") {
            std::string missing;
            probes.emplace(si.skyParms[0], images, &missing);
            if (probes->empty() && log)
                log->warning(format("shader %s: sky image %s not found; its q3map_skyLight takes the shader's colour",
                                    si.name.c_str(), missing.c_str()));
        }
        appendSkyDome(out, scaled, skyColor, opt.skyScale, probes ? &*probes : nullptr);
        filtered(from, std::max(0.0f, si.lightFilterRadius.value_or(0.0f)), si.lightStyle);
    }
}

// Sprites (flames, coronas) light like a point light at their centre.
Light spriteLight(const Bsp& b, const BspSurface& s, const ShaderInfo& si, const SourceSettings& opt,
                  ImageCache& images) {
    glm::vec3 mins(1e30f), maxs(-1e30f);
    for (int k = 0; k < s.numVerts; ++k) {
        glm::vec3 p = vec(b.drawVerts[size_t(s.firstVert + k)].xyz);
        mins = glm::min(mins, p);
        maxs = glm::max(maxs, p);
    }
    Light l;
    l.type = LightType::Point;
    l.origin = (mins + maxs) * 0.5f;
    l.photons = si.surfaceLight * kPointScale * opt.pointScale * opt.scale;
    l.falloffTolerance = opt.falloffTolerance;
    l.color = shaderLightColor(si, images, opt.srgbColors);
    l.filterRadius = std::max(0.0f, si.lightFilterRadius.value_or(0.0f));
    l.style = si.lightStyle < kStyleNone ? si.lightStyle : 0;  // sprites keep theirs under -nostyle
    return l;
}

// A surface's area lights: each of its triangles, subdivided (a patch's from
// q3map2's light mesh).
void surfaceAreaLights(const Bsp& b, size_t i, const ShaderInfo& si, const SourceSettings& opt, ImageCache& images,
                       std::vector<Light>& out) {
    const BspSurface& s = b.surfaces[i];
    AreaSource src{&si,
                   shaderLightColor(si, images, opt.srgbColors),
                   si.surfaceLight,
                   si.backsplashPercent ? *si.backsplashPercent / 100.0f : kDefaultBacksplashFraction * opt.backsplashScale,
                   si.backsplashDistance ? *si.backsplashDistance : opt.backsplashDistance,
                   int32_t(i),
                   si.has(ParmFog) || si.twoSided};
    const float subdivide = si.lightSubdivide > 0 ? si.lightSubdivide : 999.0f;
    if (s.surfaceType == SurfacePatch) {
        // q3map2's light mesh: each flat quad one light, the others two
        // triangles, facing their corners' mean normal.
        const PatchMesh mesh = q3map2LightMesh(&b.drawVerts[size_t(s.firstVert)], s.patchWidth, s.patchHeight);
        auto emit = [&](std::initializer_list<uint32_t> corners) {
            Polygon w;
            glm::vec3 n(0);
            for (uint32_t c : corners) {
                w.push_back(vec(mesh.verts[c].xyz));
                n += vec(mesh.verts[c].normal);
            }
            const float l = glm::length(n);
            if (l > 1e-6f) emitArea(out, src, w, n / l, opt, subdivide, 0);
        };
        forEachMeshQuad(mesh, [&](const uint32_t (&q)[4], bool flat) {
            if (flat) {
                emit({q[0], q[1], q[2], q[3]});
            } else {
                emit({q[0], q[1], q[2]});
                emit({q[0], q[2], q[3]});
            }
        });
        return;
    }
    forEachTriangle(
        b, s, [&] { return tessellatePatch(&b.drawVerts[size_t(s.firstVert)], s.patchWidth, s.patchHeight, 16.0f); },
        [&](const SurfaceTriangle& t) {
            Polygon w = {vec(t.v[0]->xyz), vec(t.v[1]->xyz), vec(t.v[2]->xyz)};
            glm::vec3 n = vec(t.v[0]->normal) + vec(t.v[1]->normal) + vec(t.v[2]->normal);
            float l = glm::length(n);
            if (l < 1e-6f) return;
            emitArea(out, src, w, n / l, opt, subdivide, 0);
        });
}

}  // namespace

std::vector<Light> createSurfaceLights(const LightInputs& in, const SourceSettings& opt, bool noShaderSun, Log& log) {
    std::vector<Light> out;
    const Bsp& b = in.bsp;
    std::vector<bool> sunDone(b.shaders.size(), false);
    size_t areaSurfaces = 0, fromPatches = 0;
    struct Emitted {
        size_t surfaces = 0, lights = 0;
    };
    std::map<int, Emitted> byShader;  // for the verbose listing, in shader order
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        const BspSurface& s = b.surfaces[i];
        const ShaderInfo& si = in.surfaceShaders[size_t(s.shaderNum)];
        // Once per shader (as q3map2's, by name), whatever entries it has.
        const int first = firstShaderIndex(b, s.shaderNum);
        if (!sunDone[size_t(first)] && (!si.suns.empty() || !si.skyLights.empty())) {
            sunDone[size_t(first)] = true;
            shaderSkies(si, s.shaderNum, first, opt, noShaderSun, *in.images, out, &log);
        }
        if (si.surfaceLight <= 0) continue;
        if (s.surfaceType != SurfacePlanar && s.surfaceType != SurfaceTriangles && s.surfaceType != SurfacePatch) continue;
        if (si.autosprite) {
            out.push_back(spriteLight(b, s, si, opt, *in.images));
            continue;
        }
        ++areaSurfaces;
        const size_t before = out.size();
        surfaceAreaLights(b, i, si, opt, *in.images, out);
        if (s.surfaceType == SurfacePatch) fromPatches += out.size() - before;
        Emitted& e = byShader[s.shaderNum];
        ++e.surfaces;
        e.lights += out.size() - before;
    }
    log.verbose(format("%zu surfaces emit area light (%zu of the area lights from patches)", areaSurfaces, fromPatches));
    for (const auto& [shader, e] : byShader) {
        const ShaderInfo& si = in.surfaceShaders[size_t(shader)];
        log.verbose(format("  %s: surfacelight %g, %zu surfaces, %zu area lights (%s:%d)", si.name.c_str(),
                           double(si.surfaceLight), e.surfaces, e.lights, si.file.c_str(), si.line));
    }
    return out;
}

}  // namespace q3
