#include "hdr/hdr_files.h"

#include <cstdlib>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <cstring>
#include <stdexcept>

namespace q3 {

namespace {

class MemoryStream final : public Imf::OStream {
public:
    MemoryStream() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        if (pos_ + size_t(n) > data.size()) data.resize(pos_ + size_t(n));
        std::memcpy(data.data() + pos_, c, size_t(n));
        pos_ += size_t(n);
    }
    uint64_t tellp() override { return pos_; }
    void seekp(uint64_t pos) override { pos_ = size_t(pos); }
    std::vector<uint8_t> data;

private:
    size_t pos_ = 0;
};

std::string channel(const HdrLayer& l, const char* c) { return l.name.empty() ? std::string(c) : l.name + "." + c; }

void put32(std::vector<uint8_t>& o, uint32_t v) {
    for (int i = 0; i < 4; ++i) o.push_back(uint8_t(v >> (8 * i)));
}
uint32_t get32(const std::vector<uint8_t>& b, size_t at) {
    if (at + 4 > b.size()) throw std::runtime_error("truncated sidecar");
    return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
}

}  // namespace

std::vector<uint8_t> encodeExr(int width, int height, const std::vector<HdrLayer>& layers) {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    std::vector<std::vector<half>> planes;
    for (const HdrLayer& l : layers)
        for (const char* c : {"R", "G", "B"}) header.channels().insert(channel(l, c), Imf::Channel(Imf::HALF));
    Imf::FrameBuffer fb;
    planes.reserve(layers.size() * 3);
    for (const HdrLayer& l : layers)
        for (int c = 0; c < 3; ++c) {
            std::vector<half> p(size_t(width) * size_t(height));
            for (size_t i = 0; i < p.size(); ++i) p[i] = half(l.rgb[i * 3 + size_t(c)]);
            planes.push_back(std::move(p));
            static const char* names[3] = {"R", "G", "B"};
            fb.insert(channel(l, names[c]), Imf::Slice(Imf::HALF, reinterpret_cast<char*>(planes.back().data()),
                                                      sizeof(half), sizeof(half) * size_t(width)));
        }
    MemoryStream out;
    {
        Imf::OutputFile file(out, header);
        file.setFrameBuffer(fb);
        file.writePixels(height);
    }
    return std::move(out.data);
}

std::vector<HdrLayer> readExr(const std::string& path, int& width, int& height) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    // Pages this tool writes: at most 8192 a side, a few layers. A header
    // claiming more is refused before anything is allocated for it.
    constexpr int64_t kMaxSide = 8192, kMaxOrigin = int64_t(1) << 24, kMaxFloats = int64_t(1) << 28;
    const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, h = int64_t(dw.max.y) - dw.min.y + 1;
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide || std::abs(int64_t(dw.min.x)) > kMaxOrigin ||
        std::abs(int64_t(dw.min.y)) > kMaxOrigin)
        throw std::runtime_error(path + ": an EXR data window of " + std::to_string(w) + " x " + std::to_string(h) +
                                 " is not a lightmap page (1 to 8192 a side)");
    width = int(w);
    height = int(h);
    std::vector<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
        std::string n = it.name();
        if (n.size() >= 1 && n.back() == 'R') names.push_back(n == "R" || n.size() < 2 ? "" : n.substr(0, n.size() - 2));
    }
    if (int64_t(names.size()) * 3 * w * h > kMaxFloats)
        throw std::runtime_error(path + ": " + std::to_string(names.size()) + " layers of " + std::to_string(w) + " x " +
                                 std::to_string(h) + " are more than this reader holds (2^28 floats)");
    std::vector<HdrLayer> out;
    std::vector<std::vector<float>> planes;
    Imf::FrameBuffer fb;
    for (const std::string& n : names) {
        HdrLayer l;
        l.name = n;
        out.push_back(l);
    }
    planes.resize(out.size() * 3, std::vector<float>(size_t(width) * size_t(height)));
    for (size_t k = 0; k < out.size(); ++k)
        for (int c = 0; c < 3; ++c) {
            static const char* cn[3] = {"R", "G", "B"};
            fb.insert(channel(out[k], cn[c]), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[k * 3 + size_t(c)].data() - (dw.min.x + dw.min.y * width)),
                                                        sizeof(float), sizeof(float) * size_t(width)));
        }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    for (size_t k = 0; k < out.size(); ++k) {
        out[k].rgb.resize(size_t(width) * size_t(height) * 3);
        for (size_t i = 0; i < size_t(width) * size_t(height); ++i)
            for (int c = 0; c < 3; ++c) out[k].rgb[i * 3 + size_t(c)] = planes[k * 3 + size_t(c)][i];
    }
    return out;
}

std::vector<uint8_t> encodeRgbeSet(const RgbeSet& set) {
    std::vector<uint8_t> o = {'Q', '3', 'L', 'R', 'G', 'B', 'E', 0};
    put32(o, 1);
    put32(o, uint32_t(set.pageSize));
    put32(o, uint32_t(set.pages.size()));
    put32(o, uint32_t(set.layers.size()));
    for (const std::string& l : set.layers) {
        char name[16] = {};
        std::strncpy(name, l.c_str(), 15);
        o.insert(o.end(), name, name + 16);
    }
    for (const auto& p : set.pages) o.insert(o.end(), p.begin(), p.end());
    return o;
}

RgbeSet decodeRgbeSet(const std::vector<uint8_t>& b) {
    if (b.size() < 24 || std::memcmp(b.data(), "Q3LRGBE", 8) != 0) throw std::runtime_error("not a Q3LRGBE file");
    if (get32(b, 8) != 1) throw std::runtime_error("unsupported Q3LRGBE version");
    RgbeSet s;
    s.pageSize = int(get32(b, 12));
    uint32_t pages = get32(b, 16), layers = get32(b, 20);
    if (s.pageSize <= 0 || s.pageSize > 8192 || layers < 1 || layers > 64) throw std::runtime_error("bad Q3LRGBE header");
    size_t at = 24;
    for (uint32_t i = 0; i < layers; ++i) {
        if (at + 16 > b.size()) throw std::runtime_error("truncated Q3LRGBE header");
        s.layers.emplace_back(reinterpret_cast<const char*>(&b[at]), strnlen(reinterpret_cast<const char*>(&b[at]), 16));
        at += 16;
    }
    size_t pageBytes = size_t(layers) * size_t(s.pageSize) * size_t(s.pageSize) * 4;
    if (pages > (b.size() - at) / pageBytes || b.size() != at + pageBytes * pages)
        throw std::runtime_error("Q3LRGBE size does not match its header");
    for (uint32_t p = 0; p < pages; ++p) {
        s.pages.emplace_back(b.begin() + long(at), b.begin() + long(at + pageBytes));
        at += pageBytes;
    }
    return s;
}

std::vector<uint8_t> encodeIoq3Hdr(const std::vector<float>& rgb, int size) {
    const size_t total = size_t(size) * size_t(size) * 12;
    std::vector<uint8_t> o = {'\n', '\n', '\n'};
    o.resize(total);
    std::memcpy(o.data() + 3, rgb.data(), total - 3);  // the last texel's final 3 bytes do not fit
    return o;
}

std::vector<uint8_t> encodeFloatSidecar(const char kind[4], uint32_t components, const std::vector<float>& values) {
    std::vector<uint8_t> o = {'Q', '3', 'L', 'F'};
    put32(o, 1);
    o.insert(o.end(), kind, kind + 4);
    put32(o, uint32_t(values.size() / std::max<uint32_t>(1, components)));
    put32(o, components);
    size_t at = o.size();
    o.resize(at + values.size() * 4);
    std::memcpy(o.data() + at, values.data(), values.size() * 4);
    return o;
}

std::vector<float> decodeFloatSidecar(const std::vector<uint8_t>& b, std::string& kind, uint32_t& components) {
    if (b.size() < 20 || std::memcmp(b.data(), "Q3LF", 4) != 0) throw std::runtime_error("not a Q3LF file");
    if (get32(b, 4) != 1) throw std::runtime_error("unsupported Q3LF version");
    kind.assign(reinterpret_cast<const char*>(&b[8]), 4);
    uint32_t count = get32(b, 12);
    components = get32(b, 16);
    const size_t n = size_t(count) * components;  // both 32-bit: no overflow in 64
    if (n > (b.size() - 20) / 4 || b.size() != 20 + n * 4)
        throw std::runtime_error("Q3LF size does not match its header");
    std::vector<float> v(n);
    if (n > 0) std::memcpy(v.data(), b.data() + 20, n * 4);
    return v;
}

}  // namespace q3
