#include "preview_lighting.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <stb/stb_image_write.h>

#include "common/safe_file.h"
#include "common/strings.h"
#include "hdr/hdr_files.h"

namespace q3 {

namespace {

constexpr int kLumpPage = 128;

void requireFile(const std::filesystem::path& p) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        throw std::runtime_error(p.string() + ": missing (the HDR views read the sidecars of q3map2 -light -hdr)");
}

std::vector<uint8_t> readWhole(const std::filesystem::path& p) {
    requireFile(p);
    FILE* f = std::fopen(p.string().c_str(), "rb");
    if (!f) throw std::runtime_error(p.string() + ": cannot open");
    std::vector<uint8_t> out;
    uint8_t buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.insert(out.end(), buf, buf + n);
    std::fclose(f);
    return out;
}

std::set<int> pagesInUse(const Bsp& bsp) {
    std::set<int> used;
    for (const BspSurface& s : bsp.surfaces)
        if (s.lightmapNum >= 0) used.insert(s.lightmapNum);
    return used;
}

uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

glm::vec3 shiftLightingBytes(const uint8_t rgb[3], int shift) {
    int r = shift >= 0 ? rgb[0] << shift : rgb[0] >> -shift;
    int g = shift >= 0 ? rgb[1] << shift : rgb[1] >> -shift;
    int b = shift >= 0 ? rgb[2] << shift : rgb[2] >> -shift;
    if ((r | g | b) > 255) {
        int m = std::max({r, g, b});
        r = r * 255 / m;
        g = g * 255 / m;
        b = b * 255 / m;
    }
    return glm::vec3(float(r), float(g), float(b)) / 255.0f;
}

PreviewLighting ldrLighting(const Bsp& bsp, int shift) {
    PreviewLighting l;
    l.pageSize = kLumpPage;
    l.pages.resize(bsp.lightmaps.size() / 3);
    for (size_t i = 0; i < l.pages.size(); ++i) l.pages[i] = shiftLightingBytes(&bsp.lightmaps[3 * i], shift);
    l.pageCount = int(l.pages.size() / size_t(kLumpPage * kLumpPage));
    l.vertexLight.resize(bsp.drawVerts.size());
    for (size_t i = 0; i < l.vertexLight.size(); ++i) l.vertexLight[i] = shiftLightingBytes(bsp.drawVerts[i].color, shift);
    return l;
}

namespace {

PreviewLighting loadHdr(const Bsp& bsp, const std::filesystem::path& dir, int shift, bool rnm) {
    PreviewLighting l;
    l.hdr = true;
    const float scale = std::ldexp(1.0f, shift);
    const std::set<int> used = pagesInUse(bsp);
    l.pageCount = used.empty() ? 0 : *used.rbegin() + 1;
    bool sized = false;
    for (int p : used) {
        std::filesystem::path file = dir / format("lm_%04d.exr", p);
        int w = 0, h = 0;
        requireFile(file);
        std::vector<HdrLayer> layers = readExr(file.string(), w, h);
        auto main = std::find_if(layers.begin(), layers.end(), [](const HdrLayer& x) { return x.name.empty(); });
        if (main == layers.end() || w != h || w < 1)
            throw std::runtime_error(file.string() + ": not a square page with R, G, B channels");
        if (!sized) {
            l.pageSize = w;
            l.pages.assign(size_t(l.pageCount) * size_t(w) * size_t(w), glm::vec3(0));
            if (rnm)
                for (auto& b : l.basisPages) b.assign(l.pages.size(), glm::vec3(0));
            sized = true;
        } else if (w != l.pageSize) {
            throw std::runtime_error(file.string() + format(": %dx%d, the other pages are %dx%d", w, h, l.pageSize, l.pageSize));
        }
        auto copy = [&](const HdrLayer& layer, std::vector<glm::vec3>& into) {
            glm::vec3* out = &into[size_t(p) * size_t(w) * size_t(w)];
            for (size_t i = 0; i < size_t(w) * size_t(w); ++i)
                out[i] = glm::vec3(layer.rgb[3 * i], layer.rgb[3 * i + 1], layer.rgb[3 * i + 2]) * scale;
        };
        copy(*main, l.pages);
        if (rnm)
            for (size_t b = 0; b < 3; ++b) {
                std::string name = format("rnm%zu", b);
                auto layer = std::find_if(layers.begin(), layers.end(), [&](const HdrLayer& x) { return x.name == name; });
                if (layer == layers.end())
                    throw std::runtime_error(file.string() + ": no " + name + " layer (relight with -rnm)");
                copy(*layer, l.basisPages[b]);
            }
    }
    std::filesystem::path vfile = dir / "vertexlight.q3lf";
    std::string kind;
    uint32_t comps = 0;
    std::vector<float> v = decodeFloatSidecar(readWhole(vfile), kind, comps);
    if (kind != "VERT" || comps != 3 || v.size() != bsp.drawVerts.size() * 3)
        throw std::runtime_error(vfile.string() + format(": %zu values of %u, the BSP has %zu drawverts (relight with -hdr)",
                                                         v.size(), comps, bsp.drawVerts.size()));
    l.vertexLight.resize(bsp.drawVerts.size());
    for (size_t i = 0; i < l.vertexLight.size(); ++i) l.vertexLight[i] = glm::vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]) * scale;
    return l;
}

}  // namespace

PreviewLighting hdrLighting(const Bsp& bsp, const std::filesystem::path& dir, int shift) {
    return loadHdr(bsp, dir, shift, false);
}

PreviewLighting rnmLighting(const Bsp& bsp, const std::filesystem::path& dir, int shift) {
    return loadHdr(bsp, dir, shift, true);
}


float toneMapFilmic(float x) {
    constexpr float knee = 0.6f;
    if (!(x > knee)) return std::max(0.0f, x);
    const float room = 1 - knee;
    return knee + room * (1 - std::exp(-(x - knee) / room));
}

std::vector<uint8_t> encodePngRgb(int width, int height, const std::vector<uint8_t>& rgb) {
    std::vector<uint8_t> out;
    auto sink = [](void* ctx, void* data, int size) {
        auto* v = static_cast<std::vector<uint8_t>*>(ctx);
        const auto* b = static_cast<const uint8_t*>(data);
        v->insert(v->end(), b, b + size);
    };
    if (!stbi_write_png_to_func(sink, &out, width, height, 3, rgb.data(), width * 3))
        throw std::runtime_error("PNG encoding failed");
    return out;
}

std::vector<std::filesystem::path> writeLightPages(const Bsp& bsp, const std::filesystem::path& dir, bool hdr,
                                                   float exposure) {
    std::vector<std::filesystem::path> written;
    if (!hdr) {
        const size_t texels = size_t(kLumpPage) * kLumpPage;
        const size_t pages = bsp.lightmaps.size() / (texels * 3);
        for (size_t p = 0; p < pages; ++p) {
            std::vector<uint8_t> rgb(bsp.lightmaps.begin() + std::ptrdiff_t(p * texels * 3),
                                     bsp.lightmaps.begin() + std::ptrdiff_t((p + 1) * texels * 3));
            std::filesystem::path f = dir / format("lm_%04zu.png", p);
            writeFileAtomic(f, encodePngRgb(kLumpPage, kLumpPage, rgb));
            written.push_back(f);
        }
        return written;
    }
    const float gain = std::exp2(exposure);
    for (int p : pagesInUse(bsp)) {
        std::filesystem::path file = dir / format("lm_%04d.exr", p);
        requireFile(file);
        int w = 0, h = 0;
        std::vector<HdrLayer> layers = readExr(file.string(), w, h);
        auto main = std::find_if(layers.begin(), layers.end(), [](const HdrLayer& x) { return x.name.empty(); });
        if (main == layers.end()) throw std::runtime_error(file.string() + ": no R, G, B channels");
        std::vector<uint8_t> rgb(size_t(w) * size_t(h) * 3);
        for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = toByte(toneMapFilmic(main->rgb[i] * gain));
        std::filesystem::path f = dir / format("lm_%04d_hdr.png", p);
        writeFileAtomic(f, encodePngRgb(w, h, rgb));
        written.push_back(f);
        // The basis layers in false colour: each basis direction's luminance in one channel.
        const HdrLayer* basis[3] = {nullptr, nullptr, nullptr};
        for (const HdrLayer& layer : layers)
            for (int b = 0; b < 3; ++b)
                if (layer.name == format("rnm%d", b)) basis[b] = &layer;
        if (basis[0] && basis[1] && basis[2]) {
            for (size_t t = 0; t < size_t(w) * size_t(h); ++t)
                for (int b = 0; b < 3; ++b) {
                    const float* c = &basis[b]->rgb[t * 3];
                    rgb[t * 3 + size_t(b)] = toByte(toneMapFilmic((0.299f * c[0] + 0.587f * c[1] + 0.114f * c[2]) * gain));
                }
            std::filesystem::path fr = dir / format("lm_%04d_rnm.png", p);
            writeFileAtomic(fr, encodePngRgb(w, h, rgb));
            written.push_back(fr);
            // And each basis page on its own, tone mapped as the flat one.
            for (int b = 0; b < 3; ++b) {
                for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = toByte(toneMapFilmic(basis[b]->rgb[i] * gain));
                std::filesystem::path fb = dir / format("lm_%04d_rnm%d.png", p, b);
                writeFileAtomic(fb, encodePngRgb(w, h, rgb));
                written.push_back(fb);
            }
        }
    }
    return written;
}

}  // namespace q3
