// The ambient-cube light grid against analytic values: one light along +X
// lights only the +X face by I 7500 / d^2, a sky over an open courtyard
// lights the four side faces alike and the top more, evaluation gives the
// six faces at the axis normals and blends between them, lump 15's direction
// points at a single light, solid cells take their neighbours' cubes, the
// engine's raw files have exactly the sizes its loader demands, and the
// cubes are the same at one and two threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include <glm/geometric.hpp>

#include "common/strings.h"
#include "hdr/hdr_files.h"
#include "image/tga_write.h"
#include "light_grid.h"
#include "support/box_map.h"
#include "grid_encode.h"
#include "light_files.h"
#include "support/light_probe.h"
#include "support/test_support.h"

using namespace q3;
using namespace q3test;

namespace {

const char* kShaders = R"(
textures/test/wall
{
	{
		map $lightmap
	}
}

textures/test/sky
{
	surfaceparm sky
	surfaceparm noimpact
	surfaceparm nolightmap
	q3map_skyLight 100 3
	q3map_lightRGB 1 1 1
}
)";

size_t cellAt(const GridLayout& g, const glm::vec3& p) {
    int x = int(std::lround((p.x - g.mins.x) / g.size.x)), y = int(std::lround((p.y - g.mins.y) / g.size.y)),
        z = int(std::lround((p.z - g.mins.z) / g.size.z));
    return (size_t(z) * size_t(g.bounds[1]) + size_t(y)) * size_t(g.bounds[0]) + size_t(x);
}

LitMap pointRoom(TempDir& t, const glm::vec3& light, const std::string& opts = "-hdr", unsigned threads = 2) {
    writeShaders(t.path(), kShaders);
    BoxMap m;  // interior -256..256 x -256..256 x 0..256
    m.entities = format("{\n\"classname\" \"light\"\n\"origin\" \"%g %g %g\"\n\"light\" \"300\"\n}\n", light.x, light.y,
                        light.z);
    return lightMap(m.write(t.path(), "cube"), opts, threads);
}

}  // namespace

TEST(AmbientCube, EvaluationGivesEachFaceAtItsAxisAndBlendsBetween) {
    AmbientCube c;
    for (size_t f = 0; f < 6; ++f) c[f] = glm::vec3(float(10 * (f + 1)));
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (size_t f = 0; f < 6; ++f) EXPECT_FLOAT_EQ(evaluateCube(c, axes[f]).x, float(10 * (f + 1)));
    // Halfway between +X and -Y: half of each (squared components).
    glm::vec3 n = glm::normalize(glm::vec3(1, -1, 0));
    EXPECT_NEAR(evaluateCube(c, n).x, 0.5f * 10 + 0.5f * 40, 1e-4f);
    // Any unit normal: the weights sum to one, so a uniform cube is itself.
    AmbientCube u;
    u.fill(glm::vec3(7));
    EXPECT_NEAR(evaluateCube(u, glm::normalize(glm::vec3(0.3f, -0.7f, 0.2f))).x, 7.0f, 1e-4f);
}

TEST(AmbientCube, ALightAlongPlusXLightsOnlyThePlusXFaceByTheInverseSquare) {
    TempDir t;
    // The grid point at (0 0 128); the light 100 units along +x from it.
    LitMap lit = pointRoom(t, {100, 0, 128});
    const GridLayout g = layoutGrid(lit.run.bsp, {64, 64, 128});
    const size_t i = cellAt(g, {0, 0, 128});
    ASSERT_LT(i, lit.run.grid.size());
    const GridSample& s = lit.run.grid[i];
    ASSERT_TRUE(s.valid);
    const float expect = 300.0f * 7500.0f / (100.0f * 100.0f);
    EXPECT_NEAR(s.cube[0].x, expect, 0.01f * expect);
    for (size_t f = 1; f < 6; ++f) EXPECT_NEAR(s.cube[f].x, 0.0f, 1e-3f * expect) << "face " << f;
    // Lump 15's direction points at the light; its colour is the same light.
    EXPECT_NEAR(s.dir.x, 1.0f, 1e-4f);
    EXPECT_NEAR(s.directed.x, expect, 0.01f * expect);
    uint8_t ll[2];
    normalToLatLong(s.dir, ll);
    const uint8_t* lump = &lit.run.bsp.lightGrid[i * 8];
    EXPECT_EQ(lump[6], ll[0]);
    EXPECT_EQ(lump[7], ll[1]);
    EXPECT_EQ(lump[7], 0);   // longitude 0: +x
    EXPECT_EQ(lump[6], 63);  // latitude 90 degrees: horizontal
    // Evaluated for normals: the +X face at +X, nothing facing away, half at 45 degrees.
    EXPECT_NEAR(evaluateCube(s.cube, {1, 0, 0}).x, expect, 0.01f * expect);
    EXPECT_NEAR(evaluateCube(s.cube, {-1, 0, 0}).x, 0.0f, 1e-3f);
    EXPECT_NEAR(evaluateCube(s.cube, glm::normalize(glm::vec3(1, 0, 1))).x, 0.5f * expect, 0.01f * expect);
}

// The cubes are made where something reads them (-hdr's sidecars, -gridfit
// cube); without them the grid lump is the same bytes and the cube holds the
// ambient alone (an area light's six clipped form factors are most of a grid
// point's cost).
TEST(AmbientCube, TheGridLumpIsTheSameWithoutTheCubes) {
    TempDir a, b;
    LitMap with = pointRoom(a, {100, 0, 128});
    LitMap without = pointRoom(b, {100, 0, 128}, "");
    EXPECT_TRUE(with.run.bsp.lightGrid == without.run.bsp.lightGrid);
    const GridLayout g = layoutGrid(with.run.bsp, {64, 64, 128});
    const size_t i = cellAt(g, {0, 0, 128});
    ASSERT_LT(i, with.run.grid.size());
    const float expect = 300.0f * 7500.0f / (100.0f * 100.0f);
    EXPECT_NEAR(with.run.grid[i].cube[0].x, expect, 0.01f * expect);
    EXPECT_EQ(without.run.grid[i].cube[0].x, 0.0f);
    EXPECT_NEAR(without.run.grid[i].directed.x, expect, 0.01f * expect);
}

TEST(AmbientCube, ADiagonalLightSplitsByTheDirectionCosines) {
    TempDir t;
    // From (0 0 128) the light at (60 -80 128): direction (0.6, -0.8, 0), distance 100.
    LitMap lit = pointRoom(t, {60, -80, 128});
    const GridLayout g = layoutGrid(lit.run.bsp, {64, 64, 128});
    const GridSample& s = lit.run.grid[cellAt(g, {0, 0, 128})];
    const float I = 300.0f * 7500.0f / 10000.0f;
    EXPECT_NEAR(s.cube[0].x, 0.6f * I, 0.01f * I);  // +X
    EXPECT_NEAR(s.cube[3].x, 0.8f * I, 0.01f * I);  // -Y
    EXPECT_NEAR(s.cube[1].x + s.cube[2].x + s.cube[4].x + s.cube[5].x, 0.0f, 1e-3f * I);
}

TEST(AmbientCube, ASkyOverACourtyardLightsTheSidesAlikeAndTheTopMost) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 256};
    m.ceilingShader = "textures/test/sky";
    LitMap lit = lightMap(m.write(t.path(), "court"), "-hdr");
    const GridLayout g = layoutGrid(lit.run.bsp, {64, 64, 128});
    const GridSample& s = lit.run.grid[cellAt(g, {0, 0, 128})];
    ASSERT_TRUE(s.valid);
    const float side = s.cube[0].x;
    EXPECT_GT(side, 0.0f);
    for (size_t f : {1, 2, 3}) EXPECT_NEAR(s.cube[f].x, side, 0.05f * side) << "face " << f;
    EXPECT_GT(s.cube[4].x, 1.5f * side);  // up
    EXPECT_NEAR(s.cube[5].x, 0.0f, 1e-3f);  // down: nothing without bounced light
}

TEST(AmbientCube, SolidCellsTakeTheirNeighboursCubes) {
    GridLayout g;
    g.bounds[0] = 3;
    g.bounds[1] = g.bounds[2] = 1;
    std::vector<GridSample> s(3);
    s[0].valid = s[2].valid = true;
    s[0].cube.fill(glm::vec3(10));
    s[2].cube.fill(glm::vec3(30));
    fillSolidCubes(g, s);
    EXPECT_FALSE(s[1].valid);
    EXPECT_TRUE(s[1].cubeFilled);
    EXPECT_FLOAT_EQ(s[1].cube[0].x, 20.0f);
}

TEST(AmbientCube, SidecarsAndTheEngineFilesHaveTheirSizesAndAreThreadIndependent) {
    TempDir t;
    LitMap one = pointRoom(t, {100, 0, 128}, "-hdr", 1);
    LitMap two = lightMap(t / "baseq3" / "maps" / "cube.bsp", "-hdr", 2);
    CaptureLog log;
    const LightOptions opt = parseLightOptions({"-hdr"}, log).options;
    auto a = hdrSidecars(one.run, OutputFileSettings::from(opt)), b = hdrSidecars(two.run, OutputFileSettings::from(opt));
    ASSERT_EQ(a.size(), b.size());
    std::map<std::string, std::vector<uint8_t>> files;
    for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].second, b[k].second) << a[k].first;
        files[a[k].first] = a[k].second;
    }
    const size_t cells = one.run.bsp.lightGrid.size() / 8, verts = one.run.bsp.drawVerts.size();
    ASSERT_TRUE(files.count("lightgrid.raw"));
    ASSERT_TRUE(files.count("vertlight.raw"));
    ASSERT_TRUE(files.count("lm_0000.hdr"));
    EXPECT_EQ(files["lightgrid.raw"].size(), cells * 6 * 4);
    EXPECT_EQ(files["vertlight.raw"].size(), verts * 3 * 4);
    EXPECT_EQ(files["lm_0000.hdr"].size(), 128u * 128u * 12u);
    std::string kind;
    uint32_t comps = 0;
    std::vector<float> cubes = decodeFloatSidecar(files["lightgrid_cube.q3lf"], kind, comps);
    EXPECT_EQ(kind, "CUBE");
    EXPECT_EQ(comps, 19u);
    ASSERT_EQ(cubes.size(), cells * 19);
    const GridLayout g = layoutGrid(one.run.bsp, {64, 64, 128});
    const size_t i = cellAt(g, {0, 0, 128});
    EXPECT_NEAR(cubes[i * 19] * 255.0f, 225.0f, 2.5f);  // +X red, the sidecar's unit (1.0 = 255)
    EXPECT_EQ(cubes[i * 19 + 18], 1.0f);
    // lightgrid.raw cell i: ambient then directed, on the byte scale.
    float directed;
    std::memcpy(&directed, &files["lightgrid.raw"][(i * 6 + 3) * 4], 4);
    EXPECT_NEAR(directed, 225.0f, 2.5f);
    // -noioq3hdr leaves the engine's files out.
    auto c = hdrSidecars(one.run, OutputFileSettings::from(parseLightOptions({"-hdr", "-noioq3hdr"}, log).options));
    for (const auto& [name, bytes] : c) {
        EXPECT_NE(name, "lightgrid.raw");
        EXPECT_NE(name, "vertlight.raw");
        EXPECT_NE(name.substr(name.size() - 4), ".hdr");
    }
}

TEST(AmbientCube, BouncedLightReachesTheFacesTheLightMisses) {
    TempDir t;
    LitMap direct = pointRoom(t, {100, 0, 128});
    // The patch solver (-radiosity, here at q3map2's scale and two bounces).
    LitMap bounced = lightMap(t / "baseq3" / "maps" / "cube.bsp", "-hdr -radiosity -bouncescale 0.25 -bounce 2");
    const GridLayout g = layoutGrid(direct.run.bsp, {64, 64, 128});
    const size_t i = cellAt(g, {0, 0, 128});
    const GridSample &d = direct.run.grid[i], &b = bounced.run.grid[i];
    for (size_t f = 1; f < 6; ++f) {
        EXPECT_NEAR(d.cube[f].x, 0.0f, 1e-3f);
        EXPECT_GT(b.cube[f].x, 0.1f) << "face " << f;
    }
    // The lump's ambient took the orientation mean of the same bounced light;
    // the cube's six faces average to about it (within the spread of
    // |x| + |y| + |z| over directions).
    float mean = 0;
    for (size_t f = 0; f < 6; ++f) mean += (b.cube[f].x - d.cube[f].x) / 6;
    EXPECT_NEAR(mean, b.ambient.x - d.ambient.x, 0.35f * (b.ambient.x - d.ambient.x));
}

namespace {

// The furnace (furnaceBox), compiled.
std::filesystem::path furnaceMap(const TempDir& t, uint8_t grey) { return furnaceBox(t.path(), grey).write(t.path(), "furnace"); }

}  // namespace

// Radiance is the same in every direction inside the furnace, so every face
// of every interior cube gets the same irradiance (that of a luxel on a
// wall), and with -radiosity 1 / (1 - rho) times it.
TEST(AmbientCube, TheFurnaceLightsEveryFaceOfEveryCellAlike) {
    TempDir t;
    const std::filesystem::path bsp = furnaceMap(t, 128);
    LitMap direct = lightMap(bsp, "-hdr"), bounced = lightMap(bsp, "-hdr -radiosity");
    const GridLayout g = layoutGrid(direct.run.bsp, {64, 64, 128});
    // A wall luxel's direct light: the irradiance every face should have.
    auto wall = probeLuxel(direct.run, direct.inputs.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(wall.has_value());
    const float e = wall->value.x;
    ASSERT_GT(e, 10.0f);
    const double want = 1.0 / (1.0 - 128.0 / 255.0);
    double worstDirect = 0, worstBounce = 0;
    size_t cells = 0;
    for (float x : {-192.0f, -64.0f, 64.0f, 192.0f})
        for (float z : {128.0f, 256.0f, 384.0f}) {
            const size_t i = cellAt(g, {x, -128, z});
            const GridSample &d = direct.run.grid[i], &b = bounced.run.grid[i];
            ASSERT_TRUE(d.valid && b.valid);
            if (std::getenv("Q3L_CUBE_DEBUG"))
                for (size_t f = 0; f < 6; ++f)
                    std::printf("cell %g %g face %zu direct %.2f total %.2f (wall %.2f) amb %.2f dir %.2f\n", double(x), double(z), f,
                                double(d.cube[f].x), double(b.cube[f].x), double(e), double(d.ambient.x), double(d.directed.x));
            for (size_t f = 0; f < 6; ++f) {
                worstDirect = std::max(worstDirect, std::fabs(double(d.cube[f].x) / e - 1));
                worstBounce = std::max(worstBounce, std::fabs(double(b.cube[f].x) / double(d.cube[f].x) / want - 1));
            }
            ++cells;
        }
    std::printf("furnace: %zu cells, faces against a wall luxel worst %.2f%%, -radiosity / direct against %.3f worst %.2f%%\n",
                cells, 100 * worstDirect, want, 100 * worstBounce);
    EXPECT_LT(worstDirect, 0.02);
    EXPECT_LT(worstBounce, 0.02);
}

// A square emitter 64 units above a cell, facing it: the up face gets the
// light's add times the analytic form factor of a square to a parallel
// element under its centre, (4/pi) X / sqrt(1 + X^2) atan(X / sqrt(1 + X^2))
// with X the half side over the height; the four side faces the integral
// of cos cos / (pi d^2) over the square (each sees the half in front of
// it); the down face nothing.
TEST(AmbientCube, ASquareEmitterLightsTheFacesByItsFormFactors) {
    TempDir t;
    writeShaders(t.path(), std::string(kShaders) +
                               "textures/test/panel\n{\n\tq3map_surfacelight 100\n\tq3map_lightRGB 1 1 1\n"
                               "\tq3map_lightSubdivide 4096\n\tq3map_backsplash 0 0\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;  // interior -256..256 x -256..256 x 0..256
    const GridLayout g0 = layoutGrid(m.build(), {64, 64, 128});
    const size_t i = cellAt(g0, {0, 0, 128});
    const int bx = g0.bounds[0], by = g0.bounds[1];
    const glm::vec3 c = g0.mins + glm::vec3(float(int(i) % bx), float((int(i) / bx) % by), float(int(i) / (bx * by))) * g0.size;
    const float h = 64, a = 48;
    m.polygons.push_back({{c + glm::vec3(-a, -a, h), c + glm::vec3(a, -a, h), c + glm::vec3(a, a, h), c + glm::vec3(-a, a, h)},
                          {0, 0, -1},
                          "textures/test/panel"});
    LitMap lit = lightMap(m.write(t.path(), "panel"), "-hdr");
    const GridLayout g = layoutGrid(lit.run.bsp, {64, 64, 128});
    ASSERT_EQ(cellAt(g, c), i);
    const GridSample& s = lit.run.grid[i];
    ASSERT_TRUE(s.valid);
    const float add = 100.0f * 3.0f * 0.25f;  // value x q3map2's form factor scale x area scale
    const double X = a / h, r = X / std::sqrt(1 + X * X);
    const double up = add * (4 / 3.14159265358979) * r * std::atan(r);
    // A side face (+X): the half of the square with x > c.x, cos at the element x / d, at the
    // emitter h / d, over pi d^2.
    double side = 0;
    const int n = 400;
    for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
            const double x = (u + 0.5) * a / n, y = -a + (v + 0.5) * 2 * a / n;
            const double d2 = x * x + y * y + double(h) * h;
            side += (x / std::sqrt(d2)) * (h / std::sqrt(d2)) / (3.14159265358979 * d2) * (a / n) * (2 * a / n);
        }
    side *= add;
    std::printf("square emitter: up %.3f (analytic %.3f), sides %.3f %.3f %.3f %.3f (integral %.3f), down %.3f\n",
                double(s.cube[4].x), up, double(s.cube[0].x), double(s.cube[1].x), double(s.cube[2].x),
                double(s.cube[3].x), side, double(s.cube[5].x));
    EXPECT_NEAR(s.cube[4].x, up, 0.02 * up);
    for (size_t f : {0, 1, 2, 3}) EXPECT_NEAR(s.cube[f].x, side, 0.02 * side) << "face " << f;
    EXPECT_NEAR(s.cube[5].x, 0.0f, 1e-3f);
}

// -gridfit cube: lump 15's values fitted to the cube. In the furnace the
// cube is the same on every face: all ambient, no directed light, no error.
// A single light along +x: its cube is c n_x^2 on the +x half, whose
// least-squares fit by A + D max(0, n_x) is A = 0 (clamped), D = the
// integral of c n_x^3 over that of n_x^2 on the hemisphere, 3c/4.
TEST(AmbientCube, GridFitCubeFitsTheEnginesModelToTheCube) {
    TempDir t;
    const std::filesystem::path bsp = furnaceMap(t, 128);
    LitMap lit = lightMap(bsp, "-gridfit cube");
    const GridLayout g = layoutGrid(lit.run.bsp, {64, 64, 128});
    const GridSample& s = lit.run.grid[cellAt(g, {-64, -128, 256})];
    ASSERT_TRUE(s.valid);
    EXPECT_NEAR(s.ambient.x, s.cube[0].x, 0.01f * s.cube[0].x);
    EXPECT_NEAR(s.directed.x, 0.0f, 0.01f * s.cube[0].x);
    EXPECT_LT(s.fitError, 0.01f);
    TempDir t2;
    LitMap one = pointRoom(t2, {100, 0, 128}, "-gridfit cube");
    const GridSample& p = one.run.grid[cellAt(layoutGrid(one.run.bsp, {64, 64, 128}), {0, 0, 128})];
    EXPECT_NEAR(p.dir.x, 1.0f, 1e-3f);
    EXPECT_NEAR(p.ambient.x, 0.0f, 1e-3f * p.cube[0].x);
    EXPECT_NEAR(p.directed.x, 0.75f * p.cube[0].x, 0.01f * p.cube[0].x);
    EXPECT_GT(p.fitError, 0.0f);  // a cube's n_a^2 lobe is not the engine's cosine lobe
}
