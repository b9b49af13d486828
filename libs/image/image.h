// Images used by the light stage (TGA, JPEG, PNG through stb_image), found
// through the VFS with the engine's extension rules.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "vfs/vfs.h"

namespace q3 {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;  // row-major, top row first, 4 bytes a pixel
    std::string path;           // game path it was loaded from
    std::string origin;         // VFS origin

    // Average colour in 0..1 (byte / 255, no colour-space change) and alpha.
    std::array<float, 3> averageColor{0, 0, 0};
    // The mean of the texels decoded from sRGB (linear light, 0..1).
    std::array<float, 3> averageLinearColor{0, 0, 0};
    float averageAlpha = 1;

    // Nearest texel for texture coordinates st (wrapping, as the engine's
    // default repeat mode).
    const uint8_t* texelAt(float s, float t) const;
};

// The largest side an image may have (a lightmap page's limit; textures
// are far smaller): a header claiming more is refused before decoding.
inline constexpr int kMaxImageSide = 8192;

// Decodes an image file from memory; nullopt for unknown or broken data and
// for images over kMaxImageSide a side.
std::optional<Image> decodeImage(const std::vector<uint8_t>& bytes, const std::string& name);

// Tries `path` as given, then with the engine's extensions in order
// (.png, .tga, .jpg, .jpeg); returns the first game path that exists.
std::optional<std::string> findImagePath(const Vfs& vfs, const std::string& path);

// Thread-safe cache of decoded images by game path (missing ones cached too).
class ImageCache {
public:
    explicit ImageCache(const Vfs& vfs) : vfs_(vfs) {}
    std::shared_ptr<const Image> get(const std::string& path);

private:
    const Vfs& vfs_;
    std::mutex mutex_;
    std::unordered_map<std::string, std::shared_ptr<const Image>> cache_;
};

}  // namespace q3
