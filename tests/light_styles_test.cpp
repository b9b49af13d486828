// Light styles (docs/styles.md): styled lights are lit into lightmaps of
// their own, drawn by the generated shader stages q3map2 writes, and never
// into the static light; their bounce stays in their style; the limit of
// four styles a surface; -nostyle; bad styles refused.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>

#include "bsp/bsp_file.h"
#include "common/strings.h"
#include "light_styles.h"
#include "support/bsp_luxel_probe.h"
#include "support/light_probe.h"
#include "support/sample_maps.h"
#include "support/style_probe.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), {});
}

// The sample game with style_room (or `mapText` as t.map) compiled; returns
// the BSP path.
fs::path compiled(const fs::path& root, const std::string& name, const std::string& mapText = "") {
    const fs::path maps = q3test::makeSampleGame(root);
    if (!mapText.empty()) q3test::writeFile(maps / (name + ".map"), mapText);
    auto r = q3test::runCommand({Q3MAP2_BINARY, "-bsp", (maps / (name + ".map")).string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return maps / (name + ".bsp");
}

q3test::RunResult light(const fs::path& bsp, const std::vector<std::string>& options) {
    std::vector<std::string> cmd = {Q3MAP2_BINARY, "-light", "-threads", "2"};
    cmd.insert(cmd.end(), options.begin(), options.end());
    cmd.push_back(bsp.string());
    return q3test::runCommand(cmd);
}

Bsp readBsp(const fs::path& p) { return parseBsp(q3test::readFile(p), p.string(), false); }

// q3map2's spot: I * 7500 * cos / d^2 inside the cone.
float spotValue(float intensity, const glm::vec3& light, const glm::vec3& p) {
    const glm::vec3 d = light - p;
    const float d2 = glm::dot(d, d);
    return intensity * 7500.0f * (d.z / std::sqrt(d2)) / d2;
}

// A room of 512 x 512 x 256 (as the sample maps') with these entities after
// worldspawn (whose extra key lines are `worldKeys`).
std::string roomMap(const std::string& worldKeys, const std::string& entities) {
    std::string room = readText(q3test::sampleMapsDir() / "point_room.map");
    // point_room's worldspawn brushes, then our own entities.
    const size_t world = room.find("// entity 1");
    std::string out = room.substr(0, world);
    const size_t open = out.find("\"classname\" \"worldspawn\"");
    out.insert(open + std::string("\"classname\" \"worldspawn\"\n").size(), worldKeys);
    return out + entities;
}

std::string lightEntity(const std::string& origin, int intensity, const std::string& extra) {
    return "{\n\"classname\" \"light\"\n\"origin\" \"" + origin + "\"\n\"light\" \"" + std::to_string(intensity) +
           "\"\n" + extra + "}\n";
}

}  // namespace

TEST(LightStyles, StageTextIsQ3map2s) {
    std::vector<StyleStage> stages(2);
    stages[0] = {"$lightmap", 1, "wave noise 0.5 1 0 5.37", "", false, 0, 0.5f};
    stages[1] = {"maps/m/lm_0001.tga", 7, "wave sin 0 1 0 1", "const 0.5", true, -0.25f, 0};
    EXPECT_EQ(styleStagesText(stages),
              "\n\t// Q3Map2 custom lightstyle stage(s)\n"
              "\t{\n\t\tmap $lightmap\n\t\tblendFunc GL_SRC_ALPHA GL_ONE\n"
              "\t\trgbGen wave noise 0.5 1 0 5.37 // style 1\n\t\ttcGen lightmap\n"
              "\t\ttcMod transform 1 0 0 1 0.00000 0.50000\n\t}\n"
              "\t{\n\t\tmap maps/m/lm_0001.tga\n\t\tblendFunc GL_SRC_ALPHA GL_ONE\n\t\tdepthFunc equal\n"
              "\t\trgbGen wave sin 0 1 0 1 // style 7\n\t\talphaGen const 0.5 // style 7\n\t\ttcGen lightmap\n"
              "\t\ttcMod transform 1 0 0 1 -0.25000 0.00000\n\t}\n");
    Entity world;
    world.set("_style3rgbGen", "wave square 0 1 0 2");
    EXPECT_EQ(styleRgbGen(world, 3), "wave square 0 1 0 2");
    EXPECT_EQ(styleRgbGen(world, 4), "wave noise 0.5 1 0 5.37");
    EXPECT_EQ(styleAlphaGen(world, 3), "");
}

// style_room: each styled spot's light is in its style's lightmap (the
// analytic spot value), the static lightmap has only the static light, and
// the floor's shader draws both styles in q3map2's stage order.
TEST(LightStyles, StyledSpotsLightTheirOwnLightmaps) {
    q3test::TempDir dir;
    const fs::path bsp = compiled(dir.path(), "style_room");
    auto r = light(bsp, {});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("light style 1: 1 lights"), std::string::npos) << r.output;
    const fs::path game = bsp.parent_path().parent_path();
    const std::string script = readText(game / "scripts" / "q3map2_style_room.shader");
    ASSERT_FALSE(script.empty());
    const Bsp b = readBsp(bsp);
    const glm::vec3 up(0, 0, 1);
    auto probe = [&](glm::vec3 p) {
        auto s = q3test::probeStyles(b, script, game, p, up);
        EXPECT_TRUE(s.has_value());
        return s.value_or(q3test::StyledProbe{});
    };
    const q3test::StyledProbe flicker = probe({-160, 0, 0}), blink = probe({160, 8, 0}), centre = probe({0, 0, 0});
    ASSERT_EQ(flicker.styles, (std::vector<int>{1, 2}));
    EXPECT_NEAR(flicker.values[0], spotValue(600, {-160, 0, 192}, {-160, 0, 0}), 2.0f);
    EXPECT_LE(flicker.values[1], 0.5f);
    EXPECT_NEAR(blink.values[1], spotValue(600, {160, 0, 192}, {160, 8, 0}), 2.0f);
    EXPECT_LE(blink.values[0], 0.5f);
    EXPECT_LE(centre.values[0] + centre.values[1], 0.5f);  // outside both cones
    // The static light only, under the spots as in the centre.
    EXPECT_NEAR(flicker.staticValue, q3test::expectedValue({"", {}, {}, "all", 0, "point", {300, 0, 0, 192}},
                                                           {-160, 0, 0}, up), 1.0f);
    // The stages: style 1 with q3map2's flicker, style 2 with worldspawn's wave.
    const std::string floorShader = b.shaders[size_t(b.surfaces[size_t(flicker.surface)].shaderNum)].nameString();
    EXPECT_EQ(floorShader.rfind("style_room/", 0), 0u) << floorShader;
    const std::vector<q3test::StyleStageText> stages = q3test::styleStagesOf(script, floorShader);
    ASSERT_EQ(stages.size(), 2u);
    EXPECT_EQ(stages[0].rgbGen, "wave noise 0.5 1 0 5.37");
    EXPECT_EQ(stages[1].rgbGen, "wave square 0 1 0 0.5");
    // The page with styled lightmaps is an image too, the same as lump 14's.
    const std::vector<uint8_t> tga = q3test::readFile(game / "maps" / "style_room" / "lm_0000.tga");
    ASSERT_EQ(tga.size(), 18u + size_t(b.lightmapPageBytes()));
    // TGA rows are stored bottom-up: compare a row.
    const size_t P = size_t(b.lightmapPageSize), row = 5;
    for (size_t x = 0; x < P; ++x)
        for (int c = 0; c < 3; ++c)
            ASSERT_EQ(tga[18 + ((P - 1 - row) * P + x) * 3 + size_t(2 - c)], b.lightmaps[(row * P + x) * 3 + size_t(c)]);
    // Surfaces the styled light does not reach keep their own shader.
    size_t custom = 0;
    for (const BspSurface& s : b.surfaces) custom += b.shaders[size_t(s.shaderNum)].nameString().rfind("style_room/", 0) == 0;
    EXPECT_EQ(custom, 1u);
}

// The static light of a map with styled lights is the static light of the
// map without them, bounced or not: a style's light and its bounce stay in
// that style's lightmaps.
TEST(LightStyles, StyledLightAndItsBounceNeverReachTheStaticLight) {
    q3test::TempDir dir;
    const std::string statics = lightEntity("0 0 192", 300, "");
    const std::string styled =
        lightEntity("-160 0 192", 600, "\"style\" \"1\"\n") + lightEntity("160 0 64", 800, "\"style\" \"2\"\n");
    const fs::path with = compiled(dir.path() / "a", "t", roomMap("", statics + styled));
    const fs::path without = compiled(dir.path() / "b", "t", roomMap("", statics));
    for (const char* options : {"-nocollapse", "-nocollapse -bounce 2"}) {
        const q3test::LitMap a = q3test::lightMap(with, options), b = q3test::lightMap(without, options);
        ASSERT_EQ(a.run.stores.size(), b.run.stores.size());
        for (size_t r = 0; r < a.run.stores.size(); ++r) ASSERT_EQ(a.run.stores[r].light, b.run.stores[r].light) << options;
        ASSERT_EQ(a.run.styles.size(), 2u);
        EXPECT_EQ(a.run.grid.size(), b.run.grid.size());
        for (size_t g = 0; g < a.run.grid.size(); ++g) ASSERT_EQ(a.run.grid[g].ambient, b.run.grid[g].ambient);
        // With bounce, style 2's light reaches the ceiling by bouncing only
        // (the point light is under it, 64 units up: the ceiling gets none directly).
        auto ceiling = q3test::probeLuxel(a.run, a.inputs.bsp, {160, 0, 256}, {0, 0, -1});
        ASSERT_TRUE(ceiling.has_value());
        const glm::vec3 bounced = a.run.styles[1].stores[ceiling->raw].light[ceiling->index];
        if (std::string(options).find("-bounce") != std::string::npos) {
            EXPECT_GT(bounced.x, 0.5f) << options;
        }
    }
}

// Five styles on one floor: the lowest three keep lightmaps, the fifth is
// left out with q3map2's warning; -nostyle keeps entity styles.
TEST(LightStyles, AtMostFourStylesASurface) {
    q3test::TempDir dir;
    std::string ents = lightEntity("0 0 192", 300, "");
    for (int s = 1; s <= 4; ++s)
        ents += lightEntity(format("%d 0 128", -200 + 100 * s), 200, format("\"style\" \"%d\"\n", s));
    const fs::path bsp = compiled(dir.path(), "t", roomMap("", ents));
    auto r = light(bsp, {"-nostyle"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("hit the per-surface style limit (4); style 4 is left out"), std::string::npos) << r.output;
    const std::string script = readText(bsp.parent_path().parent_path() / "scripts" / "q3map2_t.shader");
    const Bsp b = readBsp(bsp);
    auto floor = q3test::probeStyles(b, script, bsp.parent_path().parent_path(), {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(floor.has_value());
    EXPECT_EQ(floor->styles, (std::vector<int>{1, 2, 3}));
}

TEST(LightStyles, ShaderStylesAndNoStyle) {
    // A q3map_lightStyle panel: styled light; with -nostyle, static light.
    q3test::TempDir dir;
    const fs::path maps = q3test::makeSampleGame(dir.path());
    q3test::writeFile(maps.parent_path() / "scripts" / "styled.shader",
                      "textures/samples/styled_panel\n{\n\tq3map_surfacelight 2000\n\tq3map_lightStyle 5\n"
                      "\t{\n\t\tmap $lightmap\n\t}\n}\n");
    std::string map = readText(maps / "surface_light_room.map");
    map = std::regex_replace(map, std::regex("samples/panel"), "samples/styled_panel");
    const fs::path bsp = compiled(dir.path(), "p", map);
    const q3test::LitMap styled = q3test::lightMap(bsp, ""), flat = q3test::lightMap(bsp, "-nostyle");
    ASSERT_EQ(styled.run.styles.size(), 1u);
    EXPECT_EQ(styled.run.styles[0].style, 5);
    EXPECT_TRUE(flat.run.styles.empty());
    auto floorStyled = q3test::probeLuxel(styled.run, styled.inputs.bsp, {0, 0, 0}, {0, 0, 1});
    auto floorFlat = q3test::probeLuxel(flat.run, flat.inputs.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(floorStyled && floorFlat);
    const glm::vec3 inStyle = styled.run.styles[0].stores[floorStyled->raw].light[floorStyled->index];
    EXPECT_GT(floorFlat->value.x, 10.0f);
    EXPECT_NEAR(inStyle.x, floorFlat->value.x, floorFlat->value.x * 0.01f);
    EXPECT_LE(floorStyled->value.x, 0.01f);
}

TEST(LightStyles, ABadStyleIsRefusedAndTheBspKept) {
    q3test::TempDir dir;
    const fs::path bsp = compiled(dir.path(), "t", roomMap("", lightEntity("0 0 128", 300, "\"style\" \"300\"\n")));
    const std::vector<uint8_t> before = q3test::readFile(bsp);
    auto r = light(bsp, {});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("invalid light style 300"), std::string::npos) << r.output;
    EXPECT_EQ(q3test::readFile(bsp), before);
}

// The same map and options give the same files at 1 and 2 threads. A
// relight of the relit BSP (whose styled surfaces draw the custom shaders of
// the first run, put back to their own shaders as it is read) gives the
// same files again, but for the compile record in the entity lump.
TEST(LightStyles, ByteIdenticalAtAnyThreadCountAndOnRelight) {
    q3test::TempDir dir;
    const fs::path game = dir.path() / "baseq3";
    std::vector<std::vector<uint8_t>> outputs;
    Bsp relitOnce;
    auto lightAndRead = [&](const fs::path& bsp, const char* threads, std::vector<uint8_t>& files) {
        auto r = q3test::runCommand({Q3MAP2_BINARY, "-light", "-threads", threads, "-bounce", "2", "-hdr", bsp.string()});
        ASSERT_EQ(r.exitCode, 0) << r.output;
        for (const fs::path& p : {game / "scripts" / "q3map2_style_room.shader", game / "maps" / "style_room" / "lm_0000.tga",
                                  game / "maps" / "style_room" / "lm_0000.exr"}) {
            const std::vector<uint8_t> f = q3test::readFile(p);
            ASSERT_FALSE(f.empty()) << p;
            files.insert(files.end(), f.begin(), f.end());
        }
    };
    for (const char* threads : {"1", "2"}) {
        const fs::path bsp = compiled(dir.path(), "style_room");
        std::vector<uint8_t> all = {};
        lightAndRead(bsp, threads, all);
        const std::vector<uint8_t> b = q3test::readFile(bsp);
        all.insert(all.end(), b.begin(), b.end());
        outputs.push_back(std::move(all));
        relitOnce = readBsp(bsp);
    }
    EXPECT_TRUE(outputs[0] == outputs[1]);
    const fs::path bsp = game / "maps" / "style_room.bsp";
    std::vector<uint8_t> again;
    lightAndRead(bsp, "2", again);
    Bsp twice = readBsp(bsp);
    EXPECT_NE(twice.entityText(), relitOnce.entityText());  // "; -light ..." recorded once more
    EXPECT_EQ(twice.lightmaps, relitOnce.lightmaps);
    EXPECT_EQ(twice.lightGrid, relitOnce.lightGrid);
    ASSERT_EQ(twice.shaders.size(), relitOnce.shaders.size());
    for (size_t k = 0; k < twice.shaders.size(); ++k) EXPECT_EQ(twice.shaders[k].nameString(), relitOnce.shaders[k].nameString());
    ASSERT_EQ(twice.surfaces.size(), relitOnce.surfaces.size());
    for (size_t k = 0; k < twice.surfaces.size(); ++k) {
        EXPECT_EQ(twice.surfaces[k].shaderNum, relitOnce.surfaces[k].shaderNum);
        EXPECT_EQ(twice.surfaces[k].lightmapNum, relitOnce.surfaces[k].lightmapNum);
    }
    ASSERT_EQ(twice.drawVerts.size(), relitOnce.drawVerts.size());
    EXPECT_EQ(std::memcmp(twice.drawVerts.data(), relitOnce.drawVerts.data(), twice.drawVerts.size() * sizeof(BspDrawVert)), 0);
    std::vector<uint8_t> firstFiles(outputs[1].begin(), outputs[1].begin() + long(again.size()));
    EXPECT_TRUE(again == firstFiles);
}

// The Raven formats keep styles natively: the floor of style_room compiled
// for Jedi Academy has styles 0, 1 and 32 (the switchable light with a
// targetname, kept in the BSP with switch_style 2) in its lightmap and
// vertex slots,
// each styled slot's page and coordinates hold that style's spot, no
// custom shader or page image is written, and grid cells near the spots
// carry their styles.
TEST(LightStyles, RavenBspsKeepStylesInTheirSlots) {
    q3test::TempDir dir;
    const fs::path maps = dir.path() / "base" / "maps";
    fs::create_directories(maps);
    const fs::path game = q3test::makeSampleGame(dir.path() / "q3").parent_path();
    for (const char* d : {"scripts", "textures"}) fs::copy(game / d, maps.parent_path() / d, fs::copy_options::recursive);
    fs::copy_file(q3test::sampleMapsDir() / "style_room.map", maps / "style_room.map");
    auto b = q3test::runCommand({Q3MAP2_BINARY, "-game", "ja", "-bsp", (maps / "style_room.map").string()});
    ASSERT_EQ(b.exitCode, 0) << b.output;
    const fs::path bspPath = maps / "style_room.bsp";
    auto r = q3test::runCommand({Q3MAP2_BINARY, "-game", "ja", "-light", "-fs_basepath", dir.path().string(), bspPath.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_FALSE(fs::exists(maps.parent_path() / "scripts" / "q3map2_style_room.shader"));
    EXPECT_FALSE(fs::exists(maps / "style_room" / "lm_0000.tga"));
    const Bsp bsp = readBsp(bspPath);
    ASSERT_TRUE(isRaven(bsp.format));
    auto p = q3test::probeLightmap(bsp, {-160, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(p.has_value());
    const BspSurface& s = bsp.surfaces[size_t(p->surface)];
    const RavenSurface& rs = bsp.raven.surfaces[size_t(p->surface)];
    EXPECT_EQ(std::vector<int>(rs.lightmapStyles, rs.lightmapStyles + 4), (std::vector<int>{0, 1, 32, 255}));
    EXPECT_EQ(std::vector<int>(rs.vertexStyles, rs.vertexStyles + 4), (std::vector<int>{0, 1, 32, 255}));
    CaptureLog log;
    const std::vector<Entity> ents = parseEntities(bsp.entityText(), "bsp", log);
    size_t switchable = 0;
    for (const Entity& e : ents)
        if (e.value("targetname") == "switch1") {
            ++switchable;
            EXPECT_EQ(e.value("style"), "32");
            EXPECT_EQ(e.value("switch_style"), "2");
        }
    EXPECT_EQ(switchable, 1u);
    // Slot k's coordinates are slot 0's moved by the same offset at every vertex.
    const BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert)];
    const RavenVertex& rv = bsp.raven.verts[size_t(s.firstVert)];
    auto styled = [&](int slot, glm::vec3 at) {
        auto q = q3test::probeLightmap(bsp, at, {0, 0, 1});
        const float ds = rv.lightmap[slot - 1][0] - dv.lightmap[0], dt = rv.lightmap[slot - 1][1] - dv.lightmap[1];
        const glm::vec3 c = q3test::samplePageBytes(bsp.lightmaps.data() + size_t(rs.lightmapNum[slot - 1]) * bsp.lightmapPageBytes(),
                                                    bsp.lightmapPageSize, q->st[0] + ds, q->st[1] + dt);
        return (c.x + c.y + c.z) / 3.0f;
    };
    EXPECT_NEAR(styled(1, {-160, 0, 0}), spotValue(600, {-160, 0, 192}, {-160, 0, 0}), 2.0f);
    EXPECT_LE(styled(2, {-160, 0, 0}), 0.5f);
    EXPECT_NEAR(styled(2, {160, 0, 0}), spotValue(600, {160, 0, 192}, {160, 0, 0}), 2.0f);
    size_t style1Cells = 0, style2Cells = 0;
    for (const RavenGridPoint& g : bsp.raven.grid) {
        style1Cells += g.styles[1] == 1;
        style2Cells += g.styles[1] == 32 || g.styles[2] == 32;
    }
    EXPECT_GT(style1Cells, 0u);
    EXPECT_GT(style2Cells, 0u);
}
