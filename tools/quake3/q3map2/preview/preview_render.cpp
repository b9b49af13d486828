#include "preview_render.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "rnm_basis.h"

namespace q3 {

namespace {

constexpr int kMaxLayers = 8;     // blended or cut-out surfaces a ray passes through
constexpr float kDegrees = 3.14159265358979f / 180.0f;

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

class Shader {
public:
    Shader(const Bsp& bsp, const PreviewScene& scene, const std::vector<const PreviewMaterial*>& materials,
           const PreviewLighting& lighting, const PreviewSettings& st, float pixelAngle, const glm::vec3& eye)
        : bsp_(bsp),
          scene_(scene),
          materials_(materials),
          lighting_(lighting),
          identityLight_(1.0f / float(1 << std::max(0, st.overBrightBits))),
          pixelAngle_(pixelAngle),
          eye_(eye),
          // HDR light is not clamped where the engine's bytes and framebuffer would clamp it.
          ceiling_(lighting.hdr ? 1e30f : 1.0f) {}

    // Framebuffer colour (before the overbright ramp) along a ray.
    glm::vec3 trace(Ray ray, int layer, uint64_t& rays) const {
        while (layer < kMaxLayers) {
            ++rays;
            Hit h = scene_.trace->closestHit(ray, TraceSet::Opaque);
            if (!h.hit) return glm::vec3(0);
            const PreviewTriangle& tri = scene_.triangles[h.triangle];
            const PreviewMaterial* m = materials_[tri.surface];
            if (m->sky) return m->skyAt(ray.dir, identityLight_);
            glm::vec3 fb(0);
            bool covered = shade(ray, h, tri, *m, layer, rays, fb);
            if (covered) return fb;
            // Cut out here: go on behind the hit.
            ray.tmin = h.t + 0.01f;
            ++layer;
        }
        return glm::vec3(0);
    }

private:
    glm::vec3 lightmapAt(int page, glm::vec2 st) const { return pageAt(lighting_.pages, page, st); }

    // The RNM view's light: the basis pages weighted by the bump texel, as a
    // renderer blends them (docs/rnm.md): for a normal n (tangent space),
    // w_i = max(0, n . b_i)^2 normalised; for an SSBump texel, w_i = its
    // channel i / 3.
    glm::vec3 bumpedLightAt(int page, glm::vec2 lst, const PreviewMaterial& m, glm::vec2 st, float footprint) const {
        glm::vec4 t = m.bump->sample(st, footprint);
        float w[3];
        if (m.ssbump) {
            for (int i = 0; i < 3; ++i) w[i] = t[i] / 3;
        } else {
            glm::vec3 n = glm::vec3(t) * 2.0f - 1.0f;
            float len = glm::length(n);
            n = len > 1e-6f ? n / len : glm::vec3(0, 0, 1);
            float sum = 0;
            for (int i = 0; i < 3; ++i) {
                float d = std::max(0.0f, glm::dot(n, rnmTangentBasis()[size_t(i)]));
                w[i] = d * d;
                sum += w[i];
            }
            for (float& x : w) x = sum > 0 ? x / sum : 1.0f / 3;
        }
        glm::vec3 c(0);
        for (size_t i = 0; i < 3; ++i) c += pageAt(lighting_.basisPages[i], page, lst) * w[i];
        return c;
    }

    glm::vec3 pageAt(const std::vector<glm::vec3>& pages, int page, glm::vec2 st) const {
        if (page < 0 || page >= lighting_.pageCount) return glm::vec3(1);
        const int P = lighting_.pageSize;
        const glm::vec3* px = &pages[size_t(page) * size_t(P) * size_t(P)];
        float fx = std::clamp(st.x, 0.0f, 1.0f) * float(P) - 0.5f, fy = std::clamp(st.y, 0.0f, 1.0f) * float(P) - 0.5f;
        int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        float ax = fx - float(x0), ay = fy - float(y0);
        auto at = [&](int x, int y) {
            x = std::clamp(x, 0, P - 1);
            y = std::clamp(y, 0, P - 1);
            return px[size_t(y) * size_t(P) + size_t(x)];
        };
        return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), ax), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), ax), ay);
    }

    // Draws the surface's stages at the hit into fb; false when its alpha
    // test cuts the hit out.
    bool shade(const Ray& ray, const Hit& h, const PreviewTriangle& tri, const PreviewMaterial& m, int layer,
               uint64_t& rays, glm::vec3& fb) const {
        const float w0 = 1 - h.u - h.v, w1 = h.u, w2 = h.v;
        auto mix3 = [&](auto a, auto b, auto c) { return a * w0 + b * w1 + c * w2; };
        const BspDrawVert &a = tri.v[0], &b = tri.v[1], &c = tri.v[2];
        glm::vec2 st = mix3(glm::vec2(a.st[0], a.st[1]), glm::vec2(b.st[0], b.st[1]), glm::vec2(c.st[0], c.st[1]));
        glm::vec2 lst = mix3(glm::vec2(a.lightmap[0], a.lightmap[1]), glm::vec2(b.lightmap[0], b.lightmap[1]),
                             glm::vec2(c.lightmap[0], c.lightmap[1]));
        glm::vec3 vc = mix3(tri.light[0], tri.light[1], tri.light[2]);
        glm::vec3 n = glm::normalize(mix3(gv(a.normal), gv(b.normal), gv(c.normal)));
        const glm::vec3 p = ray.origin + ray.dir * h.t;
        float cosine = std::max(0.05f, std::fabs(glm::dot(n, ray.dir)));
        float footprint = tri.stPerUnit * h.t * pixelAngle_ / cosine;
        const BspSurface& surf = bsp_.surfaces[tri.surface];

        // Alpha tests decide first whether anything is drawn here.
        struct Sampled {
            glm::vec3 color;
            float alpha;
        } sampled[16];
        const size_t count = std::min<size_t>(m.stages.size(), 16);
        for (size_t i = 0; i < count; ++i) {
            const PreviewStage& s = m.stages[i];
            glm::vec4 texel(1);
            if (s.lightmap) {
                if (m.bump && lighting_.rnm()) texel = glm::vec4(bumpedLightAt(surf.lightmapNum, lst, m, st, footprint), 1);
                else texel = glm::vec4(lightmapAt(surf.lightmapNum, lst), 1);
            } else if (s.image) {
                glm::vec2 uv = st;
                if (s.environment) {
                    glm::vec3 viewer = glm::normalize(eye_ - p);
                    glm::vec3 r = n * (2 * glm::dot(n, viewer)) - viewer;
                    uv = glm::vec2(0.5f + r.y * 0.5f, 0.5f - r.z * 0.5f);
                }
                texel = s.image->sample(uv, s.environment ? 0.0f : footprint);
            }
            if (!alphaPasses(s.alphaTest, texel.a)) return false;
            glm::vec3 factor(1);
            switch (s.color) {
            case StageColor::Identity: break;
            case StageColor::IdentityLighting: factor = glm::vec3(identityLight_); break;
            case StageColor::Vertex: factor = vc * identityLight_; break;
            case StageColor::ExactVertex: factor = vc; break;
            case StageColor::Constant: factor = s.constant; break;
            }
            sampled[i] = {glm::vec3(texel) * factor, texel.a};
        }
        if (m.translucent) {
            Ray behind = ray;
            behind.tmin = h.t + 0.01f;
            fb = trace(behind, layer + 1, rays);
        }
        for (size_t i = 0; i < count; ++i) {
            const PreviewStage& s = m.stages[i];
            const glm::vec3 src = glm::clamp(sampled[i].color, 0.0f, ceiling_);
            const float alpha = sampled[i].alpha;
            auto factor = [&](BlendFactor f) -> glm::vec3 {
                switch (f) {
                case BlendFactor::One: return glm::vec3(1);
                case BlendFactor::Zero: return glm::vec3(0);
                case BlendFactor::SrcColor: return src;
                case BlendFactor::OneMinusSrcColor: return glm::max(glm::vec3(1) - src, 0.0f);
                case BlendFactor::DstColor: return fb;
                case BlendFactor::OneMinusDstColor: return glm::max(glm::vec3(1) - fb, 0.0f);
                case BlendFactor::SrcAlpha: return glm::vec3(alpha);
                case BlendFactor::OneMinusSrcAlpha: return glm::vec3(1 - alpha);
                case BlendFactor::DstAlpha: return glm::vec3(1);
                case BlendFactor::OneMinusDstAlpha: return glm::vec3(0);
                }
                return glm::vec3(1);
            };
            fb = glm::clamp(src * factor(s.srcFactor) + fb * factor(s.dstFactor), 0.0f, ceiling_);
        }
        return true;
    }

    const Bsp& bsp_;
    const PreviewScene& scene_;
    const std::vector<const PreviewMaterial*>& materials_;
    const PreviewLighting& lighting_;
    float identityLight_;
    float pixelAngle_;
    glm::vec3 eye_;
    float ceiling_;
};

}  // namespace

PreviewFrame renderPreview(const Bsp& bsp, const PreviewScene& scene, const std::vector<const PreviewMaterial*>& materials,
                           const PreviewLighting& lighting, const PreviewCamera& cam, const PreviewSettings& st,
                           ThreadPool& pool) {
    PreviewFrame f;
    f.width = st.width;
    f.height = st.height;
    f.rgb.assign(size_t(st.width) * size_t(st.height) * 3, 0);
    const float yaw = cam.yawDegrees * kDegrees, pitch = cam.pitchDegrees * kDegrees;
    const float cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    const glm::vec3 forward(cp * cy, cp * sy, -sp), right(sy, -cy, 0), up(sp * cy, sp * sy, cp);
    const float tx = std::tan(cam.fovXDegrees * kDegrees * 0.5f), ty = tx * float(st.height) / float(st.width);
    const float pixelAngle = 2 * tx / float(st.width);
    const float ramp = float(1 << std::max(0, st.overBrightBits));
    const int n = std::max(1, st.samples);
    const float gain = std::exp2(st.exposure);
    Shader shader(bsp, scene, materials, lighting, st, pixelAngle, cam.origin);
    std::atomic<uint64_t> rays{0};
    pool.parallelFor(size_t(st.height), 4, [&](size_t begin, size_t end, unsigned) {
        uint64_t local = 0;
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < st.width; ++x) {
                glm::vec3 sum(0);
                for (int j = 0; j < n; ++j)
                    for (int i = 0; i < n; ++i) {
                        float px = (float(x) + (float(i) + 0.5f) / float(n)) / float(st.width);
                        float py = (float(y) + (float(j) + 0.5f) / float(n)) / float(st.height);
                        Ray r;
                        r.origin = cam.origin;
                        r.dir = glm::normalize(forward + right * ((2 * px - 1) * tx) + up * ((1 - 2 * py) * ty));
                        r.tmin = 0;
                        r.tmax = 1e6f;
                        // The gamma ramp's overbright doubling, clamped as the display does;
                        // HDR light is exposed and tone mapped instead.
                        glm::vec3 c = shader.trace(r, 0, local) * ramp;
                        if (lighting.hdr)
                            for (int k = 0; k < 3; ++k) c[k] = toneMapFilmic(c[k] * gain);
                        sum += glm::min(c, glm::vec3(1));
                    }
                sum /= float(n * n);
                uint8_t* o = &f.rgb[(y * size_t(st.width) + size_t(x)) * 3];
                for (int k = 0; k < 3; ++k) o[k] = uint8_t(std::lround(std::clamp(sum[k], 0.0f, 1.0f) * 255.0f));
            }
        rays.fetch_add(local, std::memory_order_relaxed);
    });
    f.rays = rays.load();
    return f;
}

}  // namespace q3
