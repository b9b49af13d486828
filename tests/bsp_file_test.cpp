// IBSP reading, writing and validation on a synthetic map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bsp/bsp_file.h"
#include "bsp/bsp_info.h"
#include "support/test_support.h"

using namespace q3;
using q3test::makeSyntheticBsp;

namespace {

std::vector<uint8_t> syntheticBytes() { return serializeBsp(makeSyntheticBsp()); }

void putInt(std::vector<uint8_t>& b, size_t at, int32_t v) { std::memcpy(b.data() + at, &v, 4); }
int32_t getInt(const std::vector<uint8_t>& b, size_t at) {
    int32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
size_t lumpOffset(const std::vector<uint8_t>& b, int lump) { return size_t(getInt(b, 8 + size_t(lump) * 8)); }

std::string errorOf(const std::vector<uint8_t>& bytes) {
    try {
        parseBsp(bytes, "test.bsp");
    } catch (const BspError& e) {
        return e.what();
    }
    return "";
}

std::string errorOf(const Bsp& bsp) { return errorOf(serializeBsp(bsp)); }

}  // namespace

TEST(BspFile, SyntheticRoundTripIsByteExact) {
    std::vector<uint8_t> bytes = syntheticBytes();
    Bsp bsp = parseBsp(bytes, "synthetic.bsp");
    EXPECT_EQ(bsp.surfaces.size(), 2u);
    EXPECT_EQ(bsp.drawVerts.size(), 13u);
    EXPECT_EQ(bsp.lightmapPageCount(), 1u);
    EXPECT_EQ(bsp.entityText().substr(0, 1), "{");
    EXPECT_EQ(serializeBsp(bsp), bytes);
}

TEST(BspFile, RecordsDecodeToTheirFields) {
    Bsp bsp = parseBsp(syntheticBytes(), "synthetic.bsp");
    EXPECT_STREQ(bsp.shaders[0].name, "textures/base_wall/concrete");
    EXPECT_FLOAT_EQ(bsp.drawVerts[3].xyz.x, 64.f);
    EXPECT_FLOAT_EQ(bsp.drawVerts[3].lightmap[1], 0.5f);
    EXPECT_EQ(bsp.surfaces[1].patchWidth, 3);
    EXPECT_EQ(bsp.surfaces[1].lightmapNum, kLightmapByVertex);
    EXPECT_EQ(bsp.nodes[0].children[1], -3);
}

TEST(BspFile, ChangedLumpsAreRelaidAligned) {
    Bsp bsp = parseBsp(syntheticBytes(), "synthetic.bsp");
    bsp.setEntityText(bsp.entityText() + "{\n\"classname\" \"info_null\"\n}\n");  // odd length
    std::vector<uint8_t> out = serializeBsp(bsp);
    for (int i = 0; i < kBspLumpCount; ++i) EXPECT_EQ(lumpOffset(out, i) % 4, 0u) << lumpName(i);
    Bsp again = parseBsp(out, "again.bsp");
    EXPECT_EQ(again.entityText(), bsp.entityText());
    EXPECT_EQ(again.surfaces.size(), bsp.surfaces.size());
    EXPECT_EQ(serializeBsp(again), out);
}

TEST(BspValidate, WrongMagic) {
    auto b = syntheticBytes();
    std::memcpy(b.data(), "VBSP", 4);
    EXPECT_NE(errorOf(b).find("test.bsp: not a BSP this q3map2 reads (magic \"VBSP\"; IBSP, RBSP or FBSP)"),
              std::string::npos)
        << errorOf(b);
}

TEST(BspValidate, WrongVersion) {
    auto b = syntheticBytes();
    putInt(b, 4, 48);
    EXPECT_NE(errorOf(b).find("IBSP version 48 is not supported"), std::string::npos) << errorOf(b);
}

TEST(BspValidate, TruncatedFile) {
    auto b = syntheticBytes();
    b.resize(b.size() - 100);
    std::string e = errorOf(b);
    EXPECT_NE(e.find("test.bsp: lump"), std::string::npos) << e;
    EXPECT_NE(e.find("outside the"), std::string::npos) << e;
    b.resize(60);
    EXPECT_NE(errorOf(b).find("truncated inside the 144-byte lump directory"), std::string::npos);
    b.resize(3);
    EXPECT_NE(errorOf(b).find("too short"), std::string::npos);
}

TEST(BspValidate, LumpOverlappingHeader) {
    auto b = syntheticBytes();
    putInt(b, 8 + LumpPlanes * 8, 100);
    EXPECT_NE(errorOf(b).find("lump planes: offset 100 overlaps the 144-byte header"), std::string::npos)
        << errorOf(b);
}

TEST(BspValidate, LumpsOverlappingEachOther) {
    auto b = syntheticBytes();
    putInt(b, 8 + LumpPlanes * 8, int32_t(lumpOffset(b, LumpShaders)));
    EXPECT_NE(errorOf(b).find("overlap"), std::string::npos) << errorOf(b);
}

TEST(BspValidate, LengthNotMultipleOfRecord) {
    auto b = syntheticBytes();
    putInt(b, 12 + LumpSurfaces * 8, 104 + 7);
    EXPECT_NE(errorOf(b).find("lump surfaces: length 111 is not a multiple of the 104-byte record"),
              std::string::npos)
        << errorOf(b);
}

TEST(BspValidate, NegativeLength) {
    auto b = syntheticBytes();
    putInt(b, 12 + LumpNodes * 8, -36);
    EXPECT_NE(errorOf(b).find("negative"), std::string::npos);
}

TEST(BspValidate, SurfaceVertexRange) {
    Bsp bsp = makeSyntheticBsp();
    bsp.surfaces[1].numVerts = 100;
    std::string e = errorOf(bsp);
    EXPECT_NE(e.find("test.bsp: lump surfaces record 1: vertices 4 + 100 exceeds the 13 drawverts"),
              std::string::npos)
        << e;
}

TEST(BspValidate, SurfaceIndexRange) {
    Bsp bsp = makeSyntheticBsp();
    bsp.surfaces[0].firstIndex = 3;
    EXPECT_NE(errorOf(bsp).find("record 0: indexes 3 + 6 exceeds the 6 drawindexes"), std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.drawIndexes[4] = 9;
    EXPECT_NE(errorOf(bsp).find("index 9 (drawindex 4) points past the surface's 4 vertices"), std::string::npos);
}

TEST(BspValidate, ShaderIndexOutOfRange) {
    Bsp bsp = makeSyntheticBsp();
    bsp.surfaces[0].shaderNum = 5;
    EXPECT_NE(errorOf(bsp).find("lump surfaces record 0: shader 5 is out of range (2 shaders)"), std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.brushes[0].shaderNum = -4;
    EXPECT_NE(errorOf(bsp).find("lump brushes record 0: shader -4"), std::string::npos);
}

TEST(BspValidate, PlaneAndNodeIndices) {
    Bsp bsp = makeSyntheticBsp();
    bsp.nodes[0].planeNum = 6;
    EXPECT_NE(errorOf(bsp).find("lump nodes record 0: plane 6 is out of range (6 planes)"), std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.nodes[0].children[0] = -10;
    EXPECT_NE(errorOf(bsp).find("child leaf 9 is out of range (3 leafs)"), std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.nodes[0].children[0] = 3;
    EXPECT_NE(errorOf(bsp).find("child node 3 is out of range"), std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.brushSides[2].planeNum = 99;
    EXPECT_NE(errorOf(bsp).find("lump brushsides record 2: plane 99"), std::string::npos);
}

TEST(BspValidate, NanAndHugeCoordinates) {
    Bsp bsp = makeSyntheticBsp();
    bsp.drawVerts[2].xyz.y = std::nanf("");
    std::string e = errorOf(bsp);
    EXPECT_NE(e.find("lump drawverts record 2: position"), std::string::npos) << e;
    bsp = makeSyntheticBsp();
    bsp.planes[1].dist = 1e9f;
    EXPECT_NE(errorOf(bsp).find("lump planes record 1: distance"), std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.models[0].maxs.z = INFINITY;
    EXPECT_NE(errorOf(bsp).find("lump models record 0: maxs"), std::string::npos);
}

TEST(BspValidate, PatchShape) {
    Bsp bsp = makeSyntheticBsp();
    bsp.surfaces[1].patchWidth = 2;
    EXPECT_NE(errorOf(bsp).find("patch of 2 x 3 control points with 9 vertices"), std::string::npos);
}

TEST(BspValidate, LeafRangesAndVisClusters) {
    Bsp bsp = makeSyntheticBsp();
    bsp.leafs[2].numLeafSurfaces = 3;
    EXPECT_NE(errorOf(bsp).find("lump leafs record 2: leaf surfaces 0 + 3 exceeds the 2 leafsurfaces"),
              std::string::npos);
    bsp = makeSyntheticBsp();
    bsp.visibility = {1, 0, 0, 0, 1, 0, 0, 0, 0xff, 0, 0, 0};  // 1 cluster
    bsp.leafs[2].cluster = 1;
    EXPECT_NE(errorOf(bsp).find("cluster 1 is out of range (1 clusters)"), std::string::npos);
    bsp.visibility = {5, 0, 0, 0, 1, 0, 0, 0, 0xff};
    EXPECT_NE(errorOf(bsp).find("lump visibility record 0: 5 clusters of 1 bytes do not fit"), std::string::npos);
}

TEST(BspValidate, ShippedQuirksAreWarningsNotErrors) {
    // aggressor.bsp has surfaces with fog 0 and no fog lump; many maps have NaN
    // texture coordinates on degenerate faces. Engines play them, so must we.
    Bsp bsp = makeSyntheticBsp();
    bsp.surfaces[0].fogNum = 0;
    bsp.drawVerts[1].st[0] = std::nanf("");
    EXPECT_EQ(errorOf(bsp), "");
    BspCheck c = checkBsp(bsp, "q.bsp");
    EXPECT_EQ(c.errorCount, 0u);
    ASSERT_EQ(c.warningCount, 2u);
    EXPECT_NE(c.warnings[0].find("q.bsp: lump drawverts record 1: texture or lightmap coordinate is not finite"),
              std::string::npos)
        << c.warnings[0];
    EXPECT_NE(c.warnings[1].find("lump surfaces record 0: fog 0 is out of range (0 fogs)"), std::string::npos);
}

TEST(BspValidate, LeafBrushIndices) {
    Bsp bsp = makeSyntheticBsp();
    bsp.leafBrushes[0] = 1;
    EXPECT_NE(errorOf(bsp).find("lump leafbrushes record 0: brush 1 is out of range"), std::string::npos);
}

TEST(BspValidate, ReportsHowManyMoreProblems) {
    Bsp bsp = makeSyntheticBsp();
    bsp.surfaces[0].shaderNum = 9;
    bsp.surfaces[1].shaderNum = 9;
    bsp.brushes[0].shaderNum = 9;
    EXPECT_NE(errorOf(bsp).find("(and 2 more problems)"), std::string::npos) << errorOf(bsp);
    EXPECT_EQ(validateBsp(bsp, "x", 20).size(), 3u);
}

TEST(BspInfo, CountsSurfaceKinds) {
    BspStats st = computeBspStats(makeSyntheticBsp());
    EXPECT_EQ(st.planarSurfaces, 1u);
    EXPECT_EQ(st.patchSurfaces, 1u);
    EXPECT_EQ(st.lightmappedSurfaces, 1u);
    EXPECT_EQ(st.vertexLitSurfaces, 1u);
    EXPECT_EQ(st.gridPoints, 3u);
    EXPECT_FALSE(st.externalLightmaps);
    std::string text = describeBsp(makeSyntheticBsp(), "s.bsp");
    EXPECT_NE(text.find("surfaces: 1 planar, 1 patch, 0 triangle soup, 0 flare"), std::string::npos) << text;
}
