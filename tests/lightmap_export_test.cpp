// q3map2 -export and -import through the binary: every page out as a TGA,
// a round trip that changes nothing, an edit that lands on the texel it was
// painted on, and files that cannot be taken refused with the BSP as it was.
#include <gtest/gtest.h>

#include <cstring>

#include "bsp/bsp_file.h"
#include "image/lightmap_pages.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

struct LitSample {
    q3test::TempDir dir;
    fs::path bsp, pages;
};

q3test::RunResult q3map2(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {q3test::q3map2Binary().string()};
    argv.insert(argv.end(), args.begin(), args.end());
    return q3test::runCommand(argv);
}

void lightSample(LitSample& s, const std::string& map, const std::vector<std::string>& lightOptions) {
    const fs::path maps = q3test::makeSampleGame(s.dir.path());
    s.bsp = maps / (map + ".bsp");
    s.pages = maps / map;
    ASSERT_EQ(q3map2({"-fs_basepath", s.dir.path().string(), "-bsp", (maps / (map + ".map")).string()}).exitCode, 0);
    std::vector<std::string> args = {"-fs_basepath", s.dir.path().string(), "-light"};
    args.insert(args.end(), lightOptions.begin(), lightOptions.end());
    args.push_back(s.bsp.string());
    auto r = q3map2(args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
}

}  // namespace

TEST(LightmapExport, ExportImportRoundTripsByteForByte) {
    LitSample s;
    lightSample(s, "point_room", {"-fast", "-deluxe"});
    const std::vector<uint8_t> before = q3test::readFile(s.bsp);
    const Bsp bsp = parseBsp(before, "lit");
    ASSERT_GE(bsp.lightmapPageCount(), 2u);  // a light page and its deluxe page
    auto r = q3map2({"-export", s.bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (size_t p = 0; p < bsp.lightmapPageCount(); ++p) {
        const fs::path f = s.pages / lightmapPageFileName(p);
        ASSERT_TRUE(fs::exists(f)) << f;
        EXPECT_EQ(fs::file_size(f), 18u + 128u * 128u * 3u);
    }
    EXPECT_FALSE(fs::exists(s.pages / lightmapPageFileName(bsp.lightmapPageCount())));
    r = q3map2({"-import", s.bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(q3test::readFile(s.bsp), before);
}

TEST(LightmapExport, LightExportWritesThePagesOfTheLitBsp) {
    LitSample s;
    lightSample(s, "point_room", {"-fast", "-export"});
    const Bsp bsp = readBspFile(s.bsp);
    ASSERT_EQ(bsp.lightmapPageCount(), 1u);
    const std::vector<uint8_t> tga = q3test::readFile(s.pages / lightmapPageFileName(0));
    ASSERT_EQ(tga.size(), 18u + 128u * 128u * 3u);
    EXPECT_EQ(tga[2], 2);
    EXPECT_EQ(tga[16], 24);
    EXPECT_EQ(tga[17], 0);  // bottom-left origin: the page's row 0 stored first
    // Stored BGR, row 0 first.
    for (size_t i : {size_t(0), size_t(5000), size_t(128 * 128 - 1)}) {
        EXPECT_EQ(tga[18 + i * 3 + 0], bsp.lightmaps[i * 3 + 2]);
        EXPECT_EQ(tga[18 + i * 3 + 2], bsp.lightmaps[i * 3 + 0]);
    }
}

TEST(LightmapExport, AnEditedPageLandsOnTheTexelPaintedOn) {
    LitSample s;
    lightSample(s, "point_room", {"-fast"});
    ASSERT_EQ(q3map2({"-export", s.bsp.string()}).exitCode, 0);
    // Repaint the page as a viewer shows it: its top-left pixel, which is
    // the page's last row, first column.
    const fs::path f = s.pages / lightmapPageFileName(0);
    std::vector<uint8_t> tga = q3test::readFile(f);
    const size_t lastRow = 18 + size_t(127) * 128 * 3;
    tga[lastRow + 0] = 10, tga[lastRow + 1] = 20, tga[lastRow + 2] = 30;  // B G R
    q3test::writeFile(f, tga);
    auto r = q3map2({"-import", s.bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Bsp bsp = readBspFile(s.bsp);
    const size_t at = size_t(127) * 128 * 3;
    EXPECT_EQ(bsp.lightmaps[at + 0], 30);
    EXPECT_EQ(bsp.lightmaps[at + 1], 20);
    EXPECT_EQ(bsp.lightmaps[at + 2], 10);
}

TEST(LightmapExport, MissingOrWrongSizedPagesAreRefusedAndTheBspKept) {
    LitSample s;
    lightSample(s, "point_room", {"-fast", "-deluxe"});
    ASSERT_EQ(q3map2({"-export", s.bsp.string()}).exitCode, 0);
    const std::vector<uint8_t> before = q3test::readFile(s.bsp);
    // Page 1 as a 64 x 64 image, page 0 removed.
    std::vector<uint8_t> small(18 + 64 * 64 * 3, 99);
    std::memset(small.data(), 0, 18);
    small[2] = 2, small[12] = 64, small[14] = 64, small[16] = 24;
    q3test::writeFile(s.pages / lightmapPageFileName(1), small);
    fs::remove(s.pages / lightmapPageFileName(0));
    auto r = q3map2({"-import", s.bsp.string()});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("lightmap_0000.tga: missing"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("lightmap_0001.tga: is 64 x 64, the game's pages are 128 x 128"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("not changed"), std::string::npos) << r.output;
    EXPECT_EQ(q3test::readFile(s.bsp), before);
}

TEST(LightmapExport, PagesAreTheGamesSize) {
    q3test::TempDir dir;
    fs::path maps = q3test::makeSampleGame(dir.path());
    fs::rename(dir.path() / "baseq3", dir.path() / "base");
    maps = dir.path() / "base" / "maps";
    const fs::path bsp = maps / "point_room.bsp";
    const std::string base = dir.path().string();
    ASSERT_EQ(q3map2({"-game", "qfusion", "-fs_basepath", base, "-bsp", (maps / "point_room.map").string()}).exitCode, 0);
    ASSERT_EQ(q3map2({"-game", "qfusion", "-fs_basepath", base, "-light", "-fast", bsp.string()}).exitCode, 0);
    const std::vector<uint8_t> before = q3test::readFile(bsp);
    ASSERT_EQ(q3map2({"-game", "qfusion", "-export", bsp.string()}).exitCode, 0);
    EXPECT_EQ(fs::file_size(maps / "point_room" / lightmapPageFileName(0)), 18u + 512u * 512u * 3u);
    ASSERT_EQ(q3map2({"-game", "qfusion", "-import", bsp.string()}).exitCode, 0);
    EXPECT_EQ(q3test::readFile(bsp), before);
}
