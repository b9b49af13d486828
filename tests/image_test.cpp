// Image decoding, the engine's extension search and average colours.
#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include "image/image.h"
#include "support/test_support.h"

using namespace q3;

namespace {

std::string encode(bool png, int w, int h, const std::vector<uint8_t>& rgba) {
    std::string out;
    auto sink = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size_t(size));
    };
    if (png) stbi_write_png_to_func(sink, &out, w, h, 4, rgba.data(), w * 4);
    else stbi_write_tga_to_func(sink, &out, w, h, 4, rgba.data());
    return out;
}

}  // namespace

TEST(Image, DecodesTgaAndPngWithAverages) {
    // 2x2: red, green, blue, white; alpha 255, 0, 255, 0.
    std::vector<uint8_t> px = {255, 0, 0, 255, 0, 255, 0, 0, 0, 0, 255, 255, 255, 255, 255, 0};
    for (bool png : {false, true}) {
        std::string bytes = encode(png, 2, 2, px);
        auto img = decodeImage(std::vector<uint8_t>(bytes.begin(), bytes.end()), "x");
        ASSERT_TRUE(img.has_value());
        EXPECT_EQ(img->width, 2);
        EXPECT_EQ(img->rgba, px);
        EXPECT_FLOAT_EQ(img->averageColor[0], 0.5f);
        EXPECT_FLOAT_EQ(img->averageColor[2], 0.5f);
        EXPECT_FLOAT_EQ(img->averageAlpha, 0.5f);
        EXPECT_EQ(img->texelAt(0.75f, 0.25f)[1], 255);   // top right: green
        EXPECT_EQ(img->texelAt(1.25f, -0.25f)[2], 255);  // wraps to bottom left: blue
    }
    EXPECT_FALSE(decodeImage({1, 2, 3, 4}, "junk").has_value());
}

TEST(Image, ExtensionSearchFollowsTheEngine) {
    q3test::TempDir t;
    std::vector<uint8_t> px(4 * 4, 128);
    std::string tga = encode(false, 2, 2, px), png = encode(true, 2, 2, px);
    q3test::writeFile(t / "b/baseq3/textures/a/onlytga.tga", tga);
    q3test::writeFile(t / "b/baseq3/textures/a/both.tga", tga);
    q3test::writeFile(t / "b/baseq3/textures/a/both.png", png);
    q3test::writeFile(t / "b/baseq3/textures/a/real.jpg", tga);  // a jpg name asked for as .tga
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "b"}, {"baseq3"}, {}}, log);
    EXPECT_EQ(findImagePath(vfs, "textures/a/onlytga").value_or(""), "textures/a/onlytga.tga");
    EXPECT_EQ(findImagePath(vfs, "textures/a/both").value_or(""), "textures/a/both.png");
    EXPECT_EQ(findImagePath(vfs, "textures/a/both.tga").value_or(""), "textures/a/both.tga");
    EXPECT_EQ(findImagePath(vfs, "textures/a/real.tga").value_or(""), "textures/a/real.jpg");
    EXPECT_FALSE(findImagePath(vfs, "textures/a/none").has_value());
    ImageCache cache(vfs);
    auto img = cache.get("textures/a/onlytga");
    ASSERT_TRUE(img);
    EXPECT_NEAR(img->averageColor[1], 128.0 / 255.0, 1e-6);
    EXPECT_EQ(cache.get("textures/a/onlytga"), img);
    EXPECT_FALSE(cache.get("textures/a/none"));
}

TEST(ImageCorpus, DecodesOpenArenaTextures) {
    SKIP_WITHOUT_CORPUS();
    CaptureLog log;
    Vfs vfs = Vfs::mount({{q3test::openArenaBasePath()}, {"baseoa"}, {}}, log);
    ImageCache cache(vfs);
    size_t decoded = 0, tried = 0;
    for (const char* dir : {"textures/base_wall", "textures/gothic_block", "textures/sfx"}) {
        for (const char* ext : {".tga", ".jpg", ".png"})
            for (const std::string& p : vfs.list(dir, ext)) {
                ++tried;
                auto img = cache.get(p);
                if (img && img->width > 0) ++decoded;
            }
    }
    EXPECT_GE(tried, 20u);
    EXPECT_EQ(decoded, tried);
}

// A header's size decides before the decoder allocates: a 36-byte TGA the
// fuzzer found claiming a picture of gigabytes is refused at once, and a
// real image at the limit still decodes.
TEST(Image, HeadersClaimingHugeImagesAreRefusedBeforeDecoding) {
    std::vector<uint8_t> huge = q3test::readFile(std::filesystem::path(Q3L_SOURCE_DIR) / "tests" / "fuzz_regressions" /
                                                 "image" / "huge_header_oom");
    ASSERT_FALSE(huge.empty());
    huge.erase(huge.begin());  // the harness's format selector
    EXPECT_FALSE(q3::decodeImage(huge, "textures/fuzz/t.tga").has_value());
    // An uncompressed 24-bit TGA header: 8193 x 1 is over the limit, 8192 x 1 is not.
    auto tga = [](int w) {
        std::vector<uint8_t> b(18 + size_t(w) * 3, 128);
        const uint8_t header[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, uint8_t(w & 255), uint8_t(w >> 8), 1, 0, 24, 0};
        std::copy(std::begin(header), std::end(header), b.begin());
        return b;
    };
    EXPECT_FALSE(q3::decodeImage(tga(q3::kMaxImageSide + 1), "over.tga").has_value());
    const auto ok = q3::decodeImage(tga(q3::kMaxImageSide), "at.tga");
    ASSERT_TRUE(ok.has_value());
    EXPECT_EQ(ok->width, q3::kMaxImageSide);
}
