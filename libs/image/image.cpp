#include "image/image.h"

#include "image/srgb.h"

#include <stb/stb_image.h>

#include <cmath>
#include <cstring>

#include "common/strings.h"

namespace q3 {

const uint8_t* Image::texelAt(float s, float t) const {
    if (width <= 0 || height <= 0) return nullptr;
    float fs = s - std::floor(s), ft = t - std::floor(t);
    int x = std::min(width - 1, int(fs * float(width)));
    int y = std::min(height - 1, int(ft * float(height)));
    return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
}

std::optional<Image> decodeImage(const std::vector<uint8_t>& bytes, const std::string& name) {
    if (bytes.empty() || bytes.size() > size_t(INT32_MAX)) return std::nullopt;
    int w = 0, h = 0, comp = 0;
    // A header's size is checked before the decoder allocates for it.
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp) || w < 1 || h < 1 ||
        w > kMaxImageSide || h > kMaxImageSide)
        return std::nullopt;
    stbi_uc* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp, 4);
    if (!data) return std::nullopt;
    Image img;
    img.width = w;
    img.height = h;
    img.path = name;
    img.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    double sum[4] = {0, 0, 0, 0}, linear[3] = {0, 0, 0};
    size_t n = size_t(w) * size_t(h);
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 4; ++c) sum[c] += img.rgba[i * 4 + size_t(c)];
        for (int c = 0; c < 3; ++c) linear[c] += srgbToLinear(float(img.rgba[i * 4 + size_t(c)]) / 255.0f);
    }
    if (n > 0) {
        for (int c = 0; c < 3; ++c) img.averageColor[size_t(c)] = float(sum[c] / double(n) / 255.0);
        for (int c = 0; c < 3; ++c) img.averageLinearColor[size_t(c)] = float(linear[c] / double(n));
        img.averageAlpha = float(sum[3] / double(n) / 255.0);
    }
    return img;
}

std::optional<std::string> findImagePath(const Vfs& vfs, const std::string& path) {
    std::string p = normalizeGamePath(path);
    if (p.empty()) return std::nullopt;
    if (!extensionOf(p).empty() && vfs.exists(p)) return p;
    std::string base = stripExtension(p);
    for (const char* ext : {".png", ".tga", ".jpg", ".jpeg"}) {
        std::string c = base + ext;
        if (vfs.exists(c)) return c;
    }
    return std::nullopt;
}

std::shared_ptr<const Image> ImageCache::get(const std::string& path) {
    std::string key = normalizeGamePath(path);
    {
        std::lock_guard lock(mutex_);
        auto it = cache_.find(key);
        if (it != cache_.end()) return it->second;
    }
    std::shared_ptr<const Image> result;
    if (auto found = findImagePath(vfs_, key)) {
        if (auto bytes = vfs_.read(*found)) {
            if (auto img = decodeImage(*bytes, *found)) {
                img->origin = vfs_.origin(*found);
                result = std::make_shared<const Image>(std::move(*img));
            }
        }
    }
    std::lock_guard lock(mutex_);
    cache_.emplace(key, result);
    return result;
}

}  // namespace q3
