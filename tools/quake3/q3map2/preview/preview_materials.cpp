#include "preview_materials.h"

#include <algorithm>
#include <cmath>

#include "common/strings.h"
#include "bump_sources.h"
#include "rnm_basis.h"

namespace q3 {

namespace {

// One box-filtered halving (odd sizes keep their last row or column).
void halve(const std::vector<glm::vec4>& in, int w, int h, std::vector<glm::vec4>& out, int& ow, int& oh) {
    ow = std::max(1, w / 2);
    oh = std::max(1, h / 2);
    out.assign(size_t(ow) * size_t(oh), glm::vec4(0));
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            glm::vec4 s(0);
            int n = 0;
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    int sx = std::min(w - 1, 2 * x + dx), sy = std::min(h - 1, 2 * y + dy);
                    s += in[size_t(sy) * size_t(w) + size_t(sx)];
                    ++n;
                }
            out[size_t(y) * size_t(ow) + size_t(x)] = s / float(n);
        }
}

BlendFactor factorOf(const std::string& f, bool& ok) {
    static const std::pair<const char*, BlendFactor> names[] = {
        {"gl_one", BlendFactor::One},
        {"gl_zero", BlendFactor::Zero},
        {"gl_src_color", BlendFactor::SrcColor},
        {"gl_one_minus_src_color", BlendFactor::OneMinusSrcColor},
        {"gl_dst_color", BlendFactor::DstColor},
        {"gl_one_minus_dst_color", BlendFactor::OneMinusDstColor},
        {"gl_src_alpha", BlendFactor::SrcAlpha},
        {"gl_one_minus_src_alpha", BlendFactor::OneMinusSrcAlpha},
        {"gl_dst_alpha", BlendFactor::DstAlpha},
        {"gl_one_minus_dst_alpha", BlendFactor::OneMinusDstAlpha},
    };
    for (const auto& [n, v] : names)
        if (f == n) return v;
    ok = false;
    return BlendFactor::One;
}

// blendFunc's words (the shorthands add, filter and blend included); false
// when they are not a blend the engine knows.
bool blendOf(const std::string& b, BlendFactor& src, BlendFactor& dst) {
    src = BlendFactor::One;
    dst = BlendFactor::Zero;
    if (b.empty()) return true;
    if (b == "add") {
        dst = BlendFactor::One;
        return true;
    }
    if (b == "filter") {
        src = BlendFactor::DstColor;
        return true;
    }
    if (b == "blend") {
        src = BlendFactor::SrcAlpha;
        dst = BlendFactor::OneMinusSrcAlpha;
        return true;
    }
    std::vector<std::string> w = splitWhitespace(b);
    if (w.size() != 2) return false;
    bool ok = true;
    src = factorOf(w[0], ok);
    dst = factorOf(w[1], ok);
    return ok;
}

// The engine's default colour source when a stage names none: identity
// lighting for stages whose source factor is one or the source alpha (or
// with no blend), identity for the others (the multiplying ones).
StageColor defaultColor(BlendFactor src) {
    return src == BlendFactor::One || src == BlendFactor::SrcAlpha ? StageColor::IdentityLighting
                                                                    : StageColor::Identity;
}

float number(const std::vector<std::string>& a, size_t i, float fallback) {
    if (i >= a.size()) return fallback;
    auto v = parseNumber(a[i]);
    return v ? float(*v) : fallback;
}

}  // namespace

glm::vec4 MipImage::sampleLevel(int level, glm::vec2 st) const {
    const int w = widths[size_t(level)], h = heights[size_t(level)];
    const std::vector<glm::vec4>& px = levels[size_t(level)];
    float fx = st.x * float(w) - 0.5f, fy = st.y * float(h) - 0.5f;
    float x0f = std::floor(fx), y0f = std::floor(fy);
    float ax = fx - x0f, ay = fy - y0f;
    auto at = [&](int x, int y) {
        if (clamp) {
            x = std::clamp(x, 0, w - 1);
            y = std::clamp(y, 0, h - 1);
        } else {
            x = ((x % w) + w) % w;
            y = ((y % h) + h) % h;
        }
        return px[size_t(y) * size_t(w) + size_t(x)];
    };
    // Far texture coordinates lose precision as ints; wrap them first.
    int x0 = int(std::fmod(x0f, float(w) * 1024.0f)), y0 = int(std::fmod(y0f, float(h) * 1024.0f));
    glm::vec4 top = at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax;
    glm::vec4 bottom = at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax;
    return top * (1 - ay) + bottom * ay;
}

glm::vec4 MipImage::sample(glm::vec2 st, float footprint) const {
    // The level of detail lambda = log2(texels per pixel): bilinear in the
    // two levels around it, mixed (GL_LINEAR_MIPMAP_LINEAR).
    float lambda = footprint > 0 ? std::log2(footprint * float(widths[0])) : 0.0f;
    const int last = int(levels.size()) - 1;
    if (!(lambda > 0) || last == 0) return sampleLevel(0, st);
    if (lambda >= float(last)) return sampleLevel(last, st);
    int l0 = int(std::floor(lambda));
    float f = lambda - float(l0);
    return sampleLevel(l0, st) * (1 - f) + sampleLevel(l0 + 1, st) * f;
}

std::shared_ptr<const MipImage> makeMipImage(const Image& img, int picmip, bool mipmaps, bool clamp) {
    auto m = std::make_shared<MipImage>();
    m->clamp = clamp;
    int w = img.width, h = img.height;
    std::vector<glm::vec4> base(size_t(w) * size_t(h));
    for (size_t i = 0; i < base.size(); ++i)
        base[i] = glm::vec4(img.rgba[4 * i], img.rgba[4 * i + 1], img.rgba[4 * i + 2], img.rgba[4 * i + 3]) / 255.0f;
    for (int k = 0; k < picmip && (w > 1 || h > 1); ++k) {
        std::vector<glm::vec4> half;
        int hw, hh;
        halve(base, w, h, half, hw, hh);
        base.swap(half);
        w = hw;
        h = hh;
    }
    m->levels.push_back(std::move(base));
    m->widths.push_back(w);
    m->heights.push_back(h);
    while (mipmaps && (w > 1 || h > 1)) {
        std::vector<glm::vec4> half;
        int hw, hh;
        halve(m->levels.back(), w, h, half, hw, hh);
        m->levels.push_back(std::move(half));
        m->widths.push_back(hw);
        m->heights.push_back(hh);
        w = hw;
        h = hh;
    }
    return m;
}

glm::vec3 PreviewMaterial::skyAt(const glm::vec3& d, float identityLight) const {
    // The engine's box sides map (s, t) in [-1, 1] to directions; this is
    // the inverse, per major axis.
    const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    int side;
    float s, t;
    if (ax >= ay && ax >= az) {
        side = d.x > 0 ? 0 : 1;
        s = d.x > 0 ? -d.y / ax : d.y / ax;
        t = d.z / ax;
    } else if (ay >= az) {
        side = d.y > 0 ? 2 : 3;
        s = d.y > 0 ? d.x / ay : -d.x / ay;
        t = d.z / ay;
    } else {
        side = d.z > 0 ? 4 : 5;
        s = -d.y / az;
        t = d.z > 0 ? -d.x / az : d.x / az;
    }
    const MipImage* img = skyBox[side].get();
    if (!img) return skyColor;
    glm::vec2 st((s + 1) * 0.5f, 1 - (t + 1) * 0.5f);
    return glm::vec3(img->sampleLevel(0, st)) * identityLight;
}

std::shared_ptr<const MipImage> PreviewMaterials::image(const std::string& path, bool noPicmip, bool mipmaps,
                                                        bool clamp) {
    std::string key = format("%s|%d|%d|%d", normalizeGamePath(path).c_str(), int(noPicmip), int(mipmaps), int(clamp));
    auto it = mips_.find(key);
    if (it != mips_.end()) return it->second;
    std::shared_ptr<const MipImage> m;
    if (auto img = images_.get(path)) m = makeMipImage(*img, noPicmip ? 0 : picmip_, mipmaps, clamp);
    mips_.emplace(key, m);
    return m;
}

const PreviewMaterial& PreviewMaterials::get(const ShaderInfo& si, bool lightmapped) {
    std::string key = si.name + (lightmapped ? "|lm" : "|v");
    auto it = materials_.find(key);
    if (it != materials_.end()) return it->second;
    return materials_.emplace(key, build(si, lightmapped)).first->second;
}

namespace {

// A sky shader's box sides (skyParms' far box) and the colour that stands in
// for them: the sides' average, else the first stage image's.
void setSky(PreviewMaterial& m, const ShaderInfo& si, ImageCache& images, int picmip, float identityLight) {
    // The sky box is drawn at identity lighting; its average colour
    // stands in for it.
    m.sky = true;
    glm::vec3 sum(0);
    int n = 0;
    if (!si.skyParms.empty() && si.skyParms[0] != "-") {
        const char* sides[6] = {"_rt", "_lf", "_bk", "_ft", "_up", "_dn"};
        for (int k = 0; k < 6; ++k)
            if (auto img = images.get(si.skyParms[0] + sides[k])) {
                m.skyBox[k] = makeMipImage(*img, si.noPicmip ? 0 : picmip, false, true);
                sum += glm::vec3(img->averageColor[0], img->averageColor[1], img->averageColor[2]);
                ++n;
            }
    }
    if (n == 0)
        for (const ShaderStage& st : si.stages)
            if (auto img = st.map.empty() || st.map[0] == '$' ? nullptr : images.get(st.map)) {
                sum += glm::vec3(img->averageColor[0], img->averageColor[1], img->averageColor[2]);
                n = 1;
                break;
            }
    m.skyColor = n > 0 ? sum / float(n) * identityLight : glm::vec3(0.25f);
}

// The engine's implicit shaders: lightmap times texture, or the
// texture times the exact vertex colour.
void addImplicitStages(PreviewMaterial& m, std::shared_ptr<const MipImage> texture, bool lightmapped) {
    PreviewStage tex;
    tex.image = std::move(texture);
    if (lightmapped) {
        PreviewStage lm;
        lm.lightmap = true;
        lm.color = StageColor::Identity;
        m.stages.push_back(lm);
        tex.srcFactor = BlendFactor::DstColor;
        tex.color = StageColor::Identity;
    } else {
        tex.color = StageColor::ExactVertex;
    }
    m.stages.push_back(tex);
}

// A stage's colour source from its rgbGen words `g`; with none, or one not
// named here, the engine's default for the stage's blend.
void setStageColor(PreviewStage& ps, const std::vector<std::string>& g, float identityLight) {
    ps.color = defaultColor(ps.srcFactor);
    if (g.empty()) return;
    if (g[0] == "identity") ps.color = StageColor::Identity;
    else if (g[0] == "identitylighting") ps.color = StageColor::IdentityLighting;
    else if (g[0] == "vertex") ps.color = StageColor::Vertex;
    else if (g[0] == "exactvertex") ps.color = StageColor::ExactVertex;
    else if (g[0] == "const" || g[0] == "constant") {
        ps.color = StageColor::Constant;
        size_t o = g.size() > 1 && g[1] == "(" ? 2 : 1;
        ps.constant = glm::vec3(number(g, o, 1), number(g, o + 1, 1), number(g, o + 2, 1));
    } else if (g[0] == "wave") {
        // A waveform's mean is its base, at identity lighting.
        ps.color = StageColor::Constant;
        ps.constant = glm::vec3(std::clamp(number(g, 2, 1), 0.0f, 1.0f) * identityLight);
    } else if (g[0] == "entity" || g[0] == "oneminusentity") {
        ps.color = StageColor::Identity;
    }
}

}  // namespace

PreviewMaterial PreviewMaterials::build(const ShaderInfo& si, bool lightmapped) {
    PreviewMaterial m;
    if (vfs_ && lightmapped) {
        BumpSource b = bumpSource(si, *vfs_);
        if (b.bumped && !b.image.empty()) {
            m.bump = image(b.image, si.noPicmip, !si.noMipmaps, false);
            m.ssbump = b.ssbump;
        }
    }
    if (si.has(ParmNoDraw) || si.has(ParmFog)) {
        m.draw = false;
        return m;
    }
    if (si.has(ParmSky)) {
        setSky(m, si, images_, picmip_, identityLight_);
        return m;
    }
    const bool mipmaps = !si.noMipmaps;
    auto texture = [&](const std::string& path, bool clamp) -> std::shared_ptr<const MipImage> {
        if (white_) return nullptr;
        return image(path, si.noPicmip, mipmaps, clamp);
    };
    if (!si.fromScript || si.stages.empty()) {
        if (si.fromScript) {
            // A script with no stages draws nothing (clip, hint and the like).
            m.draw = false;
            return m;
        }
        addImplicitStages(m, texture(si.name, false), lightmapped);
        return m;
    }
    for (const ShaderStage& st : si.stages) {
        if (st.normalMap) continue;
        PreviewStage ps;
        if (!blendOf(st.blendFunc, ps.srcFactor, ps.dstFactor)) continue;
        if (st.lightmapStage) {
            // Without a lightmap the engine binds its white image.
            ps.lightmap = lightmapped;
        } else if (!iequals(st.map, "$whiteimage") && !st.map.empty() && st.map[0] != '*') {
            ps.image = texture(st.map, st.clampMap);
        }
        ps.environment = st.tcGen == "environment";
        setStageColor(ps, st.rgbGen, identityLight_);
        ps.alphaTest = alphaFuncFromName(st.alphaFunc);
        m.stages.push_back(ps);
    }
    if (m.stages.empty()) {
        m.draw = false;
        return m;
    }
    m.translucent = m.stages.front().srcFactor != BlendFactor::One || m.stages.front().dstFactor != BlendFactor::Zero;
    return m;
}

}  // namespace q3
