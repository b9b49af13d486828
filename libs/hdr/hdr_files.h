// HDR sidecar files written next to a relit BSP (maps/<map>/), and readers
// for them. Layouts are documented in docs/formats.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace q3 {

// One lightmap page for OpenEXR: named layers of RGB floats, top row first.
struct HdrLayer {
    std::string name;        // "" for the main R,G,B channels; else "deluxe", "rnm0", ...
    std::vector<float> rgb;  // width * height * 3
};

// Half-float OpenEXR, ZIP compressed, into memory.
std::vector<uint8_t> encodeExr(int width, int height, const std::vector<HdrLayer>& layers);
// Reads every RGB layer of an EXR file (half or float channels).
std::vector<HdrLayer> readExr(const std::string& path, int& width, int& height);

// The RGBE32 sidecar: "Q3LRGBE" magic, version, page size, pages, layer names,
// then per page per layer pageSize^2 texels of 4 bytes.
struct RgbeSet {
    int pageSize = 128;
    std::vector<std::string> layers;
    std::vector<std::vector<uint8_t>> pages;  // per page: layers.size() * pageSize^2 * 4 bytes
};
std::vector<uint8_t> encodeRgbeSet(const RgbeSet& set);
RgbeSet decodeRgbeSet(const std::vector<uint8_t>& bytes);

// ioquake3's opengl2 HDR lightmap: raw float32 RGB on the 0..255 scale after a
// three-byte header, the whole file exactly 128*128*12 bytes (see formats.md).
std::vector<uint8_t> encodeIoq3Hdr(const std::vector<float>& rgb, int size);

// Float arrays (vertex light, grid): "Q3LF" magic, version, kind, count,
// components, then float32 values.
std::vector<uint8_t> encodeFloatSidecar(const char kind[4], uint32_t components, const std::vector<float>& values);
std::vector<float> decodeFloatSidecar(const std::vector<uint8_t>& bytes, std::string& kind, uint32_t& components);

}  // namespace q3
