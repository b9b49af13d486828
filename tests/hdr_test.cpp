// HDR output: RGBE32 encoding bounds, EXR and RGBE pages against the float
// store, luxels above the LDR ceiling surviving, the LDR lump unchanged by
// -hdr, the ioquake3 .hdr layout, and all-or-nothing sidecar writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>

#include "bsp/bsp_file.h"
#include "hdr/hdr_files.h"
#include "hdr/rgbe.h"
#include "support/box_map.h"
#include "light_files.h"
#include "support/light_probe.h"
#include "support/test_support.h"
#include "support/write_faults.h"

using namespace q3;
using namespace q3test;

namespace {

const char* kShaders = "textures/test/wall\n{\n{\nmap $lightmap\n}\n}\n";

BoxMap brightRoom() {
    BoxMap m;
    m.mins = {-256, -256, 0};
    m.maxs = {256, 256, 256};
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"20000\"\n}\n";
    return m;
}

struct Errors {
    double max = 0, mean = 0;
    size_t n = 0;
};

}  // namespace

TEST(Rgbe, RoundTripWithinOneOver128OfTheLargestChannel) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> e(-100, 100), f(0, 1);
    for (int i = 0; i < 200000; ++i) {
        float scale = std::exp2(e(rng));
        float v[3] = {f(rng) * scale, f(rng) * scale, f(rng) * scale};
        if (i % 7 == 0) v[1] = 0;
        auto d = decodeRgbe(encodeRgbe(v[0], v[1], v[2]));
        float m = std::max({v[0], v[1], v[2]});
        for (int c = 0; c < 3; ++c) {
            ASSERT_LE(d[size_t(c)], v[c]) << "truncation never rounds up";
            ASSERT_LT(v[c] - d[size_t(c)], m / 128.0f) << v[c] << " " << d[size_t(c)];
        }
        int largest = v[0] >= v[1] && v[0] >= v[2] ? 0 : v[1] >= v[2] ? 1 : 2;
        ASSERT_LT((v[largest] - d[size_t(largest)]) / v[largest], 1.0f / 128.0f);
    }
    auto z = encodeRgbe(0, 0, 0);
    EXPECT_EQ(z, (std::array<uint8_t, 4>{0, 0, 0, 0}));
    EXPECT_EQ(decodeRgbe(z)[0], 0.0f);
    EXPECT_EQ(encodeRgbe(-1, std::nanf(""), INFINITY)[3], 0);  // invalid input encodes as black
    // Below 2^-128 scale the exponent saturates: tiny values stay small and non-negative.
    auto tiny = decodeRgbe(encodeRgbe(1e-38f, 5e-39f, 0));
    EXPECT_GE(tiny[0], 0.0f);
    EXPECT_LT(tiny[0], 2e-38f);
    auto exact = decodeRgbe(encodeRgbe(1.0f, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(exact[0], 1.0f);
    EXPECT_FLOAT_EQ(exact[1], 0.5f);
    EXPECT_FLOAT_EQ(exact[2], 0.25f);
}

TEST(Hdr, BrightLightSurvivesAboveTheLdrCeiling) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    auto bsp = brightRoom().write(t.path(), "bright");
    LitMap lit = lightMap(bsp, "-hdr");
    const StoredLightmaps& st = lit.run.stored;
    ASSERT_FALSE(st.hdrPages.empty());
    // Write and read back the sidecars exactly as the stage writes them.
    LightOptions opt;
    opt.hdr = true;
    auto files = hdrSidecars(lit.run, OutputFileSettings::from(opt));
    std::filesystem::path dir = t / "out";
    std::filesystem::create_directories(dir);
    for (auto& [name, bytes] : files) writeFile(dir / name, bytes);
    int w = 0, h = 0;
    auto layers = readExr((dir / "lm_0000.exr").string(), w, h);
    ASSERT_EQ(w, 128);
    ASSERT_EQ(layers.size(), 1u);
    RgbeSet rgbe = decodeRgbeSet(readFile(dir / "lightmaps.rgbe"));
    ASSERT_EQ(rgbe.pages.size(), st.hdrPages.size());
    size_t above = 0;
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
        float m = std::max({st.hdrPages[0][i * 3], st.hdrPages[0][i * 3 + 1], st.hdrPages[0][i * 3 + 2]});
        if (m > 1.0f) {
            ++above;
            EXPECT_GE(lit.run.stored.pages[0][i * 3], 254);  // the LDR byte clamps (255, or 254 after truncation)
        }
        for (int c = 0; c < 3; ++c) {
            float v = st.hdrPages[0][i * 3 + size_t(c)];
            EXPECT_NEAR(layers[0].rgb[i * 3 + size_t(c)], v, v * 1.0f / 1024.0f + 1e-7f);
            std::array<uint8_t, 4> px;
            std::memcpy(px.data(), &rgbe.pages[0][i * 4], 4);
            EXPECT_NEAR(decodeRgbe(px)[size_t(c)], v, m / 128.0f + 1e-9f);
        }
    }
    EXPECT_GT(above, 100u);
    // The ratio between a bright and a dim luxel is the float store's.
    auto bright = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto dim = probeLuxel(lit.run, lit.run.bsp, {240, 240, 0}, {0, 0, 1});
    ASSERT_TRUE(bright && dim);
    EXPECT_GT(bright->value.x, 255.0f * 4);
    EXPECT_GT(bright->value.x / dim->value.x, 4.0f);
}

TEST(Hdr, LdrLumpIsTheSameWithAndWithoutHdr) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    auto bsp = brightRoom().write(t.path(), "same");
    LitMap a = lightMap(bsp, "-super 2");
    LitMap b = lightMap(bsp, "-super 2 -hdr");
    EXPECT_TRUE(serializeBsp(a.run.bsp) == serializeBsp(b.run.bsp));
    EXPECT_TRUE(a.run.stored.hdrPages.empty());
    EXPECT_FALSE(b.run.stored.hdrPages.empty());
}

TEST(Hdr, Ioq3HdrFileLayoutAndFloatSidecars) {
    std::vector<float> rgb(128 * 128 * 3);
    for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = float(i % 1000) * 0.5f;
    std::vector<uint8_t> f = encodeIoq3Hdr(rgb, 128);
    ASSERT_EQ(f.size(), 196608u);  // ioquake3 checks the whole file size
    EXPECT_EQ(f[0], '\n');
    EXPECT_EQ(f[1], '\n');
    EXPECT_EQ(f[2], '\n');
    float v;
    std::memcpy(&v, &f[3 + 12 * 100 + 4], 4);
    EXPECT_FLOAT_EQ(v, rgb[100 * 3 + 1]);

    std::vector<float> vals = {1, 2, 3, 4, 5, 6};
    std::string kind;
    uint32_t comps = 0;
    auto round = decodeFloatSidecar(encodeFloatSidecar("VERT", 3, vals), kind, comps);
    EXPECT_EQ(kind, "VERT");
    EXPECT_EQ(comps, 3u);
    EXPECT_EQ(round, vals);
    auto bytes = encodeFloatSidecar("GRID", 3, vals);
    bytes.pop_back();
    EXPECT_THROW(decodeFloatSidecar(bytes, kind, comps), std::runtime_error);
}

TEST(Hdr, FailedWriteLeavesThePreviousSetIntact) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const std::filesystem::path bsp = brightRoom().write(t.path(), "atomic"), maps = bsp.parent_path();
    const std::filesystem::path dir = maps / "atomic";
    auto light = [&](const std::string& scale, const std::map<std::string, std::string>& env) {
        return runCommand({q3map2Binary().string(), "-light", "-hdr", "-scale", scale, bsp.string()}, env);
    };
    RunResult first = light("1", {});
    ASSERT_EQ(first.exitCode, 0) << first.output;
    // The set as it stands: every file the run wrote, and the bytes they hold.
    std::map<std::filesystem::path, std::vector<uint8_t>> before;
    for (const auto& e : std::filesystem::recursive_directory_iterator(maps))
        if (e.is_regular_file()) before[e.path()] = readFile(e.path());
    ASSERT_TRUE(before.count(dir / "lm_0000.exr"));
    ASSERT_TRUE(before.count(dir / "lightmaps.rgbe"));
    size_t total = 0;
    for (const auto& [path, bytes] : before) total += bytes.size();
    const size_t bspBytes = before[bsp].size();
    // Relight darker on a disk that fills up: within the first sidecar,
    // and half way through the BSP, which is written last, after every
    // sidecar.
    for (size_t limit : {size_t(20000), total - bspBytes / 2}) {
        RunResult r = light("0.25", writeFaultEnvironment({maps, (long long)limit}));
        EXPECT_NE(r.exitCode, 0) << "disk full after " << limit << " bytes:\n" << r.output;
        EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
        if (limit != 20000) {
            EXPECT_NE(r.output.find("atomic.bsp: write failed"), std::string::npos) << r.output;
        }
        for (const auto& [path, bytes] : before) EXPECT_EQ(readFile(path), bytes) << path << " changed";
        for (const auto& e : std::filesystem::recursive_directory_iterator(maps))
            EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    }
    // On a sound disk the same relight does change them.
    RunResult ok = light("0.25", {});
    ASSERT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_NE(readFile(bsp), before[bsp]);
    EXPECT_NE(readFile(dir / "lm_0000.exr"), before[dir / "lm_0000.exr"]);
}

TEST(HdrCorpus, PrecisionOnARealMap) {
    SKIP_WITHOUT_CORPUS();
    TempDir t;
    auto bsp = extractCorpusMap("oa_ctf2", t.path());
    LitMap lit = lightMap(bsp, "-fast -patchshadows -hdr", 2, openArenaBasePath());
    const StoredLightmaps& st = lit.run.stored;
    Errors half, rgbe;
    for (size_t p = 0; p < st.hdrPages.size(); ++p) {
        std::vector<uint8_t> exr = encodeExr(st.pageSize, st.pageSize, {{"", st.hdrPages[p]}});
        auto path = t / "p.exr";
        writeFile(path, exr);
        int w, h;
        auto layers = readExr(path.string(), w, h);
        for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
            const float* v = &st.hdrPages[p][i * 3];
            float m = std::max({v[0], v[1], v[2]});
            if (m < 2.0f / 255.0f) continue;  // lit texels only
            auto d = decodeRgbe(encodeRgbe(v[0], v[1], v[2]));
            for (int c = 0; c < 3; ++c) {
                if (v[c] < 1e-3f) continue;
                double eh = std::fabs(layers[0].rgb[i * 3 + size_t(c)] - v[c]) / v[c];
                double er = std::fabs(d[size_t(c)] - v[c]) / v[c];
                half.max = std::max(half.max, eh);
                half.mean += eh;
                rgbe.max = std::max(rgbe.max, er);
                rgbe.mean += er;
                ++half.n;
            }
        }
    }
    half.mean /= double(half.n);
    rgbe.mean /= double(half.n);
    std::printf("oa_ctf2: %zu lit channels; half float relative error max %.2e mean %.2e; RGBE32 max %.2e mean %.2e\n",
                half.n, half.max, half.mean, rgbe.max, rgbe.mean);
    EXPECT_GT(half.n, 10000u);
    EXPECT_LT(half.max, 1.0 / 1024);
    EXPECT_LT(half.mean, 2.5e-4);
    EXPECT_LT(rgbe.mean, 1.0 / 64);
}

// An EXR header whose data window is not a lightmap page (the fuzzer's
// file claims one of gigapixels) is refused with the file named, before
// any pixel memory is allocated.
TEST(HdrFiles, ExrWithAnAbsurdDataWindowIsRefused) {
    std::vector<uint8_t> bad = q3test::readFile(std::filesystem::path(Q3L_SOURCE_DIR) / "tests" / "fuzz_regressions" /
                                                "hdr" / "exr_huge_window_oom");
    ASSERT_FALSE(bad.empty());
    bad.erase(bad.begin());  // the harness's selector
    q3test::TempDir dir;
    const std::string path = (dir.path() / "lm_0000.exr").string();
    q3test::writeFile(path, bad);
    int w = 0, h = 0;
    try {
        q3::readExr(path, w, h);
        ADD_FAILURE() << "read";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("lm_0000.exr"), std::string::npos) << e.what();
    }
    // A real page still reads.
    q3::HdrLayer layer;
    layer.rgb.assign(4 * 4 * 3, 2.0f);
    q3test::writeFile(path, q3::encodeExr(4, 4, {layer}));
    const auto layers = q3::readExr(path, w, h);
    ASSERT_EQ(layers.size(), 1u);
    EXPECT_EQ(w, 4);
    EXPECT_FLOAT_EQ(layers[0].rgb[5], 2.0f);
}
