// Rules of q3map2's that decide how shipped maps light, one small map each:
// each test lights a room built in code the way the rule says q3map2 lights
// it, with a control that differs only in what the rule is about.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/test_support.h"
#include "bsp/bsp_file.h"
#include "bsp/bsp_tree.h"
#include "bsp/srf_file.h"
#include "common/safe_file.h"
#include "light_sources.h"
#include "surface_settings.h"

using namespace q3;
using namespace q3test;

namespace {

// A lightmapped wall shader, and a light entity at `origin` ("x y z").
constexpr const char* kWallShader = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";
std::string pointLight(const char* origin, int value) {
    return std::string("{\n\"classname\" \"light\"\n\"origin\" \"") + origin + "\"\n\"light\" \"" +
           std::to_string(value) + "\"\n}\n";
}

std::vector<glm::vec3> square(glm::vec3 centre, float half) {
    return {centre + glm::vec3(-half, -half, 0), centre + glm::vec3(half, -half, 0), centre + glm::vec3(half, half, 0),
            centre + glm::vec3(-half, half, 0)};
}

// A 3x3 patch over the square (x0, y0) - (x1, y1) at height z, its middle
// control row and column raised by `bulge` (0: flat), normals `normal` (all
// control points alike when given, else the bezier surface's), written with
// `plane` as its lightmap plane (zero: none, as for a curved patch).
BspSurface patchSurface(Bsp& b, float x0, float y0, float x1, float y1, float z, float bulge, glm::vec3 plane) {
    BspSurface s{};
    s.shaderNum = b.surfaces[0].shaderNum;
    s.fogNum = -1;
    s.surfaceType = SurfacePatch;
    s.firstVert = int(b.drawVerts.size());
    s.patchWidth = 3;
    s.patchHeight = 3;
    s.lightmapNum = 0;
    s.lightmapVecs[2] = {plane.x, plane.y, plane.z};
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            BspDrawVert dv{};
            const float h = (x == 1 || y == 1) ? bulge : 0.0f;
            dv.xyz = {x0 + (x1 - x0) * 0.5f * float(x), y0 + (y1 - y0) * 0.5f * float(y), z + h};
            // Normals leaning out from the middle as a bump's do, by at most
            // about 45 degrees when bulging.
            const float lean = bulge != 0 ? 1.0f : 0.0f;
            dv.normal = {lean * float(x - 1) * 0.7f, lean * float(y - 1) * 0.7f, 1};
            const float l = std::sqrt(dv.normal.x * dv.normal.x + dv.normal.y * dv.normal.y + 1);
            dv.normal = {dv.normal.x / l, dv.normal.y / l, 1 / l};
            dv.st[0] = float(x) * 0.5f;
            dv.st[1] = float(y) * 0.5f;
            for (int k = 0; k < 4; ++k) dv.color[k] = 255;
            b.drawVerts.push_back(dv);
        }
    s.numVerts = 9;
    return s;
}

// Writes the .srf q3map2's BSP stage would write beside `bsp`, every
// surface's lightmap axis left to the light stage (zero) but for those in
// `axes`.
void writeSrf(const std::filesystem::path& bsp, const Bsp& b, const std::vector<std::pair<size_t, Vec3f>>& axes) {
    SurfaceExtras x;
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        SurfaceExtra e = x.defaults;
        e.shader = b.shaders[size_t(b.surfaces[i].shaderNum)].nameString();
        for (const auto& [si, axis] : axes)
            if (si == i) e.lightmapAxis = axis;
        x.surfaces.push_back(e);
    }
    const std::string text = formatSrf(x, "test");
    std::filesystem::path srf = bsp;
    srf.replace_extension(".srf");
    writeFileAtomic(srf, std::vector<uint8_t>(text.begin(), text.end()));
}

}  // namespace

// A lone CR does not end a line for q3map2, and q3map2 ignores the tokens
// after a directive's arguments: a surface light written after a surfaceparm
// with only a CR between them (OpenArena's dm17_jpad) lights nothing.
TEST(Q3map2Rules, ASurfaceLightAfterALoneCarriageReturnOnASurfaceparmLineIsNotRead) {
    const char* walls = kWallShader;
    for (bool loneCR : {true, false}) {
        TempDir t;
        writeShaders(t.path(), std::string(walls) + "textures/test/pad\n{\n\tsurfaceparm nomarks" +
                                   (loneCR ? "\r" : "\n") + "\tq3map_surfacelight 2000\n\tq3map_lightRGB 1 1 1\n}\n");
        BoxMap m;
        m.polygons.push_back({square({0, 0, 200}, 32), {0, 0, -1}, "textures/test/pad"});
        LitMap lit = lightMap(m.write(t.path(), loneCR ? "cr" : "lf"), "-fast");
        auto floor = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(floor.has_value());
        if (loneCR) {
            EXPECT_EQ(floor->value.x, 0.0f) << "the surface light shares a line with surfaceparm nomarks";
        } else {
            // The control: on its own line the light is read (a 64-unit square
            // 200 units up, so roughly 2000 * 3 * 0.25 * F with F about 0.03).
            EXPECT_GT(floor->value.x, 20.0f);
        }
    }
}

// q3map2 leaves out of its shadow casters every surface whose shader lump
// entry the BSP stage flagged nodraw, whatever the script says (the
// collision-only copies of patches that -patchmeta keeps, flags 0xc80, cast
// no second shadow under -patchshadows), and every translucent one: trans,
// and the liquids (water, slime, lava) even without trans; a fog volume's
// surface without trans is opaque to it.
TEST(Q3map2Rules, WhichSurfacesCastShadows) {
    struct Case {
        const char* parms;  // the slab's surfaceparms
        bool nodrawInBsp;
        bool casts;
    };
    const Case cases[] = {{"", true, false},          {"", false, true},
                          {"\tsurfaceparm lava\n", false, false}, {"\tsurfaceparm water\n", false, false},
                          {"\tsurfaceparm fog\n", false, true},   {"\tsurfaceparm fog\n\tsurfaceparm trans\n", false, false}};
    for (const Case& c : cases) {
        TempDir t;
        writeShaders(t.path(), std::string(kWallShader) + "textures/test/slab\n{\n" +
                                   c.parms + "\t{\n\t\tmap $lightmap\n\t}\n}\n");
        BoxMap m;
        m.entities = pointLight("0 0 200", 300);
        m.polygons.push_back({square({0, 0, 100}, 48), {0, 0, 1}, "textures/test/slab"});
        Bsp b = m.build();
        for (BspShader& s : b.shaders)
            if (c.nodrawInBsp && s.nameString() == "textures/test/slab") s.surfaceFlags |= flags::SurfNoDraw | flags::SurfNoLightmap;
        std::filesystem::path path = t.path() / "baseq3" / "maps" / "slab.bsp";
        writeFile(path, serializeBsp(b));
        LitMap lit = lightMap(path, "-fast");
        auto under = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(under.has_value());
        const float open = 300.0f * 7500.0f / (200.0f * 200.0f);  // inverse square, straight down
        if (c.casts)
            EXPECT_EQ(under->value.x, 0.0f) << "slab \"" << c.parms << "\" shadows the floor under it";
        else
            EXPECT_NEAR(under->value.x, open, 0.02f * open) << "slab \"" << c.parms << "\" casts no shadow";
    }
}

// A sun's rays reach only the sky surfaces of the shader that declares it
// (upstream q3map2 since 2025; -onesky is the older rule, under which the
// OpenArena maps were lit: every sky lets every sun through). Sky A over
// the room with sun A (straight down), sky B on a wall with sun B (60
// degrees up from +x): the floor gets sun A alone, 100; with -onesky sun B
// too, 100 (1 + sin 60), as when sky A declares both suns.
TEST(Q3map2Rules, ASunShinesThroughItsOwnSkyUnlessOneSky) {
    const std::string walls = kWallShader;
    auto sky = [](const char* name, const char* suns) {
        return std::string(name) + "\n{\n\tsurfaceparm sky\n\tsurfaceparm noimpact\n\tsurfaceparm nolightmap\n" + suns +
               "\tq3map_lightRGB 1 1 1\n}\n";
    };
    const char* sunA = "\tq3map_sun 1 1 1 100 0 90\n";   // straight down
    const char* sunB = "\tq3map_sun 1 1 1 100 0 60\n";   // from +x, 60 degrees up
    float floorLight[3] = {0, 0, 0};
    for (int run = 0; run < 3; ++run) {
        const bool twoSkies = run > 0;
        TempDir t;
        writeShaders(t.path(), walls + sky("textures/test/skya", twoSkies ? sunA : (std::string(sunA) + sunB).c_str()) +
                                   sky("textures/test/skyb", twoSkies ? sunB : ""));
        BoxMap m;
        m.ceilingShader = "textures/test/skya";
        m.polygons.push_back({{{-255, -32, 32}, {-255, 32, 32}, {-255, 32, 96}, {-255, -32, 96}},
                              {1, 0, 0},
                              "textures/test/skyb"});
        LitMap lit = lightMap(m.write(t.path(), twoSkies ? "two" : "one"), run == 2 ? "-fast -onesky" : "-fast");
        auto p = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        floorLight[run] = p->value.x;
    }
    EXPECT_NEAR(floorLight[0], 100.0f * (1.0f + std::sin(60.0f * 3.14159265f / 180.0f)), 2.0f);
    EXPECT_NEAR(floorLight[1], 100.0f, 1.0f) << "sun B only through sky B";
    EXPECT_NEAR(floorLight[2], floorLight[0], 0.01f * floorLight[0]) << "-onesky: sun B through sky A";
}

// q3map2 turns a sun's degrees into its direction in double precision: a
// sun straight down is (6e-17, 0, 1), where single precision gives
// (-4.4e-8, 0, 1), a tilt that sends a ray grazing a wall's plane (a luxel
// on the corner where a floor meets a wall under an overhang) to the other
// side of it. Both directions of the script are taken that way.
TEST(Q3map2Rules, ASunsDirectionIsTakenFromItsDegreesInDoublePrecision) {
    TempDir t;
    writeShaders(t.path(), std::string(kWallShader) +
                           "textures/test/sky\n{\n\tsurfaceparm sky\n\tsurfaceparm nolightmap\n"
                           "\tq3map_sun 1 1 1 100 360 90\n\tq3map_sun 1 1 1 100 135 30\n}\n");
    BoxMap m;
    m.ceilingShader = "textures/test/sky";
    LitMap lit = lightMap(m.write(t.path(), "suns"), "-fast");
    Log log;
    std::vector<glm::vec3> suns;
    for (const Light& l : createSurfaceLights(lit.inputs, SourceSettings{}, false, log))
        if (l.type == LightType::Sun) suns.push_back(l.normal);
    ASSERT_EQ(suns.size(), 2u);
    const double pi = 3.14159265358979323846;
    const double want[2][3] = {{std::cos(2 * pi) * std::cos(pi / 2), std::sin(2 * pi) * std::cos(pi / 2), 1},
                               {std::cos(0.75 * pi) * std::cos(pi / 6), std::sin(0.75 * pi) * std::cos(pi / 6),
                                std::sin(pi / 6)}};
    for (int k = 0; k < 2; ++k)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(suns[size_t(k)][c], float(want[k][c])) << "sun " << k << " axis " << c;
    EXPECT_GT(suns[0].x, 0.0f) << "straight down leans to +x by 6e-17, as in q3map2";
}

// A planar surface's luxel sample sits on the plane pushed one unit along
// the lightmap's projection axis (z for a 45 degree slope, ties going to z),
// not along the normal: 0.707 units off the slope.
TEST(Q3map2Rules, APlanarLuxelIsPushedOffItsPlaneAlongTheProjectionAxis) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    const float s = 0.70710678f;
    m.polygons.push_back({{{0, -32, 100}, {64, -32, 36}, {64, 32, 36}, {0, 32, 100}}, {s, 0, s}, "textures/test/wall"});
    LitMap lit = lightMap(m.write(t.path(), "slope"), "-fast");
    auto p = probeLuxel(lit.run, lit.run.bsp, {32, 0, 68}, {s, 0, s});
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->origin.x + p->origin.z - 100.0f, 1.0f, 0.01f) << "one unit up, not one unit along the normal";
    EXPECT_NEAR(p->origin.z - (100.0f - p->origin.x), 1.0f, 0.01f);
}

// With -dark q3map2 leaves a luxel whose sample is in solid dark instead of
// nudging it out, and fills the ring of luxels beyond a surface's edge only
// from neighbours whose samples are out of solid. A floor luxel a quarter of
// a luxel inside a block is lit only without -dark; a thin strip standing
// half sunk in the floor (oa_ctf2's jump pads' sides) gets no light with
// -dark at all.
TEST(Q3map2Rules, WithDarkALuxelInSolidStaysDarkAndTheRingBeyondIsFedOnlyFromOpenLuxels) {
    for (bool dark : {true, false}) {
        TempDir t;
        writeShaders(t.path(), std::string(kWallShader) +
                               "textures/test/strip\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
        BoxMap m;
        m.entities = pointLight("0 -100 100", 300);
        // A block whose face is 4 units short of the floor luxel centred at x = 112.
        m.solids.push_back({{108, -64, 0}, {200, 64, 64}, "textures/test/wall", false});
        // A strip 64 wide, 4 tall, 2 of them under the floor, facing -y.
        m.polygons.push_back({{{-128, -40, -2}, {-64, -40, -2}, {-64, -40, 2}, {-128, -40, 2}}, {0, -1, 0},
                              "textures/test/strip"});
        LitMap lit = lightMap(m.write(t.path(), dark ? "dark" : "light"), dark ? "-fast -dark" : "-fast");
        auto edge = probeLuxel(lit.run, lit.run.bsp, {112, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(edge.has_value());
        // The strip's lightmap: the brightest of its luxels.
        float strip = -1;
        const Bsp& b = lit.run.bsp;
        for (size_t i = 0; i < b.surfaces.size(); ++i) {
            if (b.shaders[size_t(b.surfaces[i].shaderNum)].nameString() != "textures/test/strip") continue;
            int r = lit.run.layout.surfaceRaw[i];
            ASSERT_GE(r, 0);
            for (const glm::vec3& v : lit.run.stores[size_t(r)].light) strip = std::max(strip, v.x);
        }
        ASSERT_GE(strip, 0.0f);
        // The lit floor luxel nearest to x = 112: with -dark the one at 96
        // (112's sample stays in the block), without it 112's own, nudged
        // half a luxel out of the block.
        if (dark) {
            EXPECT_EQ(edge->origin.x, 96.0f) << "the luxel at 112 stays in the block";
            EXPECT_EQ(strip, 0.0f) << "no luxel of the sunk strip is lit";
        } else {
            EXPECT_EQ(edge->origin.x, 104.0f) << "nudged out of the block";
            EXPECT_GT(edge->value.x, 20.0f);
            EXPECT_GT(strip, 20.0f);
        }
    }
}

// q3map2 fills a luxel without light of its own (its sample in solid) with
// the mean of its lit neighbours only when it has one: the fill does not
// spread, and a luxel deeper in solid keeps the ambient light. A block
// stands on a lit floor; the floor luxel at its edge is nudged out and lit,
// the next one in takes the mean of the lit ones beside it, and the ones
// further in stay at the ambient light (none here).
TEST(Q3map2Rules, ALuxelInSolidTakesItsLitNeighboursMeanOnlyNextToThem) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 -150 150", 300);
    m.solids.push_back({{-64, -64, 0}, {64, 64, 64}, "textures/test/wall", false});
    LitMap lit = lightMap(m.write(t.path(), "fill"), "-fast");
    // The floor luxel whose sample lies at (0, y), one unit up.
    auto floorLuxel = [&](float y) -> std::optional<std::pair<float, int>> {
        for (size_t r = 0; r < lit.run.layout.raws.size(); ++r) {
            const RawLightmap& raw = lit.run.layout.raws[r];
            for (size_t i = 0; i < raw.luxelCount(); ++i) {
                const SurfaceSample& s = raw.samples[i];
                if (s.normal.z < 0.99f || std::fabs(s.origin.z - 1.0f) > 0.01f) continue;
                if (std::fabs(s.origin.x) > 0.01f || std::fabs(s.origin.y - y) > 0.01f) continue;
                return std::make_pair(lit.run.stores[r].light[i].x, s.cluster);
            }
        }
        return std::nullopt;
    };
    auto lit72 = floorLuxel(-72), in48 = floorLuxel(-48), in32 = floorLuxel(-32), in0 = floorLuxel(0);
    ASSERT_TRUE(lit72 && in48 && in32 && in0);
    EXPECT_GE(lit72->second, 0) << "the edge luxel is nudged out of the block";
    EXPECT_GT(lit72->first, 20.0f);
    EXPECT_LT(in48->second, 0);
    EXPECT_GT(in48->first, 0.5f * lit72->first) << "next to lit luxels: their mean";
    EXPECT_EQ(in32->first, 0.0f) << "two luxels in: the ambient light";
    EXPECT_EQ(in0->first, 0.0f);
}

// q3map2 nudges a patch luxel whose sample is in solid half a unit along
// the patch's tangents (a planar luxel half a luxel): a flat patch on the
// floor whose first column of luxels lies 4 units inside a block keeps
// those samples in the block, where half a luxel (8 units) would have moved
// them out.
TEST(Q3map2Rules, APatchLuxelInSolidIsNudgedHalfAUnitNotHalfALuxel) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    m.solids.push_back({{-200, -100, 0}, {-60, 100, 64}, "textures/test/wall", false});
    Bsp b = m.build();
    const size_t patch = addRoomSurface(b, patchSurface(b, -64, -64, 64, 64, 0, 0, glm::vec3(0)));
    // The BSP stage gave the patch no lightmap axis (its .srf says so), so it
    // is mapped by its rows and columns.
    const std::filesystem::path path = writeMap(t.path(), "patchnudge", b);
    writeSrf(path, b, {});
    LitMap lit = lightMap(path, "-fast");
    const int r = lit.run.layout.surfaceRaw[patch];
    ASSERT_GE(r, 0);
    const RawLightmap& raw = lit.run.layout.raws[size_t(r)];
    ASSERT_TRUE(raw.patch);
    size_t inSolid = 0, open = 0;
    for (const SurfaceSample& smp : raw.samples) {
        if (smp.cluster < 0) {
            ++inSolid;
            EXPECT_LT(smp.origin.x, -60.0f) << "a sample in solid stays inside the block";
        } else {
            ++open;
            EXPECT_GT(smp.origin.x, -60.0f);
        }
    }
    EXPECT_GT(inSolid, 0u) << "the column 4 units inside the block";
    EXPECT_GT(open, inSolid);
}

// q3map2 projects a patch that has a lightmap axis as it projects a face:
// a flat one (its plane written) joins the lightmap of the floor it lies
// on, its control points at their projected luxels; a bump whose normals
// all face up (within 75 degrees) gets a lightmap of its own on the world
// grid, its luxels placed on the curved surface from the tessellated mesh.
// Without a .srf the axis is the one q3map2's BSP stage would have written.
TEST(Q3map2Rules, APatchWithALightmapAxisIsProjectedLikeAFace) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    Bsp b = m.build();
    const size_t flat = addRoomSurface(b, patchSurface(b, -160, -64, -32, 64, 0, 0, glm::vec3(0, 0, 1)));
    const size_t bump = addRoomSurface(b, patchSurface(b, 32, -64, 160, 64, 0, 32, glm::vec3(0)));
    size_t floor = b.surfaces.size();
    for (size_t i = 0; i < b.surfaces.size(); ++i)
        if (b.surfaces[i].surfaceType == SurfacePlanar && b.surfaces[i].lightmapVecs[2].z > 0.99f &&
            std::fabs(b.drawVerts[size_t(b.surfaces[i].firstVert)].xyz.z) < 0.01f)
            floor = i;
    ASSERT_LT(floor, b.surfaces.size());
    LitMap lit = lightMap(writeMap(t.path(), "projected", b), "-fast");
    const LightmapLayout& layout = lit.run.layout;
    ASSERT_GE(layout.surfaceRaw[flat], 0);
    EXPECT_EQ(layout.surfaceRaw[flat], layout.surfaceRaw[floor]) << "the flat patch shares the floor's lightmap";
    const RawLightmap& shared = layout.raws[size_t(layout.surfaceRaw[flat])];
    EXPECT_FALSE(shared.patch);
    const BspSurface& fs = lit.run.bsp.surfaces[flat];
    for (int k = 0; k < fs.numVerts; ++k) {
        const Vec3f& p = lit.run.bsp.drawVerts[size_t(fs.firstVert + k)].xyz;
        const glm::vec2 l = shared.vertexLuxel(lit.run.bsp, uint32_t(flat), k);
        EXPECT_FLOAT_EQ(l.x, float(p.x / shared.sampleSize - shared.baseS));
        EXPECT_FLOAT_EQ(l.y, float(p.y / shared.sampleSize - shared.baseT));
    }

    ASSERT_GE(layout.surfaceRaw[bump], 0);
    const RawLightmap& own = layout.raws[size_t(layout.surfaceRaw[bump])];
    EXPECT_FALSE(own.patch);
    EXPECT_EQ(own.surfaces.size(), 1u);
    EXPECT_EQ(own.axis, 2);
    EXPECT_EQ(own.baseS, std::floor(own.baseS)) << "on the world grid";
    // The luxel over the bump's middle: on the curve (at the middle the
    // raised control points weigh 1 - (1/4 + 1/4)^2 = 3/4 of the bezier, so
    // its crest is at 24), pushed 1 unit up.
    auto crest = probeLuxel(lit.run, lit.run.bsp, {96, 0, 24}, {0, 0, 1});
    ASSERT_TRUE(crest.has_value());
    EXPECT_EQ(crest->raw, size_t(layout.surfaceRaw[bump]));
    EXPECT_NEAR(crest->origin.x, 96.0f, 0.01f);
    EXPECT_NEAR(crest->origin.z, 25.0f, 0.1f);
    EXPECT_GT(crest->value.x, 0.0f);
}

namespace {

// The floor luxel under the room's light (300 at height 200) and what it
// gets unshadowed.
std::pair<float, float> floorUnderTheLight(const LitMap& lit) {
    auto under = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
    EXPECT_TRUE(under.has_value());
    if (!under) return {-1.0f, 0.0f};
    const float d = 200.0f - under->origin.z;
    return {under->value.x, 300.0f * 7500.0f / (d * d)};
}

}  // namespace

// Besides drawn surfaces only the BSP's solid leaves block q3map2's light: a
// brush whose sides are all caulk shadows the floor when it is structural
// (it fills a solid leaf) and lets the light through when it is detail.
TEST(Q3map2Rules, ACaulkedDetailBrushCastsNoShadowAStructuralOneDoes) {
    for (bool structural : {false, true}) {
        TempDir t;
        writeShaders(t.path(), std::string(kWallShader) +
                               "textures/common/caulk\n{\n\tsurfaceparm nodraw\n\tsurfaceparm nolightmap\n}\n");
        BoxMap m;
        m.entities = pointLight("0 0 200", 300);
        BoxSolid slab{{-48, -48, 120}, {48, 48, 136}, "textures/common/caulk", false};
        slab.structural = structural;
        m.solids.push_back(slab);
        LitMap lit = lightMap(m.write(t.path(), structural ? "structural" : "detail"), "-fast");
        const auto [under, open] = floorUnderTheLight(lit);
        if (structural) EXPECT_LT(under, 0.01f * open) << "in the slab's shadow";
        else EXPECT_NEAR(under, open, 0.01f * open) << "light passes the caulked detail brush";
    }
}

// An opaque leaf blocks q3map2's light whatever fills it: a slab whose brush
// is nonsolid today (its shader's contents 0, sides `trans`) but that the
// BSP stage compiled into a solid leaf of its own shadows the floor; the same
// slab filed only in the open room lets the light through.
TEST(Q3map2Rules, AnOpaqueLeafThatNoSolidBrushFillsStillBlocksLight) {
    for (bool ownLeaf : {false, true}) {
        TempDir t;
        writeShaders(t.path(), std::string(kWallShader) +
                               "textures/test/beam\n{\n\tsurfaceparm trans\n\tsurfaceparm nonsolid\n"
                               "\tsurfaceparm nolightmap\n}\n");
        BoxMap m;
        m.entities = pointLight("0 0 200", 300);
        m.solids.push_back(BoxSolid{{-48, -48, 120}, {48, 48, 136}, "textures/test/beam", false});
        Bsp b = m.build();
        const size_t slab = b.brushes.size() - 1;
        b.shaders[size_t(b.brushes[slab].shaderNum)].contentFlags = 0;
        if (ownLeaf) {
            BspLeaf leaf{-1, -1, {-48, -48, 120}, {48, 48, 136}, 0, 0, int(b.leafBrushes.size()), 1};
            b.leafBrushes.push_back(int32_t(slab));
            b.leafs.push_back(leaf);
        }
        LitMap lit = lightMap(writeMap(t.path(), ownLeaf ? "leaf" : "open", b), "-fast");
        const auto [under, open] = floorUnderTheLight(lit);
        if (ownLeaf) EXPECT_LT(under, 0.01f * open) << "in the opaque leaf's shadow";
        else EXPECT_NEAR(under, open, 0.01f * open) << "light passes the nonsolid brush";
    }
}

// q3map2 puts a point within 0.1 unit of a node's plane in the front
// side's leaf when that leaf is in a cluster, else in the back side's: a
// point on a wall's face counts as in the room whichever way the plane
// faces. q3map2 writes axial planes facing +x, so the room's +x wall has the
// solid in front; the floor luxel whose centre lies on that wall's face
// keeps its place, lit there (hydronex's water under its walkways). The
// engine's own rule, on the plane to the front, would move it half a luxel
// in.
TEST(Q3map2Rules, APointOnAWallsFaceIsInTheRoomWhicheverWayTheNodesPlaneFaces) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("200 0 100", 300);
    Bsp b = m.build();
    // The +x wall's node (the second), its plane turned to face +x.
    BspNode& wall = b.nodes[1];
    ASSERT_EQ(b.planes[size_t(wall.planeNum)].normal.x, -1.0f);
    b.planes.push_back({{1, 0, 0}, m.maxs.x});
    wall.planeNum = int32_t(b.planes.size() - 1);
    std::swap(wall.children[0], wall.children[1]);
    // The room's leaf lists no wall brush (BoxMap files them all there; a
    // BSP stage files a brush only in the leaves it reaches into).
    BspLeaf& room = b.leafs[2];
    ASSERT_EQ(room.cluster, 0);
    room.numLeafBrushes = 0;
    const BspTree tree(b);
    const float onFace[3] = {m.maxs.x, 0, 1}, inWall[3] = {m.maxs.x + 0.2f, 0, 1};
    EXPECT_GE(tree.clusterForPoint(onFace), 0);
    EXPECT_EQ(tree.clusterForPoint(inWall), -1);
    const int leafOnFace = tree.leafForPoint(onFace);
    ASSERT_GE(leafOnFace, 0);
    EXPECT_EQ(b.leafs[size_t(leafOnFace)].cluster, -1) << "the engine's rule: on the plane, the front (the wall)";

    LitMap lit = lightMap(writeMap(t.path(), "face", b), "-fast");
    auto edge = probeLuxel(lit.run, lit.run.bsp, {m.maxs.x, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(edge.has_value());
    EXPECT_EQ(edge->origin.x, m.maxs.x) << "not nudged into the room";
    const glm::vec3 to = glm::vec3(200, 0, 100) - edge->origin;
    const float d = glm::length(to), expected = 300.0f * 7500.0f * (to.z / d) / (d * d);
    EXPECT_NEAR(edge->value.x, expected, 0.01f * expected);
}

// q3map2 stores a lightmap of at most 2 x 2 luxels as one colour, the least
// of each channel over its luxels, unless -nocollapse: a 12-unit square
// lit from one side, its four luxels' direct light differing, ends with the
// dimmest of them in all four.
TEST(Q3map2Rules, ALightmapOfAtMostTwoByTwoLuxelsTakesItsDimmestColour) {
    for (bool collapse : {true, false}) {
        TempDir t;
        writeShaders(t.path(), kWallShader);
        BoxMap m;
        m.entities = pointLight("60 0 80", 300);
        m.polygons.push_back({{{0, 0, 50}, {12, 0, 50}, {12, 12, 50}, {0, 12, 50}}, {0, 0, 1}, "textures/test/wall"});
        LitMap lit = lightMap(m.write(t.path(), collapse ? "small" : "kept"), collapse ? "-fast" : "-fast -nocollapse");
        const Bsp& b = lit.run.bsp;
        int r = -1;
        for (size_t i = 0; i < b.surfaces.size(); ++i)
            if (b.surfaces[i].surfaceType == SurfacePlanar && std::fabs(b.drawVerts[size_t(b.surfaces[i].firstVert)].xyz.z - 50) < 0.01f)
                r = lit.run.layout.surfaceRaw[i];
        ASSERT_GE(r, 0);
        const RawLightmap& raw = lit.run.layout.raws[size_t(r)];
        ASSERT_EQ(raw.width, 2);
        ASSERT_EQ(raw.height, 2);
        const LuxelStore& st = lit.run.stores[size_t(r)];
        float least = 1e30f, most = 0;
        for (const glm::vec3& d : st.direct) {
            least = std::min(least, d.x);
            most = std::max(most, d.x);
        }
        ASSERT_GT(most, 1.05f * least) << "the luxels' own light differs";
        for (size_t i = 0; i < raw.luxelCount(); ++i) {
            if (collapse) EXPECT_EQ(st.light[i].x, least) << "luxel " << i;
            else EXPECT_EQ(st.light[i].x, st.direct[i].x) << "luxel " << i;
        }
    }
}

// q3map2 ignores a luxel's shadow-ray hits within 1.5 units of its sample
// (as a vertex's): a floor luxel 1.2 units under a small drawn panel is lit
// by the light straight above as if the panel were not there; one 2 units
// under a panel stays in its shadow.
TEST(Q3map2Rules, AHitWithinTheInhibitRadiusDoesNotShadowALuxel) {
    for (float gap : {1.2f, 2.0f}) {
        TempDir t;
        writeShaders(t.path(), kWallShader);
        BoxMap m;
        m.entities = pointLight("0 0 200", 300);
        const float z = 1.0f + gap;  // the floor luxel's sample is 1 unit up
        m.polygons.push_back({{{-4, -4, z}, {4, -4, z}, {4, 4, z}, {-4, 4, z}}, {0, 0, -1}, "textures/test/wall"});
        LitMap lit = lightMap(m.write(t.path(), gap < 1.5f ? "near" : "far"), "-fast");
        auto floor = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(floor.has_value());
        ASSERT_NEAR(floor->origin.z, 1.0f, 0.01f);
        ASSERT_NEAR(floor->origin.x, 0.0f, 0.01f);
        const float d = 200.0f - floor->origin.z, expected = 300.0f * 7500.0f / (d * d);
        if (gap < 1.5f) EXPECT_NEAR(floor->value.x, expected, 0.01f * expected) << "the panel 1.2 units up is ignored";
        else EXPECT_LT(floor->value.x, 0.01f * expected) << "the panel 2 units up shadows";
    }
}

// q3map2 moves a light whose origin is in solid by trying all 64 offsets
// of 0, 0, +2 and -2 units per axis in turn (x slowest), each from the
// origin as the last open one left it, and keeps the light only when the
// last offset tried is open. A light 1 unit inside a slab's top climbs out
// and is kept; one 1 unit inside the slab's side is dropped, its last try
// (-2, -2, -2 from where it had got to) falling back into the slab, where
// stopping at the first open offset would have kept it.
TEST(Q3map2Rules, ALightInSolidIsNudgedThroughEveryOffsetAndKeptOnlyIfTheLastIsOpen) {
    BoxMap m;
    m.solids.push_back({{-64, -64, 0}, {64, 64, 32}, "textures/test/wall", false});
    Bsp b = m.build();
    BspTree tree(b);
    tree.setOpaqueBrushes(std::vector<bool>(b.brushes.size(), true));
    auto light = [](glm::vec3 at) {
        Light l;
        l.type = LightType::Point;
        l.origin = at;
        l.photons = 300;
        return l;
    };
    const glm::vec3 top(0, 0, 31), side(63, 0, 16);
    std::vector<Light> lights = {light(top), light(side)};
    LightCounts counts;
    setupEnvelopes(lights, b, tree, false, false, &counts);
    ASSERT_EQ(lights.size(), 1u) << "the light inside the slab's side is dropped";
    EXPECT_EQ(counts.culled, 1u);
    const float at[3] = {lights[0].origin.x, lights[0].origin.y, lights[0].origin.z};
    EXPECT_GE(tree.clusterForPoint(at), 0) << "moved out of the slab";
    EXPECT_GT(lights[0].origin.z, 32.0f);
    EXPECT_LE(glm::length(lights[0].origin - top), 8.0f);
}

// q3map2 starts a planar lightmap's luxel grid at its surfaces' lowest
// corner, so that corner's vertex sits on a luxel centre, not on the world's
// sample grid: a 32-unit square from (8, 8) maps its corners to luxels
// (0, 0) and (2, 2) at sample size 16.
TEST(Q3map2Rules, APlanarLightmapGridStartsAtItsSurfacesLowestCorner) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    m.polygons.push_back({{{8, 8, 32}, {40, 8, 32}, {40, 40, 32}, {8, 40, 32}}, {0, 0, 1}, "textures/test/wall"});
    LitMap lit = lightMap(m.write(t.path(), "grid"), "-fast");
    const Bsp& b = lit.run.bsp;
    bool found = false;
    for (size_t si = 0; si < b.surfaces.size(); ++si) {
        const BspSurface& s = b.surfaces[si];
        const Vec3f& p0 = b.drawVerts[size_t(s.firstVert)].xyz;
        if (s.surfaceType != SurfacePlanar || std::fabs(p0.z - 32.0f) > 0.01f) continue;
        const int r = lit.run.layout.surfaceRaw[si];
        ASSERT_GE(r, 0);
        const RawLightmap& raw = lit.run.layout.raws[size_t(r)];
        ASSERT_EQ(raw.sampleSize, 16);
        for (int k = 0; k < s.numVerts; ++k) {
            const Vec3f& p = b.drawVerts[size_t(s.firstVert + k)].xyz;
            const glm::vec2 l = raw.vertexLuxel(b, uint32_t(si), k);
            EXPECT_FLOAT_EQ(l.x, (p.x - 8.0f) / 16.0f);
            EXPECT_FLOAT_EQ(l.y, (p.y - 8.0f) / 16.0f);
        }
        EXPECT_GE(raw.width, 3);
        EXPECT_GE(raw.height, 3);
        found = true;
    }
    EXPECT_TRUE(found);
}

// q3map2 merges coplanar surfaces of one sample size whose bounds touch
// into one lightmap whatever the size of their union, and then grows the
// sample size a unit at a time until the union fits a page: two 1100-unit
// strips end to end, each 70 luxels at sample size 16, share one lightmap
// at 18 (at 17 the union needs 131 luxels), where keeping each strip at 16
// in a lightmap of its own would light them on a finer grid than q3map2
// (am_galmevish's floors).
TEST(Q3map2Rules, TouchingSurfacesTooLargeTogetherShareALightmapAtAGrownSampleSize) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.mins = {-1200, -300, 0};
    m.maxs = {1200, 300, 300};
    m.entities = pointLight("0 0 200", 300);
    m.polygons.push_back({{{-1100, -64, 50}, {0, -64, 50}, {0, 64, 50}, {-1100, 64, 50}}, {0, 0, 1}, "textures/test/wall"});
    m.polygons.push_back({{{0, -64, 50}, {1100, -64, 50}, {1100, 64, 50}, {0, 64, 50}}, {0, 0, 1}, "textures/test/wall"});
    LitMap lit = lightMap(m.write(t.path(), "strips"), "-fast");
    const Bsp& b = lit.run.bsp;
    std::vector<int> raws;
    for (size_t si = 0; si < b.surfaces.size(); ++si) {
        const BspSurface& s = b.surfaces[si];
        if (s.surfaceType != SurfacePlanar || std::fabs(b.drawVerts[size_t(s.firstVert)].xyz.z - 50.0f) > 0.01f) continue;
        raws.push_back(lit.run.layout.surfaceRaw[si]);
    }
    ASSERT_EQ(raws.size(), 2u);
    ASSERT_GE(raws[0], 0);
    EXPECT_EQ(raws[0], raws[1]) << "one lightmap for both strips";
    const RawLightmap& raw = lit.run.layout.raws[size_t(raws[0])];
    EXPECT_EQ(raw.sampleSize, 18);
    EXPECT_LE(raw.width, 128);
}

// A planar surface the BSP stage wrote without a plane (lightmapVecs[2] zero,
// as lightmapped model triangles are) is non-planar to q3map2: it shares no
// lightmap with a coplanar neighbour of the same shader, and its luxel grid
// starts on the world's sample grid (x = 0 for a quad from x = 8), while the
// neighbour's starts at its own lowest corner (x = 40).
TEST(Q3map2Rules, APlanarSurfaceWithoutAPlaneIsLaidOutAloneOnTheWorldGrid) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    m.polygons.push_back({{{8, 8, 32}, {40, 8, 32}, {40, 40, 32}, {8, 40, 32}}, {0, 0, 1}, "textures/test/wall"});
    m.polygons.push_back({{{40, 8, 32}, {72, 8, 32}, {72, 40, 32}, {40, 40, 32}}, {0, 0, 1}, "textures/test/wall"});
    Bsp b = m.build();
    std::vector<size_t> quads;
    for (size_t si = 0; si < b.surfaces.size(); ++si) {
        const BspSurface& s = b.surfaces[si];
        if (s.surfaceType == SurfacePlanar && std::fabs(b.drawVerts[size_t(s.firstVert)].xyz.z - 32.0f) < 0.01f)
            quads.push_back(si);
    }
    ASSERT_EQ(quads.size(), 2u);
    // No plane, and its triangles wound as a BSP stage winds them (clockwise
    // seen from the front), which is where q3map2 takes their planes from.
    BspSurface& planeless = b.surfaces[quads[0]];
    planeless.lightmapVecs[2] = {0, 0, 0};
    for (int k = 0; k + 2 < planeless.numIndexes; k += 3)
        std::swap(b.drawIndexes[size_t(planeless.firstIndex + k + 1)], b.drawIndexes[size_t(planeless.firstIndex + k + 2)]);
    LitMap lit = lightMap(writeMap(t.path(), "planeless", b), "-fast");
    const int r0 = lit.run.layout.surfaceRaw[quads[0]], r1 = lit.run.layout.surfaceRaw[quads[1]];
    ASSERT_GE(r0, 0);
    ASSERT_GE(r1, 0);
    EXPECT_NE(r0, r1) << "the plane-less quad shares its neighbour's lightmap";
    const RawLightmap& alone = lit.run.layout.raws[size_t(r0)];
    const RawLightmap& planar = lit.run.layout.raws[size_t(r1)];
    EXPECT_TRUE(alone.planeless);
    EXPECT_FALSE(planar.planeless);
    EXPECT_EQ(alone.surfaces.size(), 1u);
    for (auto [si, raw, x0] : {std::tuple{quads[0], &alone, 0.0f}, std::tuple{quads[1], &planar, 40.0f}}) {
        const BspSurface& s = lit.run.bsp.surfaces[si];
        for (int k = 0; k < s.numVerts; ++k) {
            const Vec3f& p = lit.run.bsp.drawVerts[size_t(s.firstVert + k)].xyz;
            const glm::vec2 l = raw->vertexLuxel(lit.run.bsp, uint32_t(si), k);
            EXPECT_FLOAT_EQ(l.x, (p.x - x0) / 16.0f) << "surface " << si;
            EXPECT_FLOAT_EQ(l.y, (p.y - (x0 > 0 ? 8.0f : 0.0f)) / 16.0f) << "surface " << si;
        }
    }
    // Both are lit alike where they are the same distance from the light.
    auto a = probeLuxel(lit.run, lit.run.bsp, {16, 16, 32}, {0, 0, 1});
    auto c = probeLuxel(lit.run, lit.run.bsp, {48, 16, 32}, {0, 0, 1});
    ASSERT_TRUE(a.has_value() && c.has_value());
    for (const auto& q : {*a, *c}) {
        const glm::vec3 toLight = glm::vec3(0, 0, 200) - q.origin;
        const float d = glm::length(toLight), expected = 300.0f * 7500.0f / (d * d) * (toLight.z / d);
        EXPECT_NEAR(q.value.x, expected, 0.01f * expected) << q.origin.x << " " << q.origin.y << " " << q.origin.z;
    }
}

// A plane-less surface (lightmapVecs[2] left zero; clockwise seen from
// above, as a BSP stage winds a face) lit -fast in the test room by a light
// of 300 at (16, 16, 200); its raw lightmap, checked to be plane-less.
struct PlanelessLit {
    LitMap lit;
    size_t surface = 0;
    int raw = -1;
    const RawLightmap& lightmap() const { return lit.run.layout.raws[size_t(raw)]; }
    // Luxel (1, 1), centre (16, 16) on the world grid.
    size_t luxel() const { return size_t(lightmap().width) + 1; }
    float light() const { return lit.run.stores[size_t(raw)].light[luxel()].x; }
};
PlanelessLit lightPlaneless(TempDir& t, const std::string& name, const std::vector<glm::vec3>& points,
                            const std::vector<glm::vec3>& normals, const std::vector<int32_t>& indexes) {
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("16 16 200", 300);
    Bsp b = m.build();
    PlanelessLit out;
    out.surface = addRoomTriangles(b, SurfacePlanar, 0, points, normals, indexes);
    out.lit = lightMap(writeMap(t.path(), name, b), "-fast");
    out.raw = out.lit.run.layout.surfaceRaw[out.surface];
    return out;
}
// The light a sample with normal n gets from the room's light.
float fromRoomLight(const SurfaceSample& s, const glm::vec3& n) {
    const glm::vec3 toLight = glm::vec3(16, 16, 200) - s.origin;
    const float d = glm::length(toLight);
    return 300.0f * 7500.0f / (d * d) * glm::dot(n, toLight / d);
}

// A plane-less surface's luxel takes for its normal the sum of the normals of
// the points that fell in it once it was mapped (q3map2's), not the normal
// interpolated at the luxel's centre: a small flat plane-less quad at z = 32,
// all in luxel (1, 1), is mapped by its two triangles' corners in both
// passes, so corner (8, 8) (normal (0.6, 0, 0.8)) falls in it four times and
// the others (normal (0, 0, 1)) eight times between them.
TEST(Q3map2Rules, APlanelessLuxelsNormalIsTheSumOfThePointsThatFellInIt) {
    TempDir t;
    const glm::vec3 tilted = glm::normalize(glm::vec3(0.6f, 0, 0.8f)), up(0, 0, 1);
    const PlanelessLit p = lightPlaneless(t, "corners", {{8, 8, 32}, {8, 16, 32}, {16, 16, 32}, {16, 8, 32}},
                                          {tilted, up, up, up}, {0, 1, 2, 0, 2, 3});
    ASSERT_GE(p.raw, 0);
    ASSERT_TRUE(p.lightmap().planeless);
    // The corners (8, 8) and (16, 16) are at luxel coordinates (0.5, 0.5)
    // and (1, 1) of the world grid, both in luxel (1, 1).
    const glm::vec2 at = p.lightmap().vertexLuxel(p.lit.run.bsp, uint32_t(p.surface), 0);
    ASSERT_FLOAT_EQ(at.x, 0.5f);
    ASSERT_FLOAT_EQ(at.y, 0.5f);
    const SurfaceSample& smp = p.lightmap().samples[p.luxel()];
    ASSERT_GE(smp.cluster, 0);
    const glm::vec3 normal = glm::normalize(4.0f * tilted + 8.0f * up);
    EXPECT_NEAR(glm::dot(smp.normal, normal), 1.0f, 1e-5f);
    const float expected = fromRoomLight(smp, normal);
    EXPECT_NEAR(p.light(), expected, 0.01f * expected);
}

// Where the normals of the points that fell in a plane-less luxel cancel
// (two triangles over the same ground, one with its normals up, one down),
// the luxel keeps the first point's normal: lit as a face up, never NaN
// (which a bounce would carry to every surface it reaches).
TEST(Q3map2Rules, APlanelessLuxelWhoseNormalsCancelKeepsTheFirst) {
    TempDir t;
    const glm::vec3 up(0, 0, 1), down(0, 0, -1);
    const PlanelessLit p =
        lightPlaneless(t, "cancel", {{8, 8, 32}, {8, 16, 32}, {16, 16, 32}, {8, 8, 32}, {8, 16, 32}, {16, 16, 32}},
                       {up, up, up, down, down, down}, {0, 1, 2, 3, 4, 5});
    ASSERT_GE(p.raw, 0);
    ASSERT_TRUE(p.lightmap().planeless);
    const SurfaceSample& smp = p.lightmap().samples[p.luxel()];
    ASSERT_GE(smp.cluster, 0);
    EXPECT_NEAR(glm::dot(smp.normal, up), 1.0f, 1e-5f);
    const float expected = fromRoomLight(smp, up);
    EXPECT_NEAR(p.light(), expected, 0.01f * expected);
}

// On a plane-less lightmap a luxel whose first sample is in solid is mapped
// again by any later point that falls in it (q3map2 keeps only a planar
// lightmap's luxels in solid): a plane-less surface of two triangles over the
// same ground, the first sunk in the floor and the second at z = 32, has its
// luxels sampled on the second, lit as a face at z = 32 is.
TEST(Q3map2Rules, APlanelessLuxelInSolidIsMappedAgainByALaterTriangle) {
    TempDir t;
    const glm::vec3 up(0, 0, 1);
    const PlanelessLit p =
        lightPlaneless(t, "sunk", {{8, 8, -8}, {8, 40, -8}, {40, 40, -8}, {8, 8, 32}, {8, 40, 32}, {40, 40, 32}},
                       {up, up, up, up, up, up}, {0, 1, 2, 3, 4, 5});
    ASSERT_GE(p.raw, 0);
    ASSERT_TRUE(p.lightmap().planeless);
    // Luxel (1, 1): centre (16, 16), inside both triangles' ground.
    const SurfaceSample& smp = p.lightmap().samples[p.luxel()];
    ASSERT_GE(smp.cluster, 0) << "left in solid by the sunk triangle";
    EXPECT_NEAR(smp.origin.z, 33.0f, 1e-3f);
    const float expected = fromRoomLight(smp, up);
    EXPECT_NEAR(p.light(), expected, 0.01f * expected);
}

// q3map2's lightmap axis: within 0.0001 the z axis wins, then x, then y, so
// a wall at 45 degrees between x and y is projected along x.
TEST(Q3map2Rules, ALightmapAxisTieGoesToZThenX) {
    const float h = 0.70710678f;
    EXPECT_EQ(dominantAxis({h, -h, 0}), 0);
    EXPECT_EQ(dominantAxis({-h, h, 0}), 0);
    EXPECT_EQ(dominantAxis({0, h, h}), 2);
    EXPECT_EQ(dominantAxis({h, 0, -h}), 2);
    EXPECT_EQ(dominantAxis({0.6f, 0.8f, 0}), 1);
    EXPECT_EQ(dominantAxis({0.70712f, 0.70709f, 0}), 0);
    EXPECT_EQ(dominantAxis({0.70709f, 0.70712f, 0}), 0) << "within the tolerance x still wins";
}

// -extravisnudge: q3map2 takes a luxel's cluster a unit further along the
// plane's normal than its sample, and nudges out of solid from there, keeping
// the nudged point (the unit included) as the sample; a sample whose first
// test finds a cluster stays where it was placed. A slab 1.5 units thick on
// the floor holds the floor's samples (one unit up): with the option their
// clusters are found above it and the samples stay in the slab; without it
// they are in solid. A block beside the floor: its edge luxel is nudged half
// a luxel out, a unit higher with the option.
TEST(Q3map2Rules, ExtraVisNudgeTakesTheClusterAUnitOutAndNudgesFromThere) {
    for (bool extra : {false, true}) {
        TempDir t;
        writeShaders(t.path(), kWallShader);
        BoxMap m;
        m.entities = pointLight("0 -100 100", 300);
        m.solids.push_back({{-96, -64, 0}, {-32, 64, 1.5f}, "textures/test/wall", false});
        m.solids.push_back({{108, -64, 0}, {200, 64, 64}, "textures/test/wall", false});
        LitMap lit = lightMap(m.write(t.path(), extra ? "extra" : "plain"), extra ? "-fast -extravisnudge" : "-fast");
        // The floor luxel whose sample was placed over (x, 0).
        auto floorSample = [&](float x) -> std::optional<SurfaceSample> {
            for (const RawLightmap& raw : lit.run.layout.raws)
                for (const SurfaceSample& s : raw.samples) {
                    if (s.normal.z < 0.99f || s.origin.z < 0.5f || s.origin.z > 2.5f) continue;
                    if (std::fabs(s.origin.x - x) > 0.01f || std::fabs(s.origin.y) > 0.01f) continue;
                    return s;
                }
            return std::nullopt;
        };
        auto slab = floorSample(-64), open = floorSample(0), edge = floorSample(104);
        ASSERT_TRUE(open.has_value());
        EXPECT_GE(open->cluster, 0);
        EXPECT_EQ(open->origin.z, 1.0f) << "found at the first test: left where it was placed";
        ASSERT_TRUE(edge.has_value()) << "the luxel at 112 nudged half a luxel out of the block";
        EXPECT_GE(edge->cluster, 0);
        EXPECT_EQ(edge->origin.z, extra ? 2.0f : 1.0f) << "nudged from the point a unit out";
        if (extra) {
            ASSERT_TRUE(slab.has_value());
            EXPECT_GE(slab->cluster, 0) << "the cluster is found above the slab";
            EXPECT_EQ(slab->origin.z, 1.0f) << "the sample stays in the slab";
        } else {
            // Without the option no nudge leaves the slab: the luxel is in solid.
            if (slab) {
                EXPECT_LT(slab->cluster, 0);
            }
        }
    }
}

// q3map2 gives a patch mapped by its rows and columns a luxel for every
// control column and row at least, however short the patch, and otherwise
// a luxel every sample size along its mesh plus one: a 9x3 patch 64 units
// long and 32 high is 9 x 3 luxels (64 / 16 + 1 = 5 would be fewer than its
// columns), a 3x3 one 256 long and 64 high 17 x 5.
TEST(Q3map2Rules, APatchHasAtLeastALuxelForEachControlColumnAndRow) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    Bsp b = m.build();
    // A flat patch on the floor at z = 0: `w` x `h` control points over
    // x0..x0 + length, y0..y0 + height.
    auto flatPatch = [&](int w, int h, float x0, float y0, float length, float height) {
        BspSurface s = patchSurface(b, x0, y0, x0 + length, y0 + height, 0, 0, glm::vec3(0));
        s.firstVert = int(b.drawVerts.size());
        s.patchWidth = w;
        s.patchHeight = h;
        s.numVerts = w * h;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                BspDrawVert dv{};
                dv.xyz = {x0 + length * float(x) / float(w - 1), y0 + height * float(y) / float(h - 1), 0};
                dv.normal = {0, 0, 1};
                dv.st[0] = float(x) / float(w - 1);
                dv.st[1] = float(y) / float(h - 1);
                for (int k = 0; k < 4; ++k) dv.color[k] = 255;
                b.drawVerts.push_back(dv);
            }
        return addRoomSurface(b, s);
    };
    const size_t shortPatch = flatPatch(9, 3, -200, -200, 64, 32);
    const size_t longPatch = flatPatch(3, 3, -100, 0, 256, 64);
    const std::filesystem::path path = writeMap(t.path(), "patchsize", b);
    writeSrf(path, b, {});
    LitMap lit = lightMap(path, "-fast");
    for (auto [surface, width, height] : {std::tuple{shortPatch, 9, 3}, std::tuple{longPatch, 17, 5}}) {
        const int r = lit.run.layout.surfaceRaw[surface];
        ASSERT_GE(r, 0);
        const RawLightmap& raw = lit.run.layout.raws[size_t(r)];
        ASSERT_TRUE(raw.patch);
        EXPECT_EQ(raw.width, width) << "surface " << surface;
        EXPECT_EQ(raw.height, height) << "surface " << surface;
    }
}

// q3map2 cuts an emitting patch into the quads of its light mesh (the
// lightmap's: each 3x3 piece halved by its longest curve, every other point
// on the curve), each flat quad one area light facing its corners' mean
// normal, each with its backsplash. A lamp cylinder 8 units in radius, 9 x 3
// control points, is 8 lights 45 degrees apart (a 16-unit tessellation had
// made 4 pieces, each two triangles); alone in the room it is lit by its own
// backsplash lights facing back at it.
TEST(Q3map2Rules, AnEmittingPatchIsCutIntoItsLightMeshQuads) {
    TempDir t;
    writeShaders(t.path(), std::string(kWallShader) +
                           "textures/test/lamp\n{\n\tq3map_surfacelight 2000\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;
    Bsp b = m.build();
    const int lampShader = int(b.shaders.size());
    BspShader sh{};
    std::snprintf(sh.name, sizeof(sh.name), "%s", "textures/test/lamp");
    b.shaders.push_back(sh);
    BspSurface s = patchSurface(b, 0, 0, 1, 1, 0, 0, glm::vec3(0));
    s.shaderNum = lampShader;
    s.firstVert = int(b.drawVerts.size());
    s.patchWidth = 9;
    s.patchHeight = 3;
    s.numVerts = 27;
    const float pi = 3.14159265f;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 9; ++x) {
            // Even columns on the diagonals 8 units out, odd ones on the axes
            // at the corners of the square around them (wrackdm17's lamps).
            const float a = pi / 4 + float(x) * pi / 4, r = x % 2 == 0 ? 8.0f : 8.0f * std::sqrt(2.0f);
            BspDrawVert dv{};
            dv.xyz = {r * std::cos(a), r * std::sin(a), 64.0f + 48.0f * float(y)};
            dv.normal = {std::cos(a), std::sin(a), 0};
            dv.st[0] = float(x) / 8;
            dv.st[1] = float(y) / 2;
            for (int k = 0; k < 4; ++k) dv.color[k] = 255;
            b.drawVerts.push_back(dv);
        }
    const size_t lamp = addRoomSurface(b, s);
    const std::filesystem::path path = writeMap(t.path(), "lamp", b);
    writeSrf(path, b, {});
    LitMap lit = lightMap(path, "-fast");
    Log log;
    std::vector<float> angles;
    size_t splashes = 0;
    for (const Light& l : createSurfaceLights(lit.inputs, SourceSettings{}, false, log)) {
        if (l.type != LightType::Area) continue;
        EXPECT_EQ(l.winding.size(), 4u) << "a flat quad, one light";
        EXPECT_NEAR(l.normal.z, 0.0f, 1e-4f);
        // The backsplash lights face back at the lamp from 23 units out.
        if (glm::dot(l.normal, glm::vec3(l.origin.x, l.origin.y, 0)) < 0) {
            ++splashes;
            continue;
        }
        angles.push_back(std::atan2(l.normal.y, l.normal.x) * 180.0f / pi);
    }
    EXPECT_EQ(splashes, 8u);
    ASSERT_EQ(angles.size(), 8u);
    std::sort(angles.begin(), angles.end());
    for (size_t k = 0; k < angles.size(); ++k)
        EXPECT_NEAR(angles[k], -157.5f + 45.0f * float(k), 0.01f) << "between two columns' normals";
    const int r = lit.run.layout.surfaceRaw[lamp];
    ASSERT_GE(r, 0);
    float lampLight = 0;
    for (const glm::vec3& v : lit.run.stores[size_t(r)].light) lampLight = std::max(lampLight, v.x);
    EXPECT_GT(lampLight, 10.0f) << "lit by its own backsplash";
}

// q3map2 merges touching coplanar surfaces into one lightmap whatever their
// shaders, as long as what a lightmap keeps once agrees (here the sample
// offset): a strip of one shader bridges two of another that do not touch,
// and the three share one lightmap, its sample size grown for all of them
// (hydronex's floors, joined by their metal trims); a strip whose shader
// pushes its samples further off stays apart.
TEST(Q3map2Rules, TouchingSurfacesShareALightmapWhateverTheirShaders) {
    TempDir t;
    writeShaders(t.path(), std::string(kWallShader) +
                           "textures/test/trim\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n"
                           "textures/test/offset\n{\n\tq3map_lightmapSampleOffset 4\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;
    m.mins = {-1200, -300, 0};
    m.maxs = {1200, 300, 300};
    m.entities = pointLight("0 0 200", 300);
    auto strip = [&](float x0, float x1, float y0, const char* shader) {
        m.polygons.push_back({{{x0, y0, 50}, {x1, y0, 50}, {x1, y0 + 128, 50}, {x0, y0 + 128, 50}}, {0, 0, 1}, shader});
    };
    strip(-1100, -100, -64, "textures/test/wall");
    strip(-100, 100, -64, "textures/test/trim");
    strip(100, 1100, -64, "textures/test/wall");
    strip(-500, 500, 64, "textures/test/offset");
    LitMap lit = lightMap(m.write(t.path(), "mixed"), "-fast");
    const Bsp& b = lit.run.bsp;
    std::map<std::string, std::vector<int>> raws;
    for (size_t si = 0; si < b.surfaces.size(); ++si) {
        const BspSurface& s = b.surfaces[si];
        if (s.surfaceType != SurfacePlanar || std::fabs(b.drawVerts[size_t(s.firstVert)].xyz.z - 50.0f) > 0.01f) continue;
        raws[b.shaders[size_t(s.shaderNum)].nameString()].push_back(lit.run.layout.surfaceRaw[si]);
    }
    ASSERT_EQ(raws["textures/test/wall"].size(), 2u);
    ASSERT_EQ(raws["textures/test/trim"].size(), 1u);
    ASSERT_EQ(raws["textures/test/offset"].size(), 1u);
    const int shared = raws["textures/test/trim"][0];
    ASSERT_GE(shared, 0);
    EXPECT_EQ(raws["textures/test/wall"][0], shared);
    EXPECT_EQ(raws["textures/test/wall"][1], shared) << "joined through the trim";
    EXPECT_NE(raws["textures/test/offset"][0], shared) << "its own sample offset keeps it apart";
    EXPECT_GT(lit.run.layout.raws[size_t(shared)].sampleSize, 16) << "2200 units do not fit 128 luxels of 16";
}

// q3map2's BSP stage takes a face's lightmap axis from the face's plane (the
// one the BSP keeps as its lightmap normal), not from its triangles: a
// strip sloping at 40 degrees from the vertical whose first triangle is a
// sliver between two nearly coincident corners (hydronex's light trims:
// that sliver faces -y) is projected along x, as its plane says, without a
// .srf and in the .srf srf_for_bsp writes for upstream.
TEST(Q3map2Rules, AFacesLightmapAxisComesFromItsPlaneNotItsFirstTriangle) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    Bsp b = m.build();
    const glm::vec3 n = glm::normalize(glm::vec3(0.7557f, 0, 0.6549f));
    // Corners on the plane through (100, 0, 100) with normal n, but the
    // second, a fifth of a unit from the first and a twentieth off the
    // plane (as a compiler's rounding leaves them), so the first triangle
    // faces about -y.
    auto onPlane = [&](float y, float z) { return glm::vec3(100 - (z - 100) * n.z / n.x, y, z); };
    const glm::vec3 a = onPlane(0, 160), a2 = a + glm::vec3(0, 0.05f, 0.2f), c = onPlane(8, 160), d = onPlane(0, 60),
                    e = onPlane(8, 60);
    const size_t strip = addRoomTriangles(b, SurfacePlanar, 0, {a, a2, d, c, e}, {n}, {0, 1, 2, 1, 3, 2, 3, 4, 2});
    b.surfaces[strip].lightmapVecs[2] = {n.x, n.y, n.z};
    const std::filesystem::path path = writeMap(t.path(), "sliver", b);
    LitMap lit = lightMap(path, "-fast");
    Log log;
    std::vector<SurfaceSettings> ss = resolveSurfaceSettings(lit.inputs, LightOptions{}, log);
    ASSERT_GT(ss.size(), strip);
    EXPECT_EQ(ss[strip].axis, 0) << "x, the plane's dominant axis";
    EXPECT_NEAR(ss[strip].planeNormal.x, n.x, 1e-4f);
    EXPECT_NEAR(ss[strip].planeNormal.y, 0.0f, 1e-4f);
}

// q3map2 maps a patch's luxels from the triangles of its light mesh, so a
// luxel between two mesh points lies on the chord between them, not on the
// curve: an arch 128 wide and 64 high (its mesh a point every quarter of the
// curve) has its second luxel of 11 at 9.6 units up where the curve is at
// 11.5.
TEST(Q3map2Rules, APatchLuxelLiesOnItsLightMeshNotOnTheCurve) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    Bsp b = m.build();
    BspSurface s = patchSurface(b, -64, -32, 64, 32, 0, 0, glm::vec3(0));
    s.firstVert = int(b.drawVerts.size());
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            BspDrawVert dv{};
            dv.xyz = {-64.0f + 64.0f * float(x), -32.0f + 32.0f * float(y), x == 1 ? 64.0f : 0.0f};
            dv.normal = {0, 0, 1};
            dv.st[0] = float(x) * 0.5f;
            dv.st[1] = float(y) * 0.5f;
            for (int k = 0; k < 4; ++k) dv.color[k] = 255;
            b.drawVerts.push_back(dv);
        }
    const size_t arch = addRoomSurface(b, s);
    const std::filesystem::path path = writeMap(t.path(), "arch", b);
    writeSrf(path, b, {});
    LitMap lit = lightMap(path, "-fast");
    const int r = lit.run.layout.surfaceRaw[arch];
    ASSERT_GE(r, 0);
    const RawLightmap& raw = lit.run.layout.raws[size_t(r)];
    ASSERT_TRUE(raw.patch);
    ASSERT_EQ(raw.width, 11) << "the arch is about 147 units along its curve";
    const SurfaceSample& smp = raw.samples[size_t(raw.width) * 1 + 1];  // second row, second luxel
    const glm::vec3 onSurface = smp.origin - smp.normal * raw.sampleOffset;
    EXPECT_NEAR(onSurface.x, -51.2f, 0.01f);
    EXPECT_NEAR(onSurface.z, 9.6f, 0.01f) << "on the chord (the curve is at 11.52)";
}

namespace {

// The raw lightmap of the surface with shader `shader`.
const RawLightmap* rawOf(const LitMap& lit, const std::string& shader) {
    const Bsp& b = lit.run.bsp;
    for (size_t i = 0; i < b.surfaces.size(); ++i) {
        if (b.shaders[size_t(b.surfaces[i].shaderNum)].nameString() != shader) continue;
        const int r = lit.run.layout.surfaceRaw[i];
        return r < 0 ? nullptr : &lit.run.layout.raws[size_t(r)];
    }
    return nullptr;
}

constexpr const char* kSlopeShader = "textures/test/slope\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

}  // namespace

// q3map2 nudges a planar luxel out of solid along the lightmap's axes carried
// onto the plane, so a nudged sample stays one unit above a sloped surface.
// A 45-degree slope whose top column of luxels lies in a wall: those samples
// move half a luxel down the slope, and every sample stays on the plane
// pushed one unit up (nudged along the bare x axis they would float 8 units
// above it).
TEST(Q3map2Rules, ASlopedLuxelInSolidIsNudgedAlongItsPlane) {
    TempDir t;
    writeShaders(t.path(), std::string(kWallShader) + kSlopeShader);
    BoxMap m;
    m.entities = pointLight("64 0 200", 400);
    m.solids.push_back({{-100, -64, 0}, {4, 64, 200}, "textures/test/wall", false});
    const float s = 0.70710678f;
    m.polygons.push_back({{{0, -32, 100}, {64, -32, 36}, {64, 32, 36}, {0, 32, 100}}, {s, 0, s}, "textures/test/slope"});
    LitMap lit = lightMap(m.write(t.path(), "slopewall"), "-fast");
    const RawLightmap* raw = rawOf(lit, "textures/test/slope");
    ASSERT_NE(raw, nullptr);
    int nudged = 0, open = 0;
    for (const SurfaceSample& smp : raw->samples) {
        if (smp.cluster < 0) continue;
        ++open;
        EXPECT_NEAR(smp.origin.z - (100.0f - smp.origin.x), 1.0f, 0.01f)
            << "sample at " << smp.origin.x << " " << smp.origin.y << " " << smp.origin.z;
        if (std::fabs(smp.origin.x - 8.0f) < 0.01f) ++nudged;
    }
    EXPECT_GT(open, 10);
    EXPECT_GE(nudged, 3) << "the top column, in the wall at x = 0, nudged to x = 8";
}

// q3map2 maps every luxel next to one its surface falls in, however far its
// centre lies from the surface, and lights it from its own sample: a right
// triangle 64 units a side has luxel (3, 3) (1.4 luxels beyond its long
// edge, beside (2, 2), which the edge crosses) sampled at its own place on
// the plane, and luxel (4, 4) (beside none) left off the surface.
TEST(Q3map2Rules, ALuxelNextToOneItsSurfaceCrossesIsSampledWhereverItLies) {
    TempDir t;
    writeShaders(t.path(), std::string(kWallShader) + kSlopeShader);
    BoxMap m;
    m.entities = pointLight("32 32 200", 400);
    m.polygons.push_back({{{0, 0, 32}, {64, 0, 32}, {0, 64, 32}}, {0, 0, 1}, "textures/test/slope"});
    LitMap lit = lightMap(m.write(t.path(), "corner"), "-fast");
    const RawLightmap* raw = rawOf(lit, "textures/test/slope");
    ASSERT_NE(raw, nullptr);
    ASSERT_GE(raw->width, 5);
    ASSERT_GE(raw->height, 5);
    auto at = [&](int x, int y) { return size_t(y) * size_t(raw->width) + size_t(x); };
    const size_t beyond = at(3, 3), corner = at(4, 4);
    ASSERT_GE(raw->luxelTri[beyond], 0) << "luxel (3, 3) is mapped";
    const SurfaceSample& smp = raw->samples[beyond];
    EXPECT_GE(smp.cluster, 0);
    EXPECT_NEAR(smp.origin.x, 48.0f, 0.01f);
    EXPECT_NEAR(smp.origin.y, 48.0f, 0.01f);
    EXPECT_NEAR(smp.origin.z, 33.0f, 0.01f) << "q3map2's default push of one unit";
    EXPECT_LT(raw->luxelTri[corner], 0) << "luxel (4, 4) is beside no luxel the triangle crosses";
}

// A lightmap axis (from a .srf) that lies in a face's plane gives q3map2 no
// way to project the face: it maps none of its luxels, and the light stage
// neither, rather than dividing by the axis's zero share of the plane.
TEST(Q3map2Rules, AFaceWhoseLightmapAxisLiesInItsPlaneMapsNoLuxel) {
    TempDir t;
    writeShaders(t.path(), kWallShader);
    BoxMap m;
    m.entities = pointLight("0 0 200", 300);
    Bsp b = m.build();
    const size_t floor = addRoomTriangles(b, SurfacePlanar, 0, {{-32, -32, 40}, {32, -32, 40}, {32, 32, 40}, {-32, 32, 40}},
                                          {glm::vec3(0, 0, 1)}, {0, 1, 2, 0, 2, 3});
    b.surfaces[floor].lightmapVecs[2] = {0, 0, 1};
    const std::filesystem::path path = writeMap(t.path(), "inplane", b);
    writeSrf(path, b, {{floor, Vec3f{1, 0, 0}}});
    LitMap lit = lightMap(path, "-fast");
    const int r = lit.run.layout.surfaceRaw[floor];
    ASSERT_GE(r, 0);
    const RawLightmap& raw = lit.run.layout.raws[size_t(r)];
    ASSERT_EQ(raw.axis, 0);
    for (size_t i = 0; i < raw.luxelCount(); ++i) {
        EXPECT_LT(raw.luxelTri[i], 0);
        EXPECT_TRUE(std::isfinite(raw.samples[i].origin.x));
    }
}
