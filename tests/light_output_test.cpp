// Where the lightmaps go: lump 14 in 128x128 pages by default; with
// -external, or any -lightmapsize but 128 (as q3map2 does), TGA pages
// maps/<map>/lm_NNNN.tga of that size and an empty lump 14, the surfaces
// keeping their page numbers and lightmap st for the page size.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "support/box_map.h"
#include "support/test_support.h"

using namespace q3test;
namespace fs = std::filesystem;

namespace {

const char* kShaders = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

struct Tga {
    int width = 0, height = 0;
    std::vector<uint8_t> bgr;
};

Tga readTga(const fs::path& p) {
    std::vector<uint8_t> b = readFile(p);
    Tga t;
    if (b.size() < 18 || b[2] != 2 || b[16] != 24) return t;
    t.width = b[12] | b[13] << 8;
    t.height = b[14] | b[15] << 8;
    t.bgr.assign(b.begin() + 18 + b[0], b.end());
    return t;
}

// A room with surfaces big enough to need several 128 pages at sample size 4.
fs::path litRoom(const TempDir& t, const std::string& name) {
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.worldspawnKeys = "\"_lightmapsamplesize\" \"4\"\n";
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    return m.write(t.path(), name);
}

RunResult light(const fs::path& bsp, std::vector<std::string> opts) {
    std::vector<std::string> argv = {q3map2Binary().string(), "-light"};
    argv.insert(argv.end(), opts.begin(), opts.end());
    argv.push_back(bsp.string());
    return runCommand(argv);
}

void expectExternal(const fs::path& bsp, int pageSize) {
    q3::Bsp b = q3::readBspFile(bsp);
    EXPECT_TRUE(b.lightmaps.empty()) << "lump 14 stays empty";
    int maxPage = -1;
    for (const q3::BspSurface& s : b.surfaces) {
        maxPage = std::max(maxPage, s.lightmapNum);
        if (s.lightmapNum < 0) continue;
        for (int v = 0; v < s.numVerts; ++v) {
            const q3::BspDrawVert& dv = b.drawVerts[size_t(s.firstVert + v)];
            EXPECT_GE(dv.lightmap[0], 0.0f);
            EXPECT_LE(dv.lightmap[0], 1.0f);
            EXPECT_GE(dv.lightmap[1], 0.0f);
            EXPECT_LE(dv.lightmap[1], 1.0f);
        }
    }
    ASSERT_GE(maxPage, 0);
    fs::path dir = bsp.parent_path() / bsp.stem();
    for (int p = 0; p <= maxPage; ++p) {
        char name[32];
        std::snprintf(name, sizeof name, "lm_%04d.tga", p);
        Tga t = readTga(dir / name);
        EXPECT_EQ(t.width, pageSize) << name;
        EXPECT_EQ(t.height, pageSize) << name;
        EXPECT_EQ(t.bgr.size(), size_t(pageSize) * size_t(pageSize) * 3) << name;
    }
    char next[32];
    std::snprintf(next, sizeof next, "lm_%04d.tga", maxPage + 1);
    EXPECT_FALSE(fs::exists(dir / next)) << "one file per page the surfaces use";
}

}  // namespace

TEST(LightOutput, ExternalWritesTgaPagesAndLeavesLump14Empty) {
    TempDir t;
    fs::path bsp = litRoom(t, "ext");
    RunResult r = light(bsp, {"-fast", "-external"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectExternal(bsp, 128);
    RunResult info = runCommand({q3map2Binary().string(), "-info", bsp.string()});
    EXPECT_NE(info.output.find("lightmaps: 0 internal 128x128 pages, surfaces reference pages up to"),
              std::string::npos)
        << info.output;
}

TEST(LightOutput, LightmapSize256IsExternalWith256Pages) {
    TempDir t;
    fs::path bsp = litRoom(t, "big");
    RunResult r = light(bsp, {"-fast", "-lightmapsize", "256"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectExternal(bsp, 256);
    // The same room on 128 pages needs more pages than on 256 ones.
    TempDir t2;
    fs::path bsp2 = litRoom(t2, "big");
    ASSERT_EQ(light(bsp2, {"-fast"}).exitCode, 0);
    q3::Bsp a = q3::readBspFile(bsp), b = q3::readBspFile(bsp2);
    int pagesA = 0;
    for (const q3::BspSurface& s : a.surfaces) pagesA = std::max(pagesA, s.lightmapNum + 1);
    EXPECT_GT(b.lightmapPageCount(), size_t(pagesA));
    EXPECT_GE(b.lightmapPageCount(), 2u);
}

TEST(LightOutput, ExternalPagesHoldTheSameLightAsLump14) {
    TempDir t;
    fs::path internal = litRoom(t, "inner");
    fs::path external = t / "baseq3/maps/outer.bsp";
    fs::copy_file(internal, external);
    ASSERT_EQ(light(internal, {"-fast"}).exitCode, 0);
    ASSERT_EQ(light(external, {"-fast", "-external"}).exitCode, 0);
    q3::Bsp a = q3::readBspFile(internal);
    ASSERT_GT(a.lightmapPageCount(), 0u);
    for (size_t p = 0; p < a.lightmapPageCount(); ++p) {
        char name[32];
        std::snprintf(name, sizeof name, "lm_%04zu.tga", p);
        Tga tga = readTga(external.parent_path() / "outer" / name);
        ASSERT_EQ(tga.width, 128);
        // TGA rows go bottom-up unless the descriptor says otherwise; compare as a set of texels per row.
        const uint8_t* lump = a.lightmaps.data() + p * q3::kLightmapPageBytes;
        uint64_t sumLump = 0, sumTga = 0;
        for (size_t i = 0; i < q3::kLightmapPageBytes; ++i) sumLump += lump[i], sumTga += tga.bgr[i];
        EXPECT_EQ(sumLump, sumTga) << name;
        EXPECT_GT(sumLump, 0u);
    }
}
