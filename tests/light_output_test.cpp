// Where the lightmaps go: lump 14 in 128x128 pages by default; with
// -external, or any -lightmapsize but 128 (as q3map2 does), TGA pages
// maps/<map>/lm_NNNN.tga of that size and an empty lump 14, the surfaces
// keeping their page numbers and lightmap st for the page size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "bsp/bsp_file.h"
#include "support/box_map.h"
#include "support/test_support.h"

using namespace q3test;
namespace fs = std::filesystem;

namespace {

const char* kShaders = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

// An uncompressed 24-bit TGA decoded by the format's own rules, whatever
// the writer chose: the descriptor's origin bits say whether rows run from
// the bottom (the default) or the top, and columns from the left or the
// right; texels are stored blue, green, red. Out: rows top first, RGB.
struct Rgb {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
};

Rgb decodeTga(const std::vector<uint8_t>& b) {
    Rgb out;
    if (b.size() < 18 || b[1] != 0 || b[2] != 2 || b[16] != 24) return out;
    const int w = b[12] | b[13] << 8, h = b[14] | b[15] << 8;
    const bool topFirst = (b[17] & 0x20) != 0, rightFirst = (b[17] & 0x10) != 0;
    const size_t start = 18 + size_t(b[0]);
    if (b.size() < start + size_t(w) * size_t(h) * 3) return out;
    out.width = w;
    out.height = h;
    out.rgb.resize(size_t(w) * size_t(h) * 3);
    for (int row = 0; row < h; ++row)
        for (int col = 0; col < w; ++col) {
            const uint8_t* src = &b[start + (size_t(row) * size_t(w) + size_t(col)) * 3];
            const int y = topFirst ? row : h - 1 - row, x = rightFirst ? w - 1 - col : col;
            uint8_t* dst = &out.rgb[(size_t(y) * size_t(w) + size_t(x)) * 3];
            dst[0] = src[2];
            dst[1] = src[1];
            dst[2] = src[0];
        }
    return out;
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
        Rgb t = decodeTga(readFile(dir / name));
        EXPECT_EQ(t.width, pageSize) << name;
        EXPECT_EQ(t.height, pageSize) << name;
        EXPECT_EQ(t.rgb.size(), size_t(pageSize) * size_t(pageSize) * 3) << name;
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
    // A coloured light, so the channels differ: red, green and blue in the
    // ratio 4:2:1 wherever the light is not clipped.
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.worldspawnKeys = "\"_lightmapsamplesize\" \"4\"\n";
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n\"_color\" \"1 0.5 0.25\"\n}\n";
    fs::path internal = m.write(t.path(), "inner");
    fs::path external = t / "baseq3/maps/outer.bsp";
    fs::copy_file(internal, external);
    ASSERT_EQ(light(internal, {"-fast"}).exitCode, 0);
    ASSERT_EQ(light(external, {"-fast", "-external"}).exitCode, 0);
    q3::Bsp a = q3::readBspFile(internal), b = q3::readBspFile(external);
    ASSERT_GT(a.lightmapPageCount(), 0u);
    constexpr int kSize = 128;
    for (size_t p = 0; p < a.lightmapPageCount(); ++p) {
        char name[32];
        std::snprintf(name, sizeof name, "lm_%04zu.tga", p);
        Rgb tga = decodeTga(readFile(external.parent_path() / "outer" / name));
        ASSERT_EQ(tga.width, kSize) << name;
        ASSERT_EQ(tga.height, kSize) << name;
        const uint8_t* lump = a.lightmaps.data() + p * q3::kLightmapPageBytes;
        // The page tells a flipped or channel-swapped copy from itself.
        size_t rowsDiffer = 0, channelsDiffer = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const uint8_t* v = lump + (size_t(y) * kSize + size_t(x)) * 3;
                const uint8_t* f = lump + (size_t(kSize - 1 - y) * kSize + size_t(x)) * 3;
                rowsDiffer += std::memcmp(v, f, 3) != 0;
                channelsDiffer += v[0] != v[2];
            }
        ASSERT_GT(rowsDiffer, 100u) << name << " is too symmetric to show a row flip";
        ASSERT_GT(channelsDiffer, 100u) << name << " is too grey to show a channel swap";
        // Texel by texel: red, green, blue of row y, column x in both.
        size_t mismatches = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                for (int c = 0; c < 3; ++c) {
                    const size_t i = (size_t(y) * kSize + size_t(x)) * 3 + size_t(c);
                    if (lump[i] != tga.rgb[i] && mismatches++ < 5)
                        ADD_FAILURE() << name << " texel (" << x << ", " << y << ") channel " << c << ": lump "
                                      << int(lump[i]) << ", tga " << int(tga.rgb[i]);
                }
        EXPECT_EQ(mismatches, 0u) << name;
        // The light's colour comes out red first: where a texel is lit and
        // unclipped, red is twice green and green twice blue.
        size_t coloured = 0, offColour = 0;
        for (size_t i = 0; i < size_t(kSize) * kSize; ++i) {
            const uint8_t* v = &tga.rgb[i * 3];
            if (v[0] < 12 || v[0] >= 255) continue;
            ++coloured;
            if (std::fabs(v[1] - v[0] / 2.0) > 1.5 || std::fabs(v[2] - v[0] / 4.0) > 1.5) {
                if (offColour++ < 5)
                    ADD_FAILURE() << name << " texel " << i << ": " << int(v[0]) << " " << int(v[1]) << " "
                                  << int(v[2]) << ", not 4:2:1";
            }
        }
        EXPECT_GT(coloured, 100u) << name;
        EXPECT_EQ(offColour, 0u) << name;
    }
    // Where each lightmapped surface's lightmap coordinates point in its
    // page, the external page is lit: rows are where the BSP says they are.
    size_t sampled = 0;
    for (const q3::BspSurface& s : b.surfaces) {
        if (s.lightmapNum < 0 || s.numVerts == 0) continue;
        glm::vec2 st(0);
        for (int v = 0; v < s.numVerts; ++v) {
            const q3::BspDrawVert& dv = b.drawVerts[size_t(s.firstVert + v)];
            st += glm::vec2(dv.lightmap[0], dv.lightmap[1]) / float(s.numVerts);
        }
        char name[32];
        std::snprintf(name, sizeof name, "lm_%04d.tga", s.lightmapNum);
        Rgb tga = decodeTga(readFile(external.parent_path() / "outer" / name));
        ASSERT_EQ(tga.width, kSize) << name;
        const int x = std::clamp(int(st.x * kSize), 0, kSize - 1), y = std::clamp(int(st.y * kSize), 0, kSize - 1);
        EXPECT_GT(tga.rgb[(size_t(y) * kSize + size_t(x)) * 3], 20) << name << " at (" << x << ", " << y << ")";
        ++sampled;
    }
    EXPECT_GE(sampled, 6u) << "the room's six walls at least";
}
