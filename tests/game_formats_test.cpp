// The games end to end through the binary: a sample map compiled with
// -game X -bsp is written in X's format, relit with -game X -light stays in
// it, keeps every lump but the light stage's byte for byte, and is lit as
// quake3 with the options X's profile stands for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bsp/bsp_file.h"
#include "bsp/bsp_raven.h"
#include "image/srgb.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

// The sample game copied under the folder `game` uses (its shader folder
// too), with `map` compiled by this build's -bsp for it.
struct GameMap {
    q3test::TempDir dir;
    fs::path bsp;
};

void compileFor(GameMap& gm, const std::string& game, const std::string& folder, const std::string& shaderDir,
                const std::string& map) {
    const fs::path maps = q3test::makeSampleGame(gm.dir.path());
    fs::path base = gm.dir.path() / "baseq3";
    if (folder != "baseq3") {
        fs::rename(base, gm.dir.path() / folder);
        base = gm.dir.path() / folder;
    }
    if (shaderDir != "scripts") fs::rename(base / "scripts", base / shaderDir);
    const fs::path mapFile = base / "maps" / (map + ".map");
    auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-game", game, "-fs_basepath",
                                 gm.dir.path().string(), "-bsp", mapFile.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    gm.bsp = base / "maps" / (map + ".bsp");
    (void)maps;
}

Bsp light(const GameMap& gm, const std::string& game, std::vector<std::string> options) {
    std::vector<std::string> argv = {q3test::q3map2Binary().string(), "-game", game, "-fs_basepath",
                                     gm.dir.path().string(), "-threads", "2", "-light"};
    argv.insert(argv.end(), options.begin(), options.end());
    argv.push_back(gm.bsp.string());
    auto r = q3test::runCommand(argv);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return readBspFile(gm.bsp);
}

std::string ident(const fs::path& p) {
    const std::vector<uint8_t> b = q3test::readFile(p);
    int32_t v;
    std::memcpy(&v, b.data() + 4, 4);
    return std::string(b.begin(), b.begin() + 4) + " " + std::to_string(v);
}

}  // namespace

TEST(GameFormats, JediAcademyMapIsRavenAndLitAsQuake3) {
    GameMap q3, ja;
    compileFor(q3, "quake3", "baseq3", "scripts", "patch_arch");
    compileFor(ja, "ja", "base", "shaders", "patch_arch");
    EXPECT_EQ(ident(ja.bsp), "RBSP 1");
    const Bsp unlit = readBspFile(ja.bsp);
    const Bsp a = light(q3, "quake3", {"-fast"});
    const Bsp b = light(ja, "ja", {"-fast"});
    EXPECT_EQ(ident(ja.bsp), "RBSP 1");
    ASSERT_FALSE(a.lightmaps.empty());
    EXPECT_EQ(b.lightmaps, a.lightmaps);  // ja's light defaults are quake3's
    EXPECT_EQ(b.lightGrid, a.lightGrid);
    ASSERT_EQ(b.drawVerts.size(), a.drawVerts.size());
    EXPECT_EQ(std::memcmp(b.drawVerts.data(), a.drawVerts.data(), a.drawVerts.size() * sizeof(BspDrawVert)), 0);
    // Every style slot but 0 unused, as q3map2 writes a map without styles.
    ASSERT_EQ(b.raven.surfaces.size(), b.surfaces.size());
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        const RavenSurface& r = b.raven.surfaces[i];
        for (int k = 1; k < kStyleSlots; ++k) {
            EXPECT_EQ(r.lightmapStyles[k], kStyleNone) << i;
            EXPECT_EQ(r.vertexStyles[k], kStyleNone) << i;
            EXPECT_EQ(r.lightmapNum[k - 1], kLightmapByVertex) << i;
        }
        EXPECT_EQ(r.lightmapStyles[0], kStyleNormal);
    }
    for (const RavenVertex& v : b.raven.verts)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(v.color[k][0] + v.color[k][1] + v.color[k][2], 0);
    ASSERT_EQ(b.raven.grid.size(), b.lightGrid.size() / 8);
    for (const RavenGridPoint& p : b.raven.grid) {
        EXPECT_EQ(p.styles[0], kStyleNormal);
        EXPECT_EQ(p.styles[1], kStyleNone);
        EXPECT_EQ(p.directed[1][0] + p.directed[2][1] + p.directed[3][2], 0);
    }
    // Outside lighting the file is as the BSP stage wrote it.
    EXPECT_EQ(std::memcmp(b.planes.data(), unlit.planes.data(), unlit.planes.size() * sizeof(BspPlane)), 0);
    EXPECT_EQ(b.raven.brushSideSurfaces, unlit.raven.brushSideSurfaces);
    EXPECT_EQ(b.drawIndexes, unlit.drawIndexes);
    for (size_t i = 0; i < b.drawVerts.size(); ++i) {
        EXPECT_EQ(std::memcmp(&b.drawVerts[i].xyz, &unlit.drawVerts[i].xyz, sizeof(Vec3f)), 0);
        EXPECT_EQ(std::memcmp(b.raven.verts[i].lightmap, unlit.raven.verts[i].lightmap, sizeof(float) * 6), 0);
    }
    // Relit again without the grid: the grid lumps stay byte for byte.
    const std::vector<uint8_t> before = q3test::readFile(ja.bsp);
    light(ja, "ja", {"-fast", "-nogrid"});
    const std::vector<uint8_t> after = q3test::readFile(ja.bsp);
    EXPECT_EQ(parseBsp(after, "after").layout.ravenGridLump, parseBsp(before, "before").layout.ravenGridLump);
}

TEST(GameFormats, EnemyTerritoryStaysVersion47AndLightsLinearly) {
    GameMap q3, et;
    compileFor(q3, "quake3", "baseq3", "scripts", "point_room");
    compileFor(et, "et", "etmain", "scripts", "point_room");
    EXPECT_EQ(ident(et.bsp), "IBSP 47");
    const Bsp a = light(q3, "quake3", {"-fast", "-wolf"});
    const Bsp b = light(et, "et", {"-fast"});
    EXPECT_EQ(ident(et.bsp), "IBSP 47");
    ASSERT_FALSE(a.lightmaps.empty());
    EXPECT_EQ(b.lightmaps, a.lightmaps);  // et is quake3 with the wolf light model
    const Bsp c = light(q3, "quake3", {"-fast"});
    EXPECT_NE(c.lightmaps, a.lightmaps);
}

TEST(GameFormats, XonoticIsQuake3WithSrgbDeluxeAndPatchShadows) {
    GameMap q3, xon;
    compileFor(q3, "quake3", "baseq3", "scripts", "patch_arch");
    compileFor(xon, "xonotic", "data", "scripts", "patch_arch");
    EXPECT_EQ(ident(xon.bsp), "IBSP 46");
    // Xonotic keeps its light entities in the BSP and says so.
    const Bsp unlit = readBspFile(xon.bsp);
    EXPECT_NE(unlit.entityText().find("\"_keepLights\" \"1\""), std::string::npos);
    EXPECT_NE(unlit.entityText().find("\"classname\" \"light\""), std::string::npos);
    const Bsp a = light(q3, "quake3", {"-fast", "-sRGB", "-deluxe", "-patchshadows"});
    const Bsp b = light(xon, "xonotic", {"-fast"});
    ASSERT_FALSE(a.lightmaps.empty());
    EXPECT_EQ(b.lightmaps, a.lightmaps);
    EXPECT_EQ(b.lightGrid, a.lightGrid);
    // The sRGB encoding is the last step: each lightmap byte is the encoding
    // of the linear byte's range (deluxe pages, every second one, are
    // directions and not encoded).
    const Bsp lin = light(xon, "xonotic", {"-fast", "-nosRGBlight"});
    ASSERT_EQ(lin.lightmaps.size(), b.lightmaps.size());
    size_t checked = 0;
    for (size_t i = 0; i < b.lightmaps.size(); i += 7) {
        if (i / kLightmapPageBytes % 2 == 1) continue;
        const int L = lin.lightmaps[i], S = b.lightmaps[i];
        if (L < 4 || L > 250) continue;
        const int lo = int(std::floor(255 * linearToSrgb(float(L) / 255) + 0.5f));
        const int hi = int(std::floor(255 * linearToSrgb(float(L + 1) / 255) + 0.5f));
        EXPECT_GE(S, lo) << i;
        EXPECT_LE(S, hi) << i;
        ++checked;
    }
    EXPECT_GT(checked, 500u);
}

TEST(GameFormats, QfusionWritesFbspWithInternal512Pages) {
    GameMap qf;
    compileFor(qf, "qfusion", "base", "scripts", "point_room");
    EXPECT_EQ(ident(qf.bsp), "FBSP 1");
    const Bsp b = light(qf, "qfusion", {"-fast"});
    EXPECT_EQ(ident(qf.bsp), "FBSP 1");
    const size_t page = 512 * 512 * 3;
    ASSERT_FALSE(b.lightmaps.empty());
    EXPECT_EQ(b.lightmaps.size() % page, 0u);
    EXPECT_EQ(b.lightmaps.size() / page % 2, 0u);  // each page followed by its deluxe page
    EXPECT_FALSE(fs::exists(qf.bsp.parent_path() / "point_room" / "lm_0000.tga"));
    // The lightmap coordinates are in 512 pages: a lit surface spans a
    // fraction of a 128 page's.
    float maxSt = 0;
    for (const BspSurface& s : b.surfaces)
        if (s.lightmapNum >= 0)
            for (int k = 0; k < s.numVerts; ++k)
                maxSt = std::max(maxSt, b.drawVerts[size_t(s.firstVert + k)].lightmap[0]);
    EXPECT_GT(maxSt, 0.0f);
    EXPECT_LT(maxSt, 0.5f);
}

TEST(GameFormats, TenebraeWritesInternal512PagesWithGamma2) {
    GameMap ten;
    compileFor(ten, "tenebrae", "base", "scripts", "point_room");
    const Bsp b = light(ten, "tenebrae", {"-fast"});
    EXPECT_EQ(ident(ten.bsp), "IBSP 46");
    const size_t page = 512 * 512 * 3;
    ASSERT_FALSE(b.lightmaps.empty());
    EXPECT_EQ(b.lightmaps.size() % page, 0u);
    const Bsp g1 = light(ten, "tenebrae", {"-fast", "-gamma", "1"});
    // Gamma 2 lifts every partly lit byte of the lightmap pages (not the
    // deluxe pages between them) to 255 (v/255)^(1/2).
    size_t lifted = 0, partly = 0;
    for (size_t i = 0; i < b.lightmaps.size(); ++i) {
        if (i / page % 2 == 1) continue;
        const int v1 = g1.lightmaps[i], v2 = b.lightmaps[i];
        if (v1 < 8 || v1 > 200) continue;
        ++partly;
        const float want = 255.0f * std::sqrt(float(v1) / 255.0f);
        if (std::fabs(float(v2) - want) <= 0.07f * want + 1.5f) ++lifted;
    }
    EXPECT_GT(partly, 1000u);
    EXPECT_GT(lifted, partly * 95 / 100);
}
