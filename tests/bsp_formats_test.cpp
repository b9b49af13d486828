// The BSP formats beyond Quake 3's IBSP 46: IBSP 47 (Quake Live, Wolfenstein,
// Enemy Territory), the 18-entry header q3map2 writes, and the Raven layout
// (RBSP 1; qfusion's FBSP 1 shares it): records on disk at their offsets,
// round trips byte for byte, the light grid's shared points.
#include <gtest/gtest.h>

#include <cstring>

#include "bsp/bsp_file.h"
#include "bsp/bsp_raven.h"
#include "support/test_support.h"

using namespace q3;
using q3test::makeSyntheticBsp;

namespace {

int32_t getInt(const std::vector<uint8_t>& b, size_t at) {
    int32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
int32_t lumpOffset(const std::vector<uint8_t>& b, int lump) { return getInt(b, 8 + size_t(lump) * 8); }
int32_t lumpLength(const std::vector<uint8_t>& b, int lump) { return getInt(b, 12 + size_t(lump) * 8); }

// The synthetic map as a Raven file, every extra slot given a value of its
// own so a swapped or dropped field shows.
Bsp ravenSynthetic(BspFormat f) {
    Bsp b = makeSyntheticBsp();
    b.format = f;
    b.version = 1;
    addStaticRavenData(b);
    for (size_t i = 0; i < b.raven.verts.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            b.raven.verts[i].lightmap[k][0] = float(i) + 0.25f * float(k + 1);
            b.raven.verts[i].lightmap[k][1] = -float(k + 1);
            for (int c = 0; c < 4; ++c) b.raven.verts[i].color[k][c] = uint8_t(i * 16 + size_t(k) * 4 + size_t(c));
        }
    b.raven.surfaces[0].lightmapStyles[1] = 33;
    b.raven.surfaces[0].vertexStyles[2] = 34;
    b.raven.surfaces[0].lightmapNum[0] = 7;
    b.raven.surfaces[0].lightmapX[1] = 11;
    b.raven.surfaces[0].lightmapY[2] = 13;
    for (size_t i = 0; i < b.raven.brushSideSurfaces.size(); ++i) b.raven.brushSideSurfaces[i] = int32_t(i) - 1;
    return b;
}

}  // namespace

TEST(BspFormats, Version47IsReadAndStays47) {
    Bsp b = makeSyntheticBsp();
    b.version = 47;
    const std::vector<uint8_t> bytes = serializeBsp(b);
    Bsp read = parseBsp(bytes, "ql.bsp");
    EXPECT_EQ(read.format, BspFormat::Ibsp);
    EXPECT_EQ(read.version, 47);
    EXPECT_EQ(serializeBsp(read), bytes);
    // Relit: a lump changes size, the version stays.
    read.lightmaps.resize(read.lightmaps.size() * 2, 9);
    const std::vector<uint8_t> relit = serializeBsp(read);
    EXPECT_EQ(getInt(relit, 4), 47);
    EXPECT_EQ(parseBsp(relit, "ql.bsp").lightmapPageCount(), 2u);
}

TEST(BspFormats, EighteenEntryHeaderKeepsQuakeLiveAdvertisements) {
    Bsp b = makeSyntheticBsp();
    b.version = 47;
    b.advertisements.assign(128, 0);
    for (size_t i = 0; i < 128; ++i) b.advertisements[i] = uint8_t(i * 3);
    const std::vector<uint8_t> bytes = serializeBsp(b);
    ASSERT_EQ(lumpLength(bytes, kLumpExtra), 128);
    EXPECT_EQ(lumpOffset(bytes, 0) >= 152 || lumpLength(bytes, 0) == 0, true);
    Bsp read = parseBsp(bytes, "ads.bsp");
    EXPECT_EQ(read.layout.headerLumps, 18);
    EXPECT_EQ(read.advertisements, b.advertisements);
    EXPECT_EQ(serializeBsp(read), bytes);
    // The entity lump grows: the lumps move, the advertisements follow.
    read.setEntityText(read.entityText() + "{\n\"classname\" \"info_null\"\n}\n");
    const std::vector<uint8_t> moved = serializeBsp(read);
    Bsp again = parseBsp(moved, "ads.bsp");
    EXPECT_EQ(again.advertisements, b.advertisements);
    EXPECT_EQ(again.entityText(), read.entityText());
}

TEST(BspFormats, SeventeenEntryHeaderStaysSeventeen) {
    const std::vector<uint8_t> bytes = serializeBsp(makeSyntheticBsp());
    Bsp read = parseBsp(bytes, "q3.bsp");
    EXPECT_EQ(read.layout.headerLumps, 17);
    int32_t first = INT32_MAX;
    for (int i = 0; i < 17; ++i)
        if (lumpLength(bytes, i) > 0) first = std::min(first, lumpOffset(bytes, i));
    EXPECT_EQ(first, 144);
    EXPECT_TRUE(read.advertisements.empty());
}

TEST(BspFormats, RavenRecordsSitAtTheirDiskOffsets) {
    const Bsp b = ravenSynthetic(BspFormat::Rbsp);
    const std::vector<uint8_t> bytes = serializeBsp(b);
    ASSERT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RBSP");
    EXPECT_EQ(getInt(bytes, 4), 1);
    EXPECT_EQ(size_t(lumpLength(bytes, LumpDrawVerts)), b.drawVerts.size() * 80);
    EXPECT_EQ(size_t(lumpLength(bytes, LumpSurfaces)), b.surfaces.size() * 148);
    EXPECT_EQ(size_t(lumpLength(bytes, LumpBrushSides)), b.brushSides.size() * 12);
    EXPECT_EQ(size_t(lumpLength(bytes, kLumpExtra)), 3u * 2);  // one index per cell
    EXPECT_EQ(size_t(lumpLength(bytes, LumpLightGrid)), 1u * 30);  // the three equal cells share a point
    // Surface 0: styles at 28 and 32, lightmap numbers at 36, x at 52, y at
    // 68, the size at 84, the patch size at 140.
    const size_t s0 = size_t(lumpOffset(bytes, LumpSurfaces));
    EXPECT_EQ(bytes[s0 + 28], 0);
    EXPECT_EQ(bytes[s0 + 29], 33);
    EXPECT_EQ(bytes[s0 + 32 + 2], 34);
    EXPECT_EQ(getInt(bytes, s0 + 36), 0);       // slot 0's page
    EXPECT_EQ(getInt(bytes, s0 + 40), 7);
    EXPECT_EQ(getInt(bytes, s0 + 52 + 8), 11);
    EXPECT_EQ(getInt(bytes, s0 + 68 + 12), 13);
    EXPECT_EQ(getInt(bytes, s0 + 84), 9);
    const size_t s1 = s0 + 148;
    EXPECT_EQ(getInt(bytes, s1 + 140), 3);
    EXPECT_EQ(getInt(bytes, s1 + 36 + 4), kLightmapByVertex);
    // Vertex 3: lightmap slot 0 at 20, slot 2 at 36, normal at 52, colour
    // slot 0 at 64, slot 3 at 76.
    const size_t v3 = size_t(lumpOffset(bytes, LumpDrawVerts)) + 3 * 80;
    float f;
    std::memcpy(&f, &bytes[v3 + 24], 4);
    EXPECT_FLOAT_EQ(f, 0.5f);
    std::memcpy(&f, &bytes[v3 + 36], 4);
    EXPECT_FLOAT_EQ(f, 3.5f);
    std::memcpy(&f, &bytes[v3 + 60], 4);
    EXPECT_FLOAT_EQ(f, 1.0f);  // normal z
    EXPECT_EQ(bytes[v3 + 64], 255);
    EXPECT_EQ(bytes[v3 + 76 + 1], 3 * 16 + 2 * 4 + 1);
    // Brush side 5: plane, shader, surface.
    const size_t bs5 = size_t(lumpOffset(bytes, LumpBrushSides)) + 5 * 12;
    EXPECT_EQ(getInt(bytes, bs5), 5);
    EXPECT_EQ(getInt(bytes, bs5 + 8), 4);
}

TEST(BspFormats, RavenRoundTripIsByteExactAndFieldExact) {
    for (BspFormat f : {BspFormat::Rbsp, BspFormat::Fbsp}) {
        const Bsp b = ravenSynthetic(f);
        const std::vector<uint8_t> bytes = serializeBsp(b);
        Bsp read = parseBsp(bytes, "raven.bsp");
        EXPECT_EQ(read.format, f);
        EXPECT_EQ(read.layout.headerLumps, 18);
        ASSERT_EQ(read.raven.verts.size(), b.raven.verts.size());
        EXPECT_EQ(std::memcmp(read.raven.verts.data(), b.raven.verts.data(), b.raven.verts.size() * sizeof(RavenVertex)), 0);
        EXPECT_EQ(std::memcmp(read.raven.surfaces.data(), b.raven.surfaces.data(),
                              b.raven.surfaces.size() * sizeof(RavenSurface)),
                  0);
        EXPECT_EQ(read.raven.brushSideSurfaces, b.raven.brushSideSurfaces);
        EXPECT_EQ(std::memcmp(read.drawVerts.data(), b.drawVerts.data(), b.drawVerts.size() * sizeof(BspDrawVert)), 0);
        EXPECT_EQ(std::memcmp(read.surfaces.data(), b.surfaces.data(), b.surfaces.size() * sizeof(BspSurface)), 0);
        EXPECT_EQ(read.lightGrid, b.lightGrid);
        EXPECT_EQ(serializeBsp(read), bytes);
    }
}

TEST(BspFormats, GridPointsAreSharedWithinFourStepsAndMatchingStyles) {
    auto point = [](uint8_t a, uint8_t lat, uint8_t style1) {
        RavenGridPoint p = staticRavenGridPoint(BspGridPoint{{a, a, a}, {10, 20, 30}, {lat, 7}});
        p.styles[1] = style1;
        return p;
    };
    // Cell 1 within 4 of cell 0; cell 2 five away; cell 3's direction wraps
    // (254 vs 2: four steps round); cell 4 differs only by a style.
    const std::vector<RavenGridPoint> cells = {point(100, 2, 255), point(104, 2, 255), point(105, 2, 255),
                                               point(100, 254, 255), point(100, 2, 40)};
    std::vector<uint8_t> points, indices;
    shareRavenGrid(cells, points, indices);
    ASSERT_EQ(indices.size(), 10u);
    std::vector<uint16_t> idx(5);
    std::memcpy(idx.data(), indices.data(), 10);
    EXPECT_EQ(idx, (std::vector<uint16_t>{0, 0, 1, 0, 2}));
    EXPECT_EQ(points.size(), 3u * 30);
    // Read back: each cell gets the point it shares.
    Bsp b;
    b.format = BspFormat::Rbsp;
    size_t bad = 0;
    readRavenGrid(points, indices, b, bad);
    EXPECT_EQ(bad, 0u);
    ASSERT_EQ(b.raven.grid.size(), 5u);
    EXPECT_EQ(b.raven.grid[1].ambient[0][0], 100);
    EXPECT_EQ(b.raven.grid[2].ambient[0][0], 105);
    EXPECT_EQ(b.raven.grid[4].styles[1], 40);
    EXPECT_EQ(b.lightGrid[8 * 2], 105);
}

TEST(BspFormats, AnotherToolsGridSharingIsKeptUntilTheGridChanges) {
    Bsp b = ravenSynthetic(BspFormat::Rbsp);
    std::vector<uint8_t> bytes = serializeBsp(b);
    // Rewrite the grid as a tool that never shares: three points at the
    // end of the file, indices 0 1 2 (the old point stays as a gap).
    const size_t g = size_t(lumpOffset(bytes, LumpLightGrid)), a = size_t(lumpOffset(bytes, kLumpExtra));
    std::vector<uint8_t> rebuilt = bytes;
    const std::vector<uint8_t> point(bytes.begin() + long(g), bytes.begin() + long(g) + 30);
    const int32_t at = int32_t(rebuilt.size()), len = 90;
    for (int i = 0; i < 3; ++i) rebuilt.insert(rebuilt.end(), point.begin(), point.end());
    std::memcpy(&rebuilt[8 + size_t(LumpLightGrid) * 8], &at, 4);
    std::memcpy(&rebuilt[12 + size_t(LumpLightGrid) * 8], &len, 4);
    for (uint16_t i = 0; i < 3; ++i) std::memcpy(&rebuilt[a + i * 2], &i, 2);
    Bsp read = parseBsp(rebuilt, "other.bsp");
    EXPECT_EQ(serializeBsp(read), rebuilt);  // kept as the other tool wrote it
    read.lightGrid[0] = 99;                  // relit
    const std::vector<uint8_t> relit = serializeBsp(read);
    Bsp again = parseBsp(relit, "other.bsp");
    EXPECT_EQ(again.lightGrid[0], 99);
    EXPECT_EQ(lumpLength(relit, LumpLightGrid), 60);  // cell 0 alone, cells 1 and 2 share
}

TEST(BspFormats, UnknownIdentsAndVersionsAreRefusedByName) {
    std::vector<uint8_t> bytes = serializeBsp(ravenSynthetic(BspFormat::Rbsp));
    int32_t v = 2;
    std::memcpy(&bytes[4], &v, 4);
    try {
        parseBsp(bytes, "raven.bsp");
        FAIL() << "RBSP 2 accepted";
    } catch (const BspError& e) {
        EXPECT_NE(std::string(e.what()).find("raven.bsp: RBSP version 2 is not supported"), std::string::npos)
            << e.what();
    }
}

TEST(BspFormats, EnemyTerritoryFoliageIsAcceptedInVersion47Only) {
    Bsp b = makeSyntheticBsp();
    b.surfaces[0].surfaceType = SurfaceFoliage;
    b.version = 47;
    EXPECT_NO_THROW(parseBsp(serializeBsp(b), "et.bsp"));
    b.version = 46;
    EXPECT_THROW(parseBsp(serializeBsp(b), "q3.bsp"), BspError);
}
