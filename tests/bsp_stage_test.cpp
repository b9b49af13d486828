// The simple BSP stage: .map parsing, texture projection, CSG of hidden
// faces, the outside of sealed maps, the tree, OBJ models, the .srf, and
// the command line a mapper's build menu uses.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "bsp.h"
#include "bsp/bsp_file.h"
#include "bsp/bsp_tree.h"
#include "bsp/srf_file.h"
#include "bsp_texture.h"
#include "command_line.h"
#include "common/strings.h"
#include "map/map_file.h"
#include "model/model_file.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

// A classic brush side through p with outward normal n (axial only here).
std::string side(glm::dvec3 n, glm::dvec3 p, const std::string& tex) {
    glm::dvec3 a = std::fabs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    a = glm::cross(a, n);
    glm::dvec3 b = glm::cross(n, a);
    glm::dvec3 p0 = p + a * 64.0, p2 = p + b * 64.0;
    return format("( %g %g %g ) ( %g %g %g ) ( %g %g %g ) %s 0 0 0 0.5 0.5 0 0 0\n", p0.x, p0.y, p0.z, p.x, p.y,
                  p.z, p2.x, p2.y, p2.z, tex.c_str());
}

std::string boxBrush(glm::dvec3 mn, glm::dvec3 mx, const std::string& tex) {
    std::string s = "{\n";
    for (int k = 0; k < 6; ++k) {
        glm::dvec3 n(0);
        n[k / 2] = k % 2 ? 1 : -1;
        s += side(n, k % 2 ? mx : mn, tex);
    }
    return s + "}\n";
}

// A sealed 512 x 512 x 256 room of six brushes, plus `extra` world text and entities.
std::string roomMap(const std::string& extraBrushes = "", const std::string& entities = "") {
    std::string s = "{\n\"classname\" \"worldspawn\"\n";
    s += boxBrush({-272, -272, -16}, {-256, 272, 272}, "test/wall");
    s += boxBrush({256, -272, -16}, {272, 272, 272}, "test/wall");
    s += boxBrush({-256, -272, -16}, {256, -256, 272}, "test/wall");
    s += boxBrush({-256, 256, -16}, {256, 272, 272}, "test/wall");
    s += boxBrush({-256, -256, -16}, {256, 256, 0}, "test/floor");
    s += boxBrush({-256, -256, 256}, {256, 256, 272}, "test/wall");
    s += extraBrushes + "}\n";
    s += "{\n\"classname\" \"info_player_deathmatch\"\n\"origin\" \"0 0 32\"\n}\n" + entities;
    return s;
}

struct Compiled {
    q3test::TempDir dir;
    fs::path map;
    BspStageResult result;
    CaptureLog log;
};

std::unique_ptr<Compiled> compile(const std::string& text, const std::string& shaders = "") {
    auto c = std::make_unique<Compiled>();
    fs::path maps = c->dir.path() / "baseq3" / "maps";
    fs::create_directories(maps);
    if (!shaders.empty()) q3test::writeFile(c->dir.path() / "baseq3" / "scripts" / "test.shader", shaders);
    c->map = maps / "t.map";
    q3test::writeFile(c->map, text);
    CommonOptions common;
    c->result = compileMap(c->map, {}, common, c->log);
    return c;
}

size_t surfacesWithShader(const Bsp& b, const std::string& name) {
    size_t n = 0;
    for (const BspSurface& s : b.surfaces) n += name == b.shaders[size_t(s.shaderNum)].name;
    return n;
}

}  // namespace

TEST(MapFile, ParsesEntitiesBrushesAndPatchesInFileOrder) {
    std::string text = "// comment\n{\n\"classname\" \"worldspawn\"\n\"message\" \"hi there\"\n" +
                       boxBrush({0, 0, 0}, {64, 64, 64}, "base/wall") +
                       "{\npatchDef2\n{\nbase/curve\n( 3 3 0 0 0 )\n(\n"
                       "( ( 0 0 0 0 0 ) ( 0 10 0 0 1 ) ( 0 20 0 0 2 ) )\n"
                       "( ( 5 0 1 1 0 ) ( 5 10 1 1 1 ) ( 5 20 1 1 2 ) )\n"
                       "( ( 10 0 2 2 0 ) ( 10 10 2 2 1 ) ( 10 20 2 2 2 ) )\n)\n}\n}\n}\n"
                       "{\n\"classname\" \"light\"\n\"origin\" \"1 2 3\"\n}\n";
    MapFile m = parseMap(text, "t.map");
    ASSERT_EQ(m.entities.size(), 2u);
    EXPECT_EQ(m.entities[0].value("message"), "hi there");
    ASSERT_EQ(m.entities[0].brushes.size(), 1u);
    ASSERT_EQ(m.entities[0].brushes[0].sides.size(), 6u);
    EXPECT_EQ(m.entities[0].brushes[0].sides[0].shader, "textures/base/wall");
    glm::dvec3 n;
    double d;
    ASSERT_TRUE(sidePlane(m.entities[0].brushes[0].sides[1], n, d));  // +x side
    EXPECT_NEAR(n.x, 1, 1e-12);
    EXPECT_NEAR(d, 64, 1e-9);
    ASSERT_EQ(m.entities[0].patches.size(), 1u);
    const MapPatch& p = m.entities[0].patches[0];
    EXPECT_EQ(p.shader, "textures/base/curve");
    // Each parenthesised line is one column: point (row r, column c) is the
    // r-th point of the c-th line.
    EXPECT_EQ(p.points[1].xyz, glm::dvec3(5, 0, 1));   // row 0, column 1
    EXPECT_EQ(p.points[3].xyz, glm::dvec3(0, 10, 0));  // row 1, column 0
    EXPECT_EQ(m.entities[1].classname(), "light");
}

TEST(MapFile, ErrorsNameTheFileAndLine) {
    try {
        parseMap("{\n\"classname\" \"worldspawn\"\n{\n( 0 0 0 ) ( 1 0 0 ) ( x 1 0 ) t 0 0 0 1 1\n}\n}\n", "bad.map");
        FAIL() << "no error";
    } catch (const MapError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.map:4"), std::string::npos) << e.what();
    }
    try {
        parseMap("{\n\"classname\" \"worldspawn\"\n{\nbrushDef\n{\n}\n}\n}\n", "bp.map");
        FAIL() << "no error";
    } catch (const MapError& e) {
        EXPECT_NE(std::string(e.what()).find("brushDef"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parseMap("{\n\"classname\" \"worldspawn\"\n", "cut.map"), MapError);
    EXPECT_THROW(parseMap("{\n\"classname\" \"light\"\n}\n", "nows.map"), MapError);
}

TEST(TextureProjection, FollowsTheAxisPlaneRotationScaleAndShift) {
    MapBrushSide s;
    s.scale[0] = s.scale[1] = 0.5;
    // Floor: s along +x, t along -y, 2 texels a unit at scale 0.5.
    TextureVecs tv = quakeTextureVecs({0, 0, 1}, s);
    float st[2];
    tv.st({32, 16, 0}, 64, 64, st);
    EXPECT_FLOAT_EQ(st[0], 1.0f);
    EXPECT_FLOAT_EQ(st[1], -0.5f);
    // Wall facing +x: s along +y, t along -z.
    tv = quakeTextureVecs({1, 0, 0}, s);
    tv.st({0, 64, 32}, 128, 64, st);
    EXPECT_FLOAT_EQ(st[0], 1.0f);
    EXPECT_FLOAT_EQ(st[1], -1.0f);
    // Rotation by 90 degrees on the floor turns s onto +y and t onto +x;
    // shift moves by texels.
    s.rotate = 90;
    s.shift[0] = 16;
    tv = quakeTextureVecs({0, 0, 1}, s);
    tv.st({0, 32, 0}, 64, 64, st);
    EXPECT_FLOAT_EQ(st[0], (2.0f * 32 + 16) / 64);
    EXPECT_FLOAT_EQ(st[1], 0.0f);
}

TEST(BspStage, HidesFacesBetweenBrushesAndTheOutsideOfASealedMap) {
    // A box on the floor: its bottom face is hidden by the floor, its
    // other five are drawn; the floor is cut around it.
    auto c = compile(roomMap(boxBrush({-32, -32, 0}, {32, 32, 64}, "test/box")));
    const Bsp& b = c->result.bsp;
    EXPECT_EQ(surfacesWithShader(b, "textures/test/box"), 5u);
    // The room's 6 inner faces, the floor cut into 4 pieces around the box:
    // every outer face of the room's shell looks into the void and is gone.
    EXPECT_EQ(surfacesWithShader(b, "textures/test/floor"), 4u);
    EXPECT_EQ(surfacesWithShader(b, "textures/test/wall"), 5u);
    EXPECT_FALSE(c->result.leaked);
    EXPECT_GT(c->result.outsidePieces, 0u);
    // Drawn faces wind clockwise seen from the front, as q3map2's do.
    for (const BspSurface& s : b.surfaces) {
        const BspDrawVert* v = &b.drawVerts[size_t(s.firstVert)];
        const int32_t* ix = &b.drawIndexes[size_t(s.firstIndex)];
        glm::vec3 p0(v[ix[0]].xyz.x, v[ix[0]].xyz.y, v[ix[0]].xyz.z), p1(v[ix[1]].xyz.x, v[ix[1]].xyz.y, v[ix[1]].xyz.z),
            p2(v[ix[2]].xyz.x, v[ix[2]].xyz.y, v[ix[2]].xyz.z);
        glm::vec3 n(s.lightmapVecs[2].x, s.lightmapVecs[2].y, s.lightmapVecs[2].z);
        EXPECT_LT(glm::dot(glm::cross(p1 - p0, p2 - p0), n), 0.0f);
    }
}

TEST(BspStage, TreeSeparatesSolidFromEmptySpace) {
    auto c = compile(roomMap(boxBrush({-32, -32, 0}, {32, 32, 64}, "test/box")));
    const Bsp& b = c->result.bsp;
    BspTree tree(b);
    auto clusterAt = [&](float x, float y, float z) {
        float p[3] = {x, y, z};
        return b.leafs[size_t(tree.leafForPoint(p))].cluster;
    };
    EXPECT_GE(clusterAt(100, 100, 100), 0);   // in the room
    EXPECT_EQ(clusterAt(0, 0, 32), -1);       // inside the box
    EXPECT_EQ(clusterAt(0, 0, -8), -1);       // inside the floor
    EXPECT_EQ(clusterAt(-264, 0, 100), -1);   // inside a wall
    EXPECT_GE(clusterAt(100, -100, 1), 0);
}

TEST(BspStage, ALeakKeepsEveryFaceAndIsReported) {
    // No ceiling: the player start sees the void.
    std::string text = "{\n\"classname\" \"worldspawn\"\n" + boxBrush({-256, -256, -16}, {256, 256, 0}, "test/floor") +
                       "}\n{\n\"classname\" \"info_player_deathmatch\"\n\"origin\" \"0 0 32\"\n}\n";
    auto c = compile(text);
    EXPECT_TRUE(c->result.leaked);
    EXPECT_EQ(c->result.bsp.surfaces.size(), 6u);
    EXPECT_TRUE(c->log.contains("leak"));
}

TEST(BspStage, WithoutPointEntitiesEveryFaceIsKept) {
    std::string text = "{\n\"classname\" \"worldspawn\"\n" + boxBrush({-256, -256, -16}, {256, 256, 0}, "test/floor") + "}\n";
    auto c = compile(text);
    EXPECT_EQ(c->result.bsp.surfaces.size(), 6u);
    EXPECT_TRUE(c->log.contains("no point entities"));
}

TEST(BspStage, BrushEntitiesBecomeInlineModelsAndLightsStayInTheMap) {
    std::string ents = "{\n\"classname\" \"func_door\"\n" + boxBrush({0, 0, 0}, {32, 32, 32}, "test/door") +
                       "}\n{\n\"classname\" \"func_group\"\n" + boxBrush({100, 100, 0}, {132, 132, 32}, "test/grp") +
                       "}\n{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n}\n";
    auto c = compile(roomMap("", ents));
    const Bsp& b = c->result.bsp;
    ASSERT_EQ(b.models.size(), 2u);
    EXPECT_EQ(b.models[1].numBrushes, 1);
    EXPECT_EQ(b.models[1].numSurfaces, 6);
    EXPECT_FLOAT_EQ(b.models[1].maxs.x, 32.0f);
    // The func_group's brush joined the world; its bottom is hidden by the floor.
    EXPECT_EQ(surfacesWithShader(b, "textures/test/grp"), 5u);
    std::string ent = b.entityText();
    EXPECT_NE(ent.find("\"model\" \"*1\""), std::string::npos);
    EXPECT_EQ(ent.find("func_group"), std::string::npos);
    EXPECT_EQ(ent.find("\"light\""), std::string::npos);
}

TEST(BspStage, PatchesKeepTheirControlGridAndBounds) {
    std::string patch =
        "{\npatchDef2\n{\ntest/curve\n( 3 3 0 0 0 )\n(\n"
        "( ( -64 -64 0 0 0 ) ( -64 0 0 0 0.5 ) ( -64 64 0 0 1 ) )\n"
        "( ( 0 -64 128 0.5 0 ) ( 0 0 128 0.5 0.5 ) ( 0 64 128 0.5 1 ) )\n"
        "( ( 64 -64 0 1 0 ) ( 64 0 0 1 0.5 ) ( 64 64 0 1 1 ) )\n)\n}\n}\n";
    auto c = compile(roomMap(patch));
    const Bsp& b = c->result.bsp;
    const BspSurface* ps = nullptr;
    for (const BspSurface& s : b.surfaces)
        if (s.surfaceType == SurfacePatch) ps = &s;
    ASSERT_NE(ps, nullptr);
    EXPECT_EQ(ps->patchWidth, 3);
    EXPECT_EQ(ps->patchHeight, 3);
    EXPECT_EQ(ps->numVerts, 9);
    EXPECT_EQ(ps->numIndexes, 0);
    EXPECT_FLOAT_EQ(ps->lightmapVecs[0].x, -64.0f);  // bounds the engine reads
    EXPECT_FLOAT_EQ(ps->lightmapVecs[1].z, 128.0f);
    // The crown's normal points up (outside of the arch).
    EXPECT_GT(b.drawVerts[size_t(ps->firstVert + 4)].normal.z, 0.99f);
}

namespace {
std::vector<uint8_t> bytesOf(const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); }
}  // namespace

TEST(ModelFile, ReadsObjFacesIntoTrianglesByMaterial) {
    Model m = loadModel(bytesOf("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nusemtl a\nf 1/1 2/2 3/2 4/1\n"
                                "usemtl b\nf -1 -2 -3\n"),
                        "m.obj");
    ASSERT_EQ(m.surfaces.size(), 2u);
    const ModelSurface& a = m.surfaces[0].material == "a" ? m.surfaces[0] : m.surfaces[1];
    const ModelSurface& b = m.surfaces[0].material == "a" ? m.surfaces[1] : m.surfaces[0];
    EXPECT_EQ(a.material, "a");
    EXPECT_EQ(b.material, "b");
    EXPECT_EQ(a.indexes.size(), 6u);
    // The quad's corner with vt 1 1 has t flipped to 1 - 1 = 0.
    bool sawFlipped = false;
    for (const ModelVertex& v : a.verts)
        if (v.xyz == glm::vec3(1, 0, 0)) sawFlipped = v.st.y == 0.0f && v.st.x == 1.0f;
    EXPECT_TRUE(sawFlipped);
    EXPECT_EQ(b.indexes.size(), 3u);
    EXPECT_THROW(loadModel(bytesOf("v 0 0 0\nf 1 2 3\n"), "bad.obj"), ModelError);
    EXPECT_THROW(loadModel(bytesOf("not a model at all"), "bad.md3"), ModelError);
    EXPECT_THROW(loadModel({}, "empty.obj"), ModelError);
}

TEST(SrfFile, WrittenTextReadsBack) {
    SurfaceExtras e;
    e.defaults.sampleSize = 16;
    SurfaceExtra s = e.defaults;
    s.shader = "textures/a/b";
    s.sampleSize = 8;
    s.castShadows = 0;
    s.longestCurve = 123.5f;
    s.lightmapAxis = {0, 0, -1};
    e.surfaces = {s, e.defaults};
    e.surfaces[1].shader = "textures/c";
    CaptureLog log;
    SurfaceExtras r = parseSrf(formatSrf(e, "test"), "t.srf", log);
    ASSERT_EQ(r.surfaces.size(), 2u);
    EXPECT_EQ(r.surfaces[0].shader, "textures/a/b");
    EXPECT_EQ(r.surfaces[0].sampleSize, 8);
    EXPECT_EQ(r.surfaces[0].castShadows, 0);
    EXPECT_FLOAT_EQ(r.surfaces[0].longestCurve, 123.5f);
    EXPECT_FLOAT_EQ(r.surfaces[0].lightmapAxis.z, -1.0f);
    EXPECT_EQ(r.surfaces[1].sampleSize, 16);
    EXPECT_EQ(r.surfaces[1].castShadows, 1);
    EXPECT_EQ(log.count(LogLevel::Warning), 0u);
}

TEST(BspCommandLine, BuildMenuFormsReachTheBspStage) {
    CommandLine a = parseCommandLine({"-fs_basepath", "/q3", "-meta", "-samplesize", "8", "maps/x.map"});
    EXPECT_EQ(a.stage, Stage::Upstream);
    EXPECT_EQ(a.stageName, "-bsp");
    ASSERT_EQ(a.files.size(), 1u);
    EXPECT_EQ(a.files[0], "maps/x.map");
    BspParseResult p = parseBspOptions(a.stageArgs);
    EXPECT_TRUE(p.errors.empty());
    EXPECT_EQ(p.options.sampleSize, 8);
    EXPECT_EQ(p.notes.size(), 1u);  // -meta
    // Unknown options are named and skipped, as q3map2 does.
    BspParseResult bad = parseBspOptions({"-metta", "-samplesize", "x"});
    ASSERT_EQ(bad.warnings.size(), 1u);
    EXPECT_NE(bad.warnings[0].find("unknown bsp option \"-metta\" ignored (did you mean -meta?)"), std::string::npos);
    ASSERT_EQ(bad.errors.size(), 1u);
    EXPECT_NE(bad.errors[0].find("-samplesize"), std::string::npos);
}

TEST(BspCommandLine, ABadMapFailsWithItsLineAndWritesNothing) {
    q3test::TempDir t;
    fs::path map = t.path() / "broken.map";
    q3test::writeFile(map, "{\n\"classname\" \"worldspawn\"\n{\n( 0 0 0 ) ( 1 0 0\n");
    auto r = q3test::runCommand({Q3MAP2_BINARY, "-bsp", map.string()}, {{"Q3MAP2_UPSTREAM", ""}});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("broken.map:"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(t.path() / "broken.bsp"));
    auto missing = q3test::runCommand({Q3MAP2_BINARY, "-bsp", (t.path() / "nothere.map").string()});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("nothere.map"), std::string::npos);
}
