// Tokenizer, entity text, .srf files and the light-entity rule.
#include <gtest/gtest.h>

#include "bsp/entities.h"
#include "bsp/map_lights.h"
#include "bsp/srf_file.h"
#include "common/tokenizer.h"
#include "support/test_support.h"

using namespace q3;

TEST(Tokenizer, WordsQuotesCommentsAndLines) {
    Tokenizer t("a \"b c\" // comment\n/* multi\nline */ d{e}\r\nf\rg");
    std::string s;
    ASSERT_TRUE(t.next(s));
    EXPECT_EQ(s, "a");
    ASSERT_TRUE(t.nextOnLine(s));
    EXPECT_EQ(s, "b c");
    EXPECT_TRUE(t.lastWasQuoted());
    EXPECT_FALSE(t.tokenOnLine());
    ASSERT_TRUE(t.next(s));
    EXPECT_EQ(s, "d");
    EXPECT_EQ(t.line(), 3);
    ASSERT_TRUE(t.next(s));
    EXPECT_EQ(s, "{");
    t.next(s);
    EXPECT_EQ(s, "e");
    t.next(s);
    EXPECT_EQ(s, "}");
    t.next(s);
    EXPECT_EQ(s, "f");
    EXPECT_TRUE(t.tokenOnLine());  // a lone CR is white space, as to q3map2 and the engine
    Tokenizer::Mark m = t.mark();
    t.nextOnLine(s);
    EXPECT_EQ(s, "g");
    t.reset(m);  // back before "g"
    t.next(s);
    EXPECT_EQ(s, "g");
    EXPECT_EQ(t.line(), 4);
    EXPECT_FALSE(t.next(s));
}

TEST(Entities, ParseAndUnparse) {
    CaptureLog log;
    auto ents = parseEntities("{\n\"classname\" \"worldspawn\"\n\"_keepLights\" \"1\"\n}\n"
                              "{\n\"classname\" \"light\"\n\"origin\" \"1 2 3\"\n\"light\" \"500\"\n}\n",
                              "x.bsp", log);
    ASSERT_EQ(ents.size(), 2u);
    EXPECT_EQ(ents[0].classname(), "worldspawn");
    EXPECT_EQ(ents[1].number("LIGHT").value_or(0), 500);
    auto o = ents[1].vector3("origin");
    ASSERT_TRUE(o.has_value());
    EXPECT_EQ((*o)[2], 3);
    EXPECT_EQ(parseEntities(unparseEntities(ents), "y", log).size(), 2u);
    EXPECT_EQ(unparseEntities(ents).substr(0, 26), "{\n\"classname\" \"worldspawn\"");
    EXPECT_EQ(log.count(LogLevel::Warning), 0u);
}

TEST(Entities, MapFileBrushesAreSkippedAndProblemsWarned) {
    CaptureLog log;
    auto ents = parseEntities("// map\n{\n\"classname\" \"worldspawn\"\n{\n( 0 0 0 ) ( 1 0 0 ) ( 0 1 0 ) tex 0 0 0 1 1 0 0 0\n}\n"
                              "{\npatchDef2\n{\ntex\n( 3 3 0 0 0 )\n(\n( ( 0 0 0 0 0 ) )\n)\n}\n}\n}\n"
                              "{\n\"classname\" \"light\"\n\"origin\"\n}\n{\n\"classname\" \"info_null\"\n",
                              "m.map", log);
    ASSERT_EQ(ents.size(), 3u);
    EXPECT_EQ(ents[0].brushCount, 2);
    EXPECT_TRUE(log.contains("m.map:20: key \"origin\" has no value")) << log.entries[0].text;
    EXPECT_TRUE(log.contains("is not closed"));
}

TEST(Srf, ParsesQ3map2Output) {
    CaptureLog log;
    const char* text =
        "default\n{\n\tshader textures/common/default\n\tcastShadows 1\n\treceiveShadows 1\n\tsampleSize 16\n"
        "\tambientColor ( 0.000000 0.000000 0.000000 )\n\tlongestCurve 0.000000\n}\n\n"
        "0 // planar V: 4 I: 6 planar\n{\n\tshader textures/base/wall\n\tsampleSize 8\n}\n\n"
        "2 // patch V: 9 I: 0 \n{\n\tshader textures/base/arch\n\tcastShadows 0\n\tlongestCurve 181.5\n"
        "\tlightmapAxis ( 0.000000 0.000000 1.000000 )\n\tentity 3\n}\n";
    SurfaceExtras se = parseSrf(text, "m.srf", log);
    EXPECT_EQ(se.defaults.sampleSize, 16);
    ASSERT_EQ(se.surfaces.size(), 3u);
    EXPECT_EQ(se.surfaces[0].sampleSize, 8);
    EXPECT_EQ(se.surfaces[0].shader, "textures/base/wall");
    EXPECT_EQ(se.surfaces[1].sampleSize, 16);  // gap filled from the defaults
    EXPECT_EQ(se.surfaces[2].castShadows, 0);
    EXPECT_FLOAT_EQ(se.surfaces[2].longestCurve, 181.5f);
    EXPECT_FLOAT_EQ(se.surfaces[2].lightmapAxis.z, 1.0f);
    EXPECT_EQ(se.surfaces[2].entity, 3);
    EXPECT_EQ(se.forSurface(99).sampleSize, 16);
    EXPECT_EQ(log.count(LogLevel::Warning), 0u);
}

TEST(Srf, MalformedBlocksWarnWithLine) {
    CaptureLog log;
    SurfaceExtras se = parseSrf("x\n{\n}\n3\n{\nsampleSize abc\nlightmapAxis ( 1 2 )\n}\n", "bad.srf", log);
    EXPECT_TRUE(log.contains("bad.srf:1: \"x\" is not a surface number"));
    EXPECT_TRUE(log.contains("bad.srf:6: bad sampleSize value"));
    EXPECT_TRUE(log.contains("bad.srf:7: bad lightmapAxis value"));
    EXPECT_EQ(se.surfaces.size(), 4u);
}

TEST(MapLights, BspLightsWithKeepLightsOrWithoutMap) {
    q3test::TempDir t;
    CaptureLog log;
    auto bspEnts = parseEntities("{\n\"classname\" \"worldspawn\"\n}\n{\n\"classname\" \"light\"\n}\n", "b", log);
    LightEntitySet s = resolveLightEntities(bspEnts, t / "none.map", false, log);
    EXPECT_EQ(s.lightCount, 1u);
    EXPECT_EQ(s.lightSource, "the BSP");
}

TEST(MapLights, MapLightsReplaceBspLightsUnlessKeepLights) {
    q3test::TempDir t;
    CaptureLog log;
    q3test::writeFile(t / "m.map", std::string("{\n\"classname\" \"worldspawn\"\n{\n( 0 0 0 ) ( 1 0 0 ) ( 0 1 0 ) t 0 0 0 1 1\n}\n}\n"
                                               "{\n\"classname\" \"light\"\n\"light\" \"100\"\n}\n"
                                               "{\n\"classname\" \"lightJunior\"\n}\n"
                                               "{\n\"classname\" \"info_player_start\"\n}\n"));
    auto bspEnts = parseEntities("{\n\"classname\" \"worldspawn\"\n}\n{\n\"classname\" \"info_player_start\"\n}\n", "b", log);
    LightEntitySet s = resolveLightEntities(bspEnts, t / "m.map", false, log);
    EXPECT_EQ(s.lightCount, 2u);
    EXPECT_EQ(s.entities.size(), 4u);  // worldspawn, player start, two lights from the .map
    EXPECT_NE(s.lightSource.find("m.map"), std::string::npos);

    s = resolveLightEntities(bspEnts, t / "m.map", true, log);
    EXPECT_EQ(s.lightCount, 0u);
    EXPECT_EQ(s.lightSource, "the BSP (_keepLights)");
}
