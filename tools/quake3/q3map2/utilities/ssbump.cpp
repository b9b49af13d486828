#include "ssbump.h"
#include "common/memory_limit.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "common/safe_file.h"
#include "common/strings.h"
#include "image/tga_write.h"
#include "rnm_basis.h"

namespace q3 {

namespace {

// Stratified directions over the upper hemisphere (uniform in solid angle:
// the cosine weighting is the n . w term), the same every run.
std::vector<glm::vec3> hemisphere(int count) {
    std::vector<glm::vec3> out;
    int rings = std::max(1, int(std::lround(std::sqrt(float(count) / 2))));
    for (int r = 0; r < rings; ++r) {
        float z0 = 1 - float(r) / float(rings), z1 = 1 - float(r + 1) / float(rings);
        float z = (z0 + z1) / 2;  // equal bands of z are equal solid angle
        int around = std::max(3, int(std::lround(float(count) / float(rings))));
        for (int a = 0; a < around; ++a) {
            float phi = 6.2831853f * (float(a) + 0.5f * float(r % 2)) / float(around);
            float s = std::sqrt(std::max(0.0f, 1 - z * z));
            out.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
        }
    }
    return out;
}

}  // namespace

std::vector<uint8_t> makeSsbump(const Image& img, const SsbumpOptions& opt, ThreadPool& pool) {
    const int w = img.width, h = img.height;
    std::vector<float> height(size_t(w) * size_t(h));
    for (size_t i = 0; i < height.size(); ++i) {
        const uint8_t* p = &img.rgba[i * 4];
        height[i] = (0.299f * float(p[0]) + 0.587f * float(p[1]) + 0.114f * float(p[2])) / 255.0f * opt.height;
    }
    auto at = [&](int x, int y) {
        x = ((x % w) + w) % w;
        y = ((y % h) + h) % h;
        return height[size_t(y) * size_t(w) + size_t(x)];
    };
    auto bilinear = [&](float fx, float fy) {
        int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        float tx = fx - float(x0), ty = fy - float(y0);
        return (at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx) * (1 - ty) +
               (at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx) * ty;
    };
    const std::vector<glm::vec3> dirs = hemisphere(opt.directions);
    const RnmBasis& b = rnmTangentBasis();
    // The open, flat texel's sums: the normalisation.
    float flat[3] = {0, 0, 0};
    for (const glm::vec3& d : dirs)
        for (int i = 0; i < 3; ++i) flat[i] += d.z * std::max(0.0f, glm::dot(b[size_t(i)], d));
    // How far a ray climbs before nothing can block it: the whole height
    // range, and never more than the image's size.
    const float reach = std::min(float(std::max(w, h)), std::max(4.0f, opt.height * 8));
    std::vector<uint8_t> out(size_t(w) * size_t(h) * 3);
    pool.parallelFor(size_t(h), 1, [&](size_t y0, size_t y1, unsigned) {
        for (size_t yy = y0; yy < y1; ++yy)
            for (int x = 0; x < w; ++x) {
                const int y = int(yy);
                // The height field's normal from central differences; image
                // y (t) grows downward, along tangent +y.
                float dx = (at(x + 1, y) - at(x - 1, y)) * 0.5f, dy = (at(x, y + 1) - at(x, y - 1)) * 0.5f;
                glm::vec3 n = glm::normalize(glm::vec3(-dx, -dy, 1));
                const float h0 = at(x, y) + 0.01f;
                float sum[3] = {0, 0, 0};
                for (const glm::vec3& d : dirs) {
                    float cosine = glm::dot(n, d);
                    if (cosine <= 0) continue;
                    // March along the direction until it clears the field.
                    const float horizontal = std::sqrt(d.x * d.x + d.y * d.y);
                    bool visible = true;
                    if (horizontal > 1e-4f) {
                        const float rise = d.z / horizontal;  // height gained per texel
                        for (float t = 0.75f; t <= reach; t += 0.75f) {
                            float hz = h0 + rise * t;
                            if (hz > opt.height) break;
                            if (bilinear(float(x) + d.x / horizontal * t, float(y) + d.y / horizontal * t) > hz) {
                                visible = false;
                                break;
                            }
                        }
                    }
                    if (!visible) continue;
                    for (int i = 0; i < 3; ++i) sum[i] += cosine * std::max(0.0f, glm::dot(b[size_t(i)], d));
                }
                uint8_t* o = &out[(size_t(y) * size_t(w) + size_t(x)) * 3];
                for (int i = 0; i < 3; ++i)
                    o[i] = uint8_t(std::lround(std::clamp(sum[i] / flat[i], 0.0f, 1.0f) * 255.0f));
            }
    });
    return out;
}

std::string ssbumpHelp() {
    return "q3map2 -ssbump [options] <height.tga|png|jpg> <out.tga>: a self-shadowed bump map from a height map\n"
           "  -height H       height of white in texels (default 8; black is 0)\n"
           "  -directions N   sky directions per texel (default 128)\n"
           "Channel i is the light basis direction i of -rnm receives there, 255 on flat open ground;\n"
           "name the result with q3map_ssbumpImage in the surface's shader (docs/rnm.md).\n";
}

int ssbumpMain(const CommandLine& cl, Log& log) {
    SsbumpOptions opt;
    std::vector<std::string> files;
    const auto& a = cl.stageArgs;
    for (size_t i = 0; i < a.size(); ++i) {
        std::string w = toLower(a[i]);
        if ((w == "-height" || w == "-directions") && i + 1 < a.size()) {
            auto v = parseNumber(a[i + 1]);
            if (!v || *v <= 0 || (w == "-directions" && *v > 4096)) {
                log.error(format("%s \"%s\": a positive number", a[i].c_str(), a[i + 1].c_str()));
                return 2;
            }
            if (w == "-height") opt.height = float(*v);
            else opt.directions = int(*v);
            ++i;
        } else if (!w.empty() && w[0] == '-') {
            log.error(format("unknown -ssbump option \"%s\" (q3map2 -help ssbump)", a[i].c_str()));
            return 2;
        } else {
            files.push_back(a[i]);
        }
    }
    for (const std::string& f : cl.files) files.push_back(f);
    if (files.size() != 2) {
        log.error("-ssbump needs the height map and the output: q3map2 -ssbump [options] height.tga out.tga");
        return 2;
    }
    std::error_code ec;
    if (!std::filesystem::exists(files[0], ec)) {
        log.error(files[0] + ": no such file");
        return 1;
    }
    std::ifstream in(files[0], std::ios::binary);
    if (!in) {
        log.error(files[0] + ": cannot be read (permissions?)");
        return 1;
    }
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto img = decodeImage(bytes, files[0]);
    if (!img || img->width < 1 || img->height < 1) {
        log.error(files[0] + ": not an image this tool reads (TGA, PNG, JPEG)");
        return 1;
    }
    try {
        checkWritable(files[1]);
        ThreadPool pool(unsigned(std::max(0, cl.common.threads)));
        std::vector<uint8_t> rgb = makeSsbump(*img, opt, pool);
        writeFileAtomic(files[1], encodeTga24(rgb, img->width, img->height));
        log.info(format("ssbump: %s (%dx%d, height %g texels, %d directions) -> %s", files[0].c_str(), img->width,
                        img->height, opt.height, opt.directions, files[1].c_str()));
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
    return 0;
}

}  // namespace q3
