// Picture regression: every sample map is compiled, lit (-rnm, which writes
// the HDR sidecars too, so the HDR and RNM views can be drawn) and previewed from the camera in its .points file
// by the real q3map2 binary; the picture must match tests/baselines/previews/
// <map>.png to 45 dB PSNR. On a failure the new picture and a difference
// image (|new - baseline| x 8) are left in the build folder. After an
// intended change, re-bless with scripts/bless-previews.sh (it reruns this
// test with Q3L_BLESS_PREVIEWS=1, which writes the baselines instead).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "bsp/bsp_file.h"
#include "common/strings.h"
#include "image/image.h"
#include "preview_lighting.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

constexpr double kMinPsnr = 45.0;  // identical on one machine; 40 dB lets a 10% change through

fs::path baselineDir() { return fs::path(Q3L_SOURCE_DIR) / "tests" / "baselines" / "previews"; }
fs::path outputDir() { return fs::path(PREVIEW_OUTPUT_DIR); }

Image loadPng(const fs::path& p) {
    auto img = decodeImage(q3test::readFile(p), p.string());
    if (!img) throw std::runtime_error(p.string() + ": not a picture");
    return *img;
}

// PSNR over the RGB channels; +inf for identical pictures.
double psnr(const Image& a, const Image& b) {
    double se = 0;
    size_t n = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        double d = double(a.rgba[i]) - double(b.rgba[i]);
        se += d * d;
        ++n;
    }
    double mse = se / double(n);
    return mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
}

void writeDiff(const Image& a, const Image& b, const fs::path& out) {
    std::vector<uint8_t> rgb(size_t(a.width) * size_t(a.height) * 3);
    for (size_t p = 0; p < size_t(a.width) * size_t(a.height); ++p)
        for (size_t c = 0; c < 3; ++c)
            rgb[p * 3 + c] = uint8_t(std::min(255, 8 * std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]))));
    q3test::writeFile(out, encodePngRgb(a.width, a.height, rgb));
}

class PreviewPictures : public ::testing::TestWithParam<std::string> {
protected:
    static void SetUpTestSuite() {
        dir_ = new q3test::TempDir();
        mapsDir_ = new fs::path(q3test::makeSampleGame(dir_->path()));
    }
    static void TearDownTestSuite() {
        delete mapsDir_;
        delete dir_;
    }
    static q3test::TempDir* dir_;
    static fs::path* mapsDir_;
};
q3test::TempDir* PreviewPictures::dir_ = nullptr;
fs::path* PreviewPictures::mapsDir_ = nullptr;

}  // namespace

TEST_P(PreviewPictures, MatchTheBaseline) {
    const std::string name = GetParam();
    auto view = q3test::readPreviewView(q3test::sampleMapsDir() / (name + ".points"));
    ASSERT_TRUE(view.has_value()) << name << ".points has no camera line";
    const fs::path map = *mapsDir_ / (name + ".map"), bsp = *mapsDir_ / (name + ".bsp");
    // A map with OpenArena's models finds them through its common options.
    const std::vector<std::string> game = q3test::sampleMapGameArgs(name, dir_->path());
    if (!game.empty() && q3test::openArenaBasePath().empty()) GTEST_SKIP() << name << " needs the OpenArena packages";
    auto withGame = [&](std::vector<std::string> args) {
        args.insert(args.begin() + 1, game.begin(), game.end());
        return args;
    };
    auto r = q3test::runCommand(withGame({Q3MAP2_BINARY, "-bsp", map.string()}));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = q3test::runCommand(withGame({Q3MAP2_BINARY, "-threads", "2", "-light", "-rnm", bsp.string()}));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fs::path shot = *mapsDir_ / (name + ".png");
    std::vector<std::string> cmd = withGame({Q3MAP2_BINARY, "-threads", "2", "-preview", "-camera"});
    for (float v : view->camera) cmd.push_back(std::to_string(v));
    cmd.insert(cmd.end(), view->options.begin(), view->options.end());
    cmd.insert(cmd.end(), {bsp.string(), shot.string()});
    r = q3test::runCommand(cmd);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_NE(r.output.find("preview: " + name + ".bsp"), std::string::npos) << r.output;

    const fs::path baseline = baselineDir() / (name + ".png");
    const char* bless = std::getenv("Q3L_BLESS_PREVIEWS");
    if (bless && *bless && std::string(bless) != "0") {
        fs::create_directories(baselineDir());
        fs::copy_file(shot, baseline, fs::copy_options::overwrite_existing);
        std::printf("blessed %s\n", baseline.string().c_str());
        return;
    }
    ASSERT_TRUE(fs::exists(baseline)) << baseline << " is missing (scripts/bless-previews.sh writes it)";
    Image got = loadPng(shot), want = loadPng(baseline);
    ASSERT_EQ(got.width, want.width);
    ASSERT_EQ(got.height, want.height);
    const double db = psnr(got, want);
    if (db < kMinPsnr) {
        fs::create_directories(outputDir());
        fs::copy_file(shot, outputDir() / (name + ".png"), fs::copy_options::overwrite_existing);
        writeDiff(got, want, outputDir() / (name + "_diff.png"));
    }
    EXPECT_GE(db, kMinPsnr) << name << ": " << db << " dB against " << baseline << "; the new picture and "
                            << (name + "_diff.png") << " are in " << outputDir();
    // Not a black (or blank) frame: the picture shows something lit.
    double sum = 0;
    for (size_t i = 0; i < got.rgba.size(); i += 4) sum += got.rgba[i] + got.rgba[i + 1] + got.rgba[i + 2];
    double mean = sum / double(got.rgba.size() / 4 * 3);
    EXPECT_GT(mean, 5.0) << name;
    EXPECT_LT(mean, 250.0) << name;
}

INSTANTIATE_TEST_SUITE_P(Maps, PreviewPictures, ::testing::ValuesIn(q3test::sampleMapNames()),
                         [](const auto& p) { return p.param; });

// cornell_box lights nothing past the byte range: its HDR view (whose tone
// curve is the identity below 0.6) shows what the LDR view shows, and its
// light pages are the lump's pages.
TEST(PreviewViews, HdrAndLdrAgreeWhereNothingSaturatesAndLightPagesAreTheLump) {
    q3test::TempDir dir;
    const fs::path maps = q3test::makeSampleGame(dir.path());
    const fs::path bsp = maps / "cornell_box.bsp";
    ASSERT_EQ(q3test::runCommand({Q3MAP2_BINARY, "-bsp", (maps / "cornell_box.map").string()}).exitCode, 0);
    ASSERT_EQ(q3test::runCommand({Q3MAP2_BINARY, "-light", "-hdr", bsp.string()}).exitCode, 0);
    const std::vector<std::string> cam = {"-camera", "-124", "0", "128", "0", "0"};
    auto preview = [&](std::vector<std::string> extra, const fs::path& out) {
        std::vector<std::string> cmd = {Q3MAP2_BINARY, "-preview"};
        cmd.insert(cmd.end(), cam.begin(), cam.end());
        cmd.insert(cmd.end(), extra.begin(), extra.end());
        cmd.insert(cmd.end(), {bsp.string(), out.string()});
        return q3test::runCommand(cmd);
    };
    auto r = preview({}, maps / "ldr.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = preview({"-source", "hdr", "-lightpages"}, maps / "hdr.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Image ldr = loadPng(maps / "ldr.png"), hdr = loadPng(maps / "hdr.png");
    double sum = 0, worst = 0, level = 0;
    for (size_t i = 0; i < ldr.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        double d = std::fabs(double(ldr.rgba[i]) - double(hdr.rgba[i]));
        sum += d;
        worst = std::max(worst, d);
        level += ldr.rgba[i];
    }
    const double n = double(ldr.rgba.size() / 4 * 3);
    EXPECT_GT(level / n, 10.0);  // something lit to compare
    // The LDR bytes are the HDR values rounded down, then shifted: up to two levels apart.
    EXPECT_LT(sum / n, 1.5);
    EXPECT_LE(worst, 6.0);

    // An exposure stop down halves the picture (below the knee).
    r = preview({"-source", "hdr", "-exposure", "-1"}, maps / "hdr-1.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Image half = loadPng(maps / "hdr-1.png");
    double a = 0, b = 0;
    for (size_t i = 0; i < hdr.rgba.size(); ++i)
        if (i % 4 != 3 && hdr.rgba[i] < 150) {
            a += hdr.rgba[i];
            b += half.rgba[i];
        }
    EXPECT_NEAR(b / a, 0.5, 0.01);

    // -lightpages (with -source hdr) wrote the tone-mapped page; without a
    // picture, the lump's pages byte for byte.
    EXPECT_TRUE(fs::exists(maps / "cornell_box" / "lm_0000_hdr.png"));
    r = q3test::runCommand({Q3MAP2_BINARY, "-preview", "-lightpages", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Bsp lit = readBspFile(bsp);
    ASSERT_GE(lit.lightmapPageCount(), 1u);
    for (size_t p = 0; p < lit.lightmapPageCount(); ++p) {
        Image page = loadPng(maps / "cornell_box" / format("lm_%04zu.png", p));
        ASSERT_EQ(page.width, 128);
        for (size_t t = 0; t < 128 * 128; ++t)
            for (size_t c = 0; c < 3; ++c)
                ASSERT_EQ(page.rgba[t * 4 + c], lit.lightmaps[p * kLightmapPageBytes + t * 3 + c]) << p << " " << t;
    }

    // Without the sidecars the HDR view names the file it needs.
    fs::remove(maps / "cornell_box" / "vertexlight.q3lf");
    r = preview({"-source", "hdr"}, maps / "none.png");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("vertexlight.q3lf: missing"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(maps / "none.png"));
}
