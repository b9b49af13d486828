#include "bounce_lights.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "bsp/patch_mesh.h"
#include "image/image.h"
#include "image/srgb.h"

namespace q3 {

namespace {

constexpr float kBounceValue = 500.0f * 0.375f;  // q3map2's radiosity value per unit of q3map_bounceScale
constexpr float kFormFactorValueScale = 3.0f;
constexpr float kDefaultSubdivide = 256.0f;
constexpr float kMinSubdivide = 64.0f;
constexpr float kMaxGradient = 0.75f;
constexpr float kMinColor = 0.0001f;
constexpr float kClipEpsilon = 0.125f;
constexpr int kMaxSamples = 150;
constexpr int kGranularity = 6;
constexpr uint32_t kSurfNoDraw = 0x80;
constexpr uint32_t kContentsTranslucent = 0x20000000;

struct RadVert {
    glm::vec3 xyz{0}, normal{0}, color{0};
    glm::vec2 st{0}, luxel{0};
};
using RadWinding = std::vector<RadVert>;

RadVert lerp(const RadVert& a, const RadVert& b, float t) {
    RadVert m;
    m.xyz = a.xyz + (b.xyz - a.xyz) * t;
    m.normal = a.normal + (b.normal - a.normal) * t;
    const float len = glm::length(m.normal);
    if (len > 0) m.normal /= len;
    m.color = a.color + (b.color - a.color) * t;
    m.st = a.st + (b.st - a.st) * t;
    m.luxel = a.luxel + (b.luxel - a.luxel) * t;
    return m;
}

// Splits `in` by the plane xyz[axis] = dist: points within the epsilon go to
// both sides; a winding wholly on one side (or on the plane) stays whole.
void clipAxial(const RadWinding& in, int axis, float dist, RadWinding& front, RadWinding& back) {
    const size_t n = in.size();
    std::vector<float> d(n);
    std::vector<int> side(n);  // 0 front, 1 back, 2 on
    int counts[3] = {0, 0, 0};
    for (size_t i = 0; i < n; ++i) {
        d[i] = in[i].xyz[axis] - dist;
        side[i] = d[i] > kClipEpsilon ? 0 : d[i] < -kClipEpsilon ? 1 : 2;
        ++counts[side[i]];
    }
    front.clear();
    back.clear();
    if (counts[0] == 0) { back = in; return; }
    if (counts[1] == 0) { front = in; return; }
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        if (side[i] == 2) {
            front.push_back(in[i]);
            back.push_back(in[i]);
            continue;
        }
        (side[i] == 0 ? front : back).push_back(in[i]);
        if (side[j] == 2 || side[j] == side[i]) continue;
        const RadVert m = lerp(in[i], in[j], d[i] / (d[i] - d[j]));
        front.push_back(m);
        back.push_back(m);
    }
}

// One surface's material and the light it was lit with in the last pass.
struct SurfaceSource {
    const ShaderInfo* si = nullptr;
    std::shared_ptr<const Image> image;
    glm::vec3 averageColor{128};  // 0..255, when the image has no texels
    const std::vector<glm::vec3>* luxels = nullptr;  // null: vertex lit (colours in the vertices)
    int width = 0, height = 0;
    float bounceScale = 1;
    bool twoSided = false;
};

// The texel nearest st (0..255 per channel) as q3map2 rounds it.
glm::vec3 texel(const SurfaceSource& src, const glm::vec2& st, bool srgb) {
    const Image* img = src.image.get();
    if (!img || img->width < 1 || img->height < 1) return src.averageColor;
    auto wrap = [](float f) { return f < 0 ? f - std::floor(f) : f; };
    const int x = int(float(img->width) * wrap(st.x) + 0.5f) % img->width;
    const int y = int(float(img->height) * wrap(st.y) + 0.5f) % img->height;
    const uint8_t* p = &img->rgba[(size_t(y) * size_t(img->width) + size_t(x)) * 4];
    glm::vec3 c(p[0], p[1], p[2]);
    if (srgb) c = srgbToLinear(c / 255.0f) * 255.0f;
    return c;
}

struct Sampled {
    glm::vec3 average{0}, gradient{0};
};

class WindingSampler {
public:
    WindingSampler(const SurfaceSource& src, const BounceLightSettings& s) : src_(src), s_(s) {}

    Sampled sample(const RadWinding& w) const {
        if (src_.luxels) fromLightmap(w);
        else fromVertexes(w);
        Sampled out;
        if (samples_ <= 0) return out;
        out.average = sum_ / float(samples_);
        out.gradient = (maxs_ - mins_) * maxs_;
        return out;
    }

private:
    void add(const glm::vec3& tex, const glm::vec3& light) const {
        const float grey = (tex.x + tex.y + tex.z) / 3.0f;
        const glm::vec3 c = (tex * s_.colorRatio + glm::vec3(grey * (1 - s_.colorRatio))) / 255.0f * (light / 255.0f);
        mins_ = samples_ ? glm::min(mins_, c) : c;
        maxs_ = samples_ ? glm::max(maxs_, c) : c;
        sum_ += c;
        ++samples_;
    }
    void fromVertexes(const RadWinding& w) const {
        for (const RadVert& v : w) add(texel(src_, v.st, s_.srgbTextures), v.color);
    }
    // Barycentric samples over the winding's fan, as q3map2 takes them: up to
    // 125 a triangle and 150 in all, unused luxels skipped.
    void fromLightmap(const RadWinding& w) const {
        int taken = 0;
        for (size_t v = 1; v + 1 < w.size() && taken < kMaxSamples; ++v)
            for (int i = 1; i < kGranularity && taken < kMaxSamples; ++i)
                for (int j = 1; j < kGranularity && taken < kMaxSamples; ++j)
                    for (int k = 1; k < kGranularity && taken < kMaxSamples; ++k) {
                        const float sum = float(i + j + k);
                        const float a = float(i) / sum, b = float(j) / sum, c = float(k) / sum;
                        const glm::vec2 st = w[0].st * a + w[v].st * b + w[v + 1].st * c;
                        const glm::vec2 lx = w[0].luxel * a + w[v].luxel * b + w[v + 1].luxel * c;
                        const int x = std::clamp(int(std::floor(lx.x + 0.5f)), 0, src_.width - 1);
                        const int y = std::clamp(int(std::floor(lx.y + 0.5f)), 0, src_.height - 1);
                        const glm::vec3& light = (*src_.luxels)[size_t(y) * size_t(src_.width) + size_t(x)];
                        if (light.x < 0) continue;
                        ++taken;
                        add(texel(src_, st, s_.srgbTextures), light);
                    }
    }

    const SurfaceSource& src_;
    const BounceLightSettings& s_;
    mutable int samples_ = 0;
    mutable glm::vec3 sum_{0}, mins_{0}, maxs_{0};
};

float windingArea(const RadWinding& w) {
    float area = 0;
    for (size_t i = 2; i < w.size(); ++i)
        area += 0.5f * glm::length(glm::cross(w[i - 1].xyz - w[0].xyz, w[i].xyz - w[0].xyz));
    return area;
}

Light bounceLight(const RadWinding& w, const glm::vec3& normal, const glm::vec3& color, float area,
                  const SurfaceSource& src, const BounceLightSettings& s) {
    Light l;
    l.type = LightType::Area;
    for (const RadVert& v : w) l.winding.push_back(v.xyz);
    if (glm::dot(glm::cross(l.winding[1] - l.winding[0], l.winding[2] - l.winding[0]), normal) < 0)
        std::reverse(l.winding.begin(), l.winding.end());
    const float value = kBounceValue * src.bounceScale;
    l.photons = value * area * s.scale;
    l.add = value * kFormFactorValueScale * s.scale;
    l.color = color;
    l.falloffTolerance = s.falloffTolerance;
    glm::vec3 centre(0);
    for (const RadVert& v : w) centre += v.xyz;
    l.origin = centre / float(w.size()) + normal;
    l.normal = normal;
    l.planeDist = glm::dot(l.origin, normal);
    l.area = area;
    for (const glm::vec3& p : l.winding) l.radius = std::max(l.radius, glm::length(p - l.origin));
    l.twoSided = src.twoSided;
    return l;
}

// Cuts a winding down to the subdivision size (and, while its light varies
// too much, to smaller ones) and makes a light of each piece.
void subdivide(const RadWinding& w, float size, const SurfaceSource& src, const BounceLightSettings& s,
               std::vector<Light>& out) {
    if (w.size() < 3) return;
    glm::vec3 mins(1e30f), maxs(-1e30f);
    for (const RadVert& v : w) {
        mins = glm::min(mins, v.xyz);
        maxs = glm::max(maxs, v.xyz);
    }
    for (int axis = 0; axis < 3; ++axis)
        if (maxs[axis] - mins[axis] > size) {
            RadWinding front, back;
            clipAxial(w, axis, (maxs[axis] + mins[axis]) * 0.5f, front, back);
            subdivide(front, size, src, s, out);
            subdivide(back, size, src, s, out);
            return;
        }
    const float area = windingArea(w);
    if (area < 1 || area > 20000000.0f) return;
    const Sampled sampled = WindingSampler(src, s).sample(w);
    if (size > kMinSubdivide &&
        (sampled.gradient.x > kMaxGradient || sampled.gradient.y > kMaxGradient || sampled.gradient.z > kMaxGradient)) {
        subdivide(w, size * 0.5f, src, s, out);
        return;
    }
    glm::vec3 normal(0);
    for (const RadVert& v : w) normal += v.normal;
    normal /= float(w.size());
    const float len = glm::length(normal);
    if (len == 0) return;
    normal /= len;
    if (glm::length(sampled.average) < kMinColor) return;
    out.push_back(bounceLight(w, normal, sampled.average, area, src, s));
}

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

RadVert radVert(const BspDrawVert& d, const glm::vec2& luxel, const glm::vec3& color) {
    RadVert v;
    v.xyz = gv(d.xyz);
    v.normal = gv(d.normal);
    v.st = {d.st[0], d.st[1]};
    v.luxel = luxel;
    v.color = color;
    return v;
}

// The windings of one surface: a face's or model's triangles; a patch's mesh
// quads, each flat one whole and the others as two triangles.
template <class Fn>
void forEachWinding(const Bsp& b, uint32_t surface, const RawLightmap* raw, const std::vector<glm::vec3>& vertexLight,
                    Fn&& fn) {
    const BspSurface& s = b.surfaces[surface];
    const size_t first = size_t(s.firstVert);
    auto vertexColor = [&](size_t v) { return v < vertexLight.size() ? vertexLight[v] : glm::vec3(0); };
    if (s.surfaceType != SurfacePatch) {
        for (int i = 0; i + 2 < s.numIndexes; i += 3) {
            RadWinding w;
            for (int k = 0; k < 3; ++k) {
                const int vi = b.drawIndexes[size_t(s.firstIndex + i + k)];
                if (vi < 0 || vi >= s.numVerts) return;
                const glm::vec2 lx = raw ? raw->vertexLuxel(b, surface, vi) : glm::vec2(0);
                w.push_back(radVert(b.drawVerts[first + size_t(vi)], lx, vertexColor(first + size_t(vi))));
            }
            fn(w);
        }
        return;
    }
    if (s.patchWidth < 3 || s.patchHeight < 3) return;
    // The control grid's (column, row) rides in the lightmap coordinates
    // through the tessellation: it gives luxels (a patch-mapped lightmap is
    // linear in it) and the nearest control vertex's colour.
    std::vector<BspDrawVert> control(b.drawVerts.begin() + std::ptrdiff_t(first),
                                     b.drawVerts.begin() + std::ptrdiff_t(first + size_t(s.numVerts)));
    for (int i = 0; i < s.numVerts; ++i) {
        control[size_t(i)].lightmap[0] = float(i % s.patchWidth);
        control[size_t(i)].lightmap[1] = float(i / s.patchWidth);
    }
    const PatchMesh mesh = q3map2LightMesh(control.data(), s.patchWidth, s.patchHeight);
    auto vert = [&](uint32_t i) {
        const BspDrawVert& d = mesh.verts[i];
        const glm::vec2 grid(d.lightmap[0], d.lightmap[1]);
        glm::vec2 lx(0);
        if (raw && raw->patch)
            lx = {grid.x / float(s.patchWidth - 1) * float(raw->width - 1),
                  grid.y / float(s.patchHeight - 1) * float(raw->height - 1)};
        else if (raw)
            lx = raw->pointLuxel(gv(d.xyz));
        const int cx = std::clamp(int(grid.x + 0.5f), 0, s.patchWidth - 1);
        const int cy = std::clamp(int(grid.y + 0.5f), 0, s.patchHeight - 1);
        return radVert(d, lx, vertexColor(first + size_t(cy * s.patchWidth + cx)));
    };
    forEachMeshQuad(mesh, [&](const uint32_t (&q)[4], bool flat) {
        if (flat) {
            fn(RadWinding{vert(q[0]), vert(q[1]), vert(q[2]), vert(q[3])});
        } else {
            fn(RadWinding{vert(q[0]), vert(q[1]), vert(q[2])});
            fn(RadWinding{vert(q[0]), vert(q[2]), vert(q[3])});
        }
    });
}

// Whether q3map2 bounces light off a surface with this shader.
bool reflects(const ShaderInfo& si, const BspShader* bs) {
    if (si.bounceScale.value_or(1.0f) <= 0) return false;
    if (si.has(ParmSky) || si.autosprite || si.has(ParmNoDraw) || si.has(ParmTrans)) return false;
    if (bs && ((uint32_t(bs->surfaceFlags) & kSurfNoDraw) || (uint32_t(bs->contentFlags) & kContentsTranslucent)))
        return false;
    return true;
}

}  // namespace

std::vector<glm::vec3> passLuxels(const RawLightmap& raw, const std::vector<glm::vec3>& light) {
    const int w = raw.width, h = raw.height;
    std::vector<glm::vec3> out(raw.luxelCount(), glm::vec3(-1));
    auto mapped = [&](int x, int y) { return raw.luxelTri[size_t(y) * size_t(w) + size_t(x)] >= 0; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            if (mapped(x, y)) {
                out[i] = glm::max(light[i], glm::vec3(0));
                continue;
            }
            glm::vec3 sum(0);
            int n = 0;
            for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
                for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx)
                    if (mapped(xx, yy)) {
                        sum += light[size_t(yy) * size_t(w) + size_t(xx)];
                        ++n;
                    }
            if (n) out[i] = glm::max(sum / float(n), glm::vec3(0));
        }
    return out;
}

std::vector<Light> createBounceLights(const LightInputs& in, const std::vector<SurfaceSettings>& settings,
                                      const LightmapLayout& layout, const PassLight& pass,
                                      const BounceLightSettings& s, ThreadPool& pool) {
    const Bsp& b = in.bsp;
    std::vector<std::vector<Light>> perSurface(b.surfaces.size());
    pool.forEach(b.surfaces.size(), [&](size_t i, unsigned) {
        const SurfaceSettings& ss = settings[i];
        const BspSurface& surf = b.surfaces[i];
        if (!ss.shader || ss.lighting == SurfaceLighting::None) return;
        if (surf.surfaceType != SurfacePlanar && surf.surfaceType != SurfaceTriangles && surf.surfaceType != SurfacePatch &&
            surf.surfaceType != SurfaceFoliage)
            return;
        const BspShader* bs = surf.shaderNum >= 0 && size_t(surf.shaderNum) < b.shaders.size()
                                  ? &b.shaders[size_t(surf.shaderNum)] : nullptr;
        if (!reflects(*ss.shader, bs)) return;
        SurfaceSource src;
        src.si = ss.shader;
        for (const std::string& name : ss.shader->colorImageCandidates())
            if ((src.image = in.images ? in.images->get(name) : nullptr)) break;
        if (src.image && (src.image->width < 1 || src.image->height < 1))
            src.averageColor = glm::vec3(src.image->averageColor[0], src.image->averageColor[1], src.image->averageColor[2]) * 255.0f;
        src.bounceScale = ss.shader->bounceScale.value_or(1.0f);
        src.twoSided = ss.shader->has(ParmFog) || ss.shader->twoSided;
        const int32_t r = i < layout.surfaceRaw.size() ? layout.surfaceRaw[i] : -1;
        const RawLightmap* raw = r >= 0 ? &layout.raws[size_t(r)] : nullptr;
        if (raw) {
            src.luxels = &pass.luxels[size_t(r)];
            src.width = raw->width;
            src.height = raw->height;
            if (src.luxels->size() != raw->luxelCount()) return;
        }
        const bool sizeSet = ss.shader->keys.count("q3map_lightsubdivide") > 0 && ss.shader->lightSubdivide > 0;
        const float size = sizeSet ? ss.shader->lightSubdivide : kDefaultSubdivide;
        forEachWinding(b, uint32_t(i), raw, pass.vertexes,
                       [&](const RadWinding& w) { subdivide(w, size, src, s, perSurface[i]); });
    }, 4);
    std::vector<Light> out;
    for (auto& v : perSurface) out.insert(out.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    return out;
}

}  // namespace q3
