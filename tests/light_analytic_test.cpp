// The light stage against analytic results in small rooms built in code:
// inverse square and cosine law, linear falloff, spot cone edges, a sun
// through a hole, an area light against the disk form factor, alphashadow.
#include <gtest/gtest.h>

#include "debug_colours.h"

#include <cstring>
#include <set>

#include <cmath>
#include <map>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/test_support.h"
#include "bsp/bsp_file.h"
#include "image/tga_write.h"
#include <stb/stb_image_write.h>
#include "light_dirt.h"
#include "light_filter.h"
#include "light_phong.h"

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
	q3map_sun 1 1 1 100 0 60
	q3map_lightRGB 1 1 1
}

textures/test/grate
{
	surfaceparm alphashadow
	surfaceparm trans
	{
		map textures/test/grate.tga
		blendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA
	}
	{
		map $lightmap
	}
}

textures/test/lamp
{
	q3map_surfacelight 1000
	q3map_lightRGB 1 1 1
	q3map_lightSubdivide 4096
	q3map_backsplash 0 0
	{
		map $lightmap
	}
}
)";

std::vector<glm::vec3> disk(glm::vec3 centre, float radius, int sides) {
    std::vector<glm::vec3> v;
    for (int i = 0; i < sides; ++i) {
        float a = 6.28318530718f * float(i) / float(sides);
        v.push_back(centre + glm::vec3(radius * std::cos(a), radius * std::sin(a), 0));
    }
    return v;
}

}  // namespace

TEST(LightAnalytic, PointLightInverseSquareAndCosine) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "point"), "");
    const float photons = 300.0f * 7500.0f;
    // Floor (cosine of the angle from vertical) and a wall (of the angle
    // from horizontal).
    struct Probe {
        glm::vec3 p, n;
    };
    const Probe probes[] = {{{0, 32, 0}, {0, 0, 1}},    {{64, 32, 0}, {0, 0, 1}},  {{160, 32, 0}, {0, 0, 1}},
                            {{256, 32, 0}, {0, 0, 1}},  {{320, 32, 0}, {0, 0, 1}}, {{512, 0, 100}, {-1, 0, 0}},
                            {{512, 200, 300}, {-1, 0, 0}}};
    for (const Probe& pr : probes) {
        auto p = probeLuxel(lit.run, lit.run.bsp, pr.p, pr.n);
        ASSERT_TRUE(p.has_value());
        EXPECT_LT(glm::length(p->origin - pr.p), 16.0f) << "the probe found a luxel of that surface";
        glm::vec3 toLight = glm::vec3(0, 0, 200) - p->origin;
        float d = glm::length(toLight);
        float expected = photons / (d * d) * glm::dot(p->normal, toLight / d);
        EXPECT_NEAR(p->value.x, expected, 0.01f * expected) << "at " << pr.p.x << " " << pr.p.y << " " << pr.p.z;
        EXPECT_NEAR(p->value.y, p->value.x, 1e-3f);
    }
}

TEST(LightAnalytic, AreaLightMatchesTheDiskFormFactor) {
    // A disk emitter of radius R facing down at height H over the floor: at
    // a floor point on its axis the form factor is R^2 / (h^2 + R^2), and
    // q3map2's surface light gives value * 3 * 0.25 * F.
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    const float R = 96, H = 300;
    m.polygons.push_back({disk({0, 0, H}, R, 64), {0, 0, -1}, "textures/test/lamp"});
    LitMap lit = lightMap(m.write(t.path(), "disk"), "");
    auto p = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(p.has_value());
    float h = H - p->origin.z;
    float F = R * R / (h * h + R * R);
    float expected = 1000.0f * 3.0f * 0.25f * F;
    EXPECT_NEAR(p->value.x, expected, 0.01f * expected) << "h=" << h;
    // Off axis the value falls off smoothly; far corners get much less.
    auto q = probeLuxel(lit.run, lit.run.bsp, {400, 400, 0}, {0, 0, 1});
    ASSERT_TRUE(q.has_value());
    EXPECT_LT(q->value.x, p->value.x * 0.2f);
    EXPECT_GT(q->value.x, 0.0f);
}

TEST(LightAnalytic, LinearLightFallsOffByDistance) {
    // spawnflags 1: add = cos * photons / 8000 - distance * fade, no angle term.
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n\"spawnflags\" \"1\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "linear"), "");
    for (float x : {0.0f, 100.0f, 180.0f}) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        float d = glm::length(glm::vec3(0, 0, 200) - p->origin);
        float expected = std::max(0.0f, 300.0f * 7500.0f / 8000.0f - d);
        EXPECT_NEAR(p->value.x, expected, 0.01f * expected + 0.05f) << "x=" << x;
    }
    auto far = probeLuxel(lit.run, lit.run.bsp, {400, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(far.has_value());
    EXPECT_FLOAT_EQ(far->value.x, 0.0f);  // beyond 281 units nothing arrives
}

TEST(LightAnalytic, SpotConeEdges) {
    // A spot at height 300 aimed at the floor, radius 64: the cone's radius at
    // distance D along the axis is (64 + 16) / 300 * D, fading linearly over
    // its outer 32 units.
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 300\"\n\"light\" \"300\"\n\"target\" \"t1\"\n}\n"
                 "{\n\"classname\" \"target_position\"\n\"origin\" \"0 0 0\"\n\"targetname\" \"t1\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "spot"), "");
    const float photons = 300.0f * 7500.0f;
    float lastLit = -1, firstDark = 1e9f;
    for (float x = 0; x <= 160; x += 8) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        glm::vec3 toLight = glm::vec3(0, 0, 300) - p->origin;
        float d = glm::length(toLight), along = 300 - p->origin.z;
        float radiusAtDist = 80.0f / 300.0f * along, r = glm::length(glm::vec2(p->origin.x, p->origin.y));
        float expected = photons / (d * d) * (toLight.z / d);
        if (r >= radiusAtDist) expected = 0;
        else if (r > radiusAtDist - 32) expected *= (radiusAtDist - r) / 32;
        EXPECT_NEAR(p->value.x, expected, 0.01f * expected + 0.05f) << "r=" << r;
        if (p->value.x > 0) lastLit = r;
        else firstDark = std::min(firstDark, r);
    }
    EXPECT_LT(lastLit, 80.0f);   // the edge lies at about 79.7 units
    EXPECT_GT(firstDark, 72.0f);
}

// A sky-lit room with a roof slab (z0 .. z0 + 16) that has a 128-unit
// square hole over the origin.
BoxMap sunHoleRoom(float z0) {
    BoxMap m;
    m.mins = {-768, -768, 0};
    m.maxs = {768, 768, 512};
    m.ceilingShader = "textures/test/sky";
    const float z1 = z0 + 16;
    m.solids.push_back({{-768, -768, z0}, {-64, 768, z1}});
    m.solids.push_back({{64, -768, z0}, {768, 768, z1}});
    m.solids.push_back({{-64, -768, z0}, {64, -64, z1}});
    m.solids.push_back({{-64, 64, z0}, {64, 768, z1}});
    return m;
}

TEST(LightAnalytic, SunThroughAHoleCastsTheRightShadowEdges) {
    // Sky ceiling, a roof slab under it with a 128-unit hole, a sun at 60
    // degrees elevation along +x: the floor is lit where a ray towards the sun
    // passes the hole, x in (-64 - 230.4, 64 - 230.4) at y = 0.
    TempDir t;
    writeShaders(t.path(), kShaders);
    const float z0 = 400;
    BoxMap m = sunHoleRoom(z0);
    LitMap lit = lightMap(m.write(t.path(), "sun"), "");
    const float sunAdd = 100.0f * std::sin(glm::radians(60.0f));
    int litCount = 0, darkCount = 0;
    float litMin = 1e9f, litMax = -1e9f;
    for (float x = -400; x <= 0; x += 4) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        float xs = p->origin.x + (z0 - p->origin.z) / std::tan(glm::radians(60.0f));
        bool inside = xs > -64 && xs < 64;
        float margin = std::fabs(std::fabs(xs) - 64);
        if (margin < 2) continue;  // on the edge itself
        if (inside) {
            EXPECT_NEAR(p->value.x, sunAdd, 0.01f * sunAdd) << "x=" << p->origin.x;
            ++litCount;
            litMin = std::min(litMin, p->origin.x);
            litMax = std::max(litMax, p->origin.x);
        } else {
            EXPECT_LT(p->value.x, 0.01f) << "x=" << p->origin.x;
            ++darkCount;
        }
    }
    EXPECT_GT(litCount, 10);
    EXPECT_GT(darkCount, 10);
    // The lit band is the hole moved along the sun by z0 / tan(60): from
    // -294.4 to -166.4 on the floor, within a luxel (16 units) of each edge.
    EXPECT_NEAR(litMin, -64.0f - z0 / std::tan(glm::radians(60.0f)), 16.0f);
    EXPECT_NEAR(litMax, 64.0f - z0 / std::tan(glm::radians(60.0f)), 16.0f);
}

TEST(LightAnalytic, AlphaShadowPassesTheTransparentFraction) {
    // A grate whose texture alpha is 128 between a point light and the floor
    // lets 1 - 128/255 of the light through.
    TempDir t;
    writeShaders(t.path(), kShaders);
    std::vector<uint8_t> px(8 * 8 * 4, 200);
    for (size_t i = 3; i < px.size(); i += 4) px[i] = 128;
    std::string tga;
    stbi_write_tga_to_func([](void* c, void* d, int n) { static_cast<std::string*>(c)->append(static_cast<char*>(d), size_t(n)); },
                           &tga, 8, 8, 4, px.data());
    writeFile(t / "baseq3/textures/test/grate.tga", tga);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    m.quads.push_back({{{-128, -128, 100}, {128, -128, 100}, {128, 128, 100}, {-128, 128, 100}}, "textures/test/grate"});
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 300\"\n\"light\" \"300\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "grate"), "");
    auto under = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto beside = probeLuxel(lit.run, lit.run.bsp, {0, 400, 0}, {0, 0, 1});
    ASSERT_TRUE(under.has_value() && beside.has_value());
    auto unshadowed = [](const glm::vec3& o) {
        glm::vec3 l = glm::vec3(0, 0, 300) - o;
        float d = glm::length(l);
        return 300.0f * 7500.0f / (d * d) * (l.z / d);
    };
    EXPECT_NEAR(under->value.x, unshadowed(under->origin) * (1 - 128.0f / 255.0f), 0.01f * unshadowed(under->origin));
    EXPECT_NEAR(beside->value.x, unshadowed(beside->origin), 0.01f * unshadowed(beside->origin));
}

TEST(LightAnalytic, ByteIdenticalForOneAndTwoThreads) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.solids.push_back({{-32, -32, 0}, {32, 32, 128}});
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"100 60 200\"\n\"light\" \"400\"\n\"_deviance\" \"8\"\n\"_samples\" \"4\"\n}\n";
    m.polygons.push_back({disk({-150, 0, 255}, 40, 12), {0, 0, -1}, "textures/test/lamp"});
    auto path = m.write(t.path(), "threads");
    LitMap a = lightMap(path, "-super 2 -samples 2 -dirty -filter", 1);
    LitMap b = lightMap(path, "-super 2 -samples 2 -dirty -filter", 2);
    EXPECT_EQ(serializeBsp(a.run.bsp), serializeBsp(b.run.bsp));
    // The pillar shadows the floor behind it (seen from the light).
    auto shadowed = probeLuxel(a.run, a.run.bsp, {-80, -48, 0}, {0, 0, 1});
    auto open = probeLuxel(a.run, a.run.bsp, {150, 100, 0}, {0, 0, 1});
    ASSERT_TRUE(shadowed && open);
    EXPECT_LT(shadowed->value.x, open->value.x * 0.5f);
}

TEST(LightFeatures, FloodlightBrightensOpenAreasMoreThanCorners) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 1024};
    auto path = m.write(t.path(), "flood");
    LitMap dark = lightMap(path, "");
    LitMap flood = lightMap(path, "-floodlight");
    auto centreDark = probeLuxel(dark.run, dark.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto centre = probeLuxel(flood.run, flood.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto corner = probeLuxel(flood.run, flood.run.bsp, {500, 500, 0}, {0, 0, 1});
    ASSERT_TRUE(centreDark && centre && corner);
    EXPECT_EQ(centreDark->value.x, 0.0f);
    // Default colour (0.94 0.94 1) normalised, intensity 128: the open centre
    // of a 1024-unit-high room sees about as far as the ray range.
    EXPECT_GT(centre->value.z, 100.0f);
    EXPECT_LE(centre->value.z, 128.0f + 1e-3f);
    EXPECT_NEAR(centre->value.x / centre->value.z, 0.94f, 1e-4f);
    EXPECT_LT(corner->value.z, centre->value.z * 0.8f);
}

// q3map2's floodlight ray counts the distance to where it enters the
// world's solid, whatever it met before: a detail slab (a brush that fills
// no solid leaf) hanging 64 units over the floor takes nothing from the
// floor under it, while the room's walls, 64 units from a luxel beside one,
// do take their share.
TEST(LightFeatures, FloodlightRaysCountTheWorldsSolidAsQ3map2Does) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    // Every ray meets the walls or the ceiling within the 1024-unit range.
    BoxMap open;
    open.mins = {-512, -512, 0};
    open.maxs = {512, 512, 512};
    BoxMap slab = open;
    BoxSolid s;
    s.mins = {-256, -256, 64};
    s.maxs = {256, 256, 72};
    slab.solids.push_back(s);
    LitMap a = lightMap(open.write(t.path(), "open"), "-floodlight");
    LitMap b = lightMap(slab.write(t.path(), "slab"), "-floodlight");
    auto centreOpen = probeLuxel(a.run, a.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto centreSlab = probeLuxel(b.run, b.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto nearWall = probeLuxel(a.run, a.run.bsp, {448, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(centreOpen && centreSlab && nearWall);
    EXPECT_GT(centreOpen->value.z, 50.0f);
    EXPECT_NEAR(centreSlab->value.z, centreOpen->value.z, 1e-3f);
    EXPECT_LT(nearWall->value.z, centreOpen->value.z * 0.95f);
}

// -sunonly keeps only sun and sky light: in a sky-lit room with a point
// light, a floor luxel under the open sky keeps the sun's share and loses
// the point light's; -lowquality (q3map2's traces nothing) takes the
// floodlight away.
TEST(LightFeatures, SunOnlyAndLowQualityFloodlightAsQ3map2s) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    m.ceilingShader = "textures/test/sky";
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
    const auto path = m.write(t.path(), "sunonly");
    LitMap all = lightMap(path, "-fast");
    LitMap sun = lightMap(path, "-fast -sunonly");
    BoxMap noPoint = m;
    noPoint.entities.clear();
    LitMap sky = lightMap(noPoint.write(t.path(), "sky"), "-fast");
    auto a = probeLuxel(all.run, all.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto b = probeLuxel(sun.run, sun.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto c = probeLuxel(sky.run, sky.run.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(a && b && c);
    EXPECT_GT(a->value.x, b->value.x + 10);
    EXPECT_NEAR(b->value.x, c->value.x, 1e-3f);
    LitMap flood = lightMap(path, "-fast -floodlight");
    LitMap low = lightMap(path, "-fast -floodlight -lowquality");
    auto f = probeLuxel(flood.run, flood.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto l = probeLuxel(low.run, low.run.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(f && l);
    EXPECT_GT(f->value.x, a->value.x + 1);
    EXPECT_NEAR(l->value.x, a->value.x, 1e-3f);
}

// -backsplash F D: a surface light's backsplash (the light thrown back
// from its own face, 0.05 of it by default, 23 units out) scales with F;
// a shader's q3map_backsplash keeps its own. The lamp shader has
// q3map_backsplash 0 0; a panel without it lights the ceiling around it
// only through its backsplash.
TEST(LightFeatures, BacksplashScalesTheDefaultFraction) {
    TempDir t;
    writeShaders(t.path(), std::string(kShaders) + "\ntextures/test/panel\n{\n\tq3map_surfacelight 10000\n\t{\n\t\tmap "
                                                   "$lightmap\n\t}\n}\n");
    BoxMap m;
    m.polygons.push_back({disk({0, 0, 250}, 32, 12), {0, 0, -1}, "textures/test/panel"});
    const auto path = m.write(t.path(), "splash");
    auto ceiling = [&](const std::string& options) {
        LitMap lit = lightMap(path, options);
        auto p = probeLuxel(lit.run, lit.run.bsp, {100, 0, 256}, {0, 0, -1});
        EXPECT_TRUE(p) << options;
        return p ? p->value.x : -1.0f;
    };
    // (Not -fast: its cut-off drops the dim backsplash at this distance.)
    const float none = ceiling("-backsplash 0 -999");
    const float normal = ceiling("");
    const float twice = ceiling("-backsplash 2 -999");
    EXPECT_GT(normal, none + 1);
    EXPECT_NEAR(twice - none, 2 * (normal - none), 0.02f * (normal - none) + 0.01f);
}

// -rawlightmapsizelimit N: a projected lightmap's sides at most N luxels,
// its sample size grown until they fit.
TEST(LightFeatures, RawLightmapSizeLimitGrowsTheSampleSize) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    const auto path = m.write(t.path(), "limit");
    LitMap plain = lightMap(path, "-fast");
    LitMap limited = lightMap(path, "-fast -rawlightmapsizelimit 8");
    int widest = 0, grown = 0;
    for (const RawLightmap& r : limited.run.layout.raws) {
        widest = std::max({widest, r.width, r.height});
        grown += r.sampleSize > 16;
    }
    int plainWidest = 0;
    for (const RawLightmap& r : plain.run.layout.raws) plainWidest = std::max({plainWidest, r.width, r.height});
    EXPECT_GT(plainWidest, 8);
    EXPECT_LE(widest, 8);
    EXPECT_GT(grown, 0);
}

// -fillpink paints exactly the texels no lightmap took; -fill leaves every
// used texel as it was and grows the used colours into the others.
TEST(LightFeatures, FillAndFillPinkTouchOnlyUnusedTexels) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    const auto path = m.write(t.path(), "fill");
    const LitMap plain = lightMap(path, "-fast");
    const LitMap pink = lightMap(path, "-fast -fillpink");
    const LitMap fill = lightMap(path, "-fast -fill");
    const std::vector<uint8_t>& a = plain.run.bsp.lightmaps;
    const std::vector<uint8_t>& p = pink.run.bsp.lightmaps;
    const std::vector<uint8_t>& f = fill.run.bsp.lightmaps;
    ASSERT_EQ(a.size(), p.size());
    ASSERT_EQ(a.size(), f.size());
    size_t unused = 0, grown = 0;
    for (size_t i = 0; i < a.size(); i += 3) {
        const bool isPink = p[i] == 255 && p[i + 1] == 0 && p[i + 2] == 255;
        if (!isPink) {
            EXPECT_EQ(std::memcmp(&p[i], &a[i], 3), 0) << i;
            EXPECT_EQ(std::memcmp(&f[i], &a[i], 3), 0) << i;
            continue;
        }
        ++unused;
        EXPECT_EQ(a[i] + a[i + 1] + a[i + 2], 0) << i;
        grown += f[i] + f[i + 1] + f[i + 2] > 0;
    }
    EXPECT_GT(unused, 1000u);
    EXPECT_GT(grown, unused / 2);
}

// q3map2's debug colourings: each replaces the light of every mapped luxel
// with its colour (and a lightmap of several surfaces shares one), -border
// paints the edges, -debugdeluxe shows the deluxe page.
TEST(LightFeatures, DebugColouringsGiveQ3map2sColours) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    const auto path = m.write(t.path(), "debug");
    auto mapped = [](const LitMap& lit, auto&& check) {
        size_t n = 0;
        for (size_t r = 0; r < lit.run.layout.raws.size(); ++r) {
            const RawLightmap& raw = lit.run.layout.raws[r];
            for (size_t i = 0; i < raw.luxelCount(); ++i)
                if (raw.samples[i].cluster >= 0) {
                    check(r, raw, i, lit.run.stores[r].light[i]);
                    ++n;
                }
        }
        return n;
    };
    LitMap surfaces = lightMap(path, "-fast -debugsurfaces");
    EXPECT_GT(mapped(surfaces, [](size_t r, const RawLightmap&, size_t, const glm::vec3& c) {
                  EXPECT_EQ(c, debugColour(r)) << r;
              }),
              1000u);
    LitMap normals = lightMap(path, "-fast -normalmap");
    mapped(normals, [](size_t, const RawLightmap& raw, size_t i, const glm::vec3& c) {
        EXPECT_NEAR(glm::length(c - (raw.samples[i].normal + 1.0f) * 127.5f), 0, 1e-3f);
    });
    LitMap axis = lightMap(path, "-fast -debugaxis");
    mapped(axis, [](size_t, const RawLightmap& raw, size_t, const glm::vec3& c) {
        glm::vec3 want(127.5f);
        want[raw.axis] = 255;
        EXPECT_EQ(c, want);
    });
    LitMap cluster = lightMap(path, "-fast -debugcluster");
    mapped(cluster, [](size_t, const RawLightmap& raw, size_t i, const glm::vec3& c) {
        EXPECT_EQ(c, debugColour(size_t(raw.samples[i].cluster)));
    });
    LitMap dn = lightMap(path, "-fast -debugnormals");
    mapped(dn, [](size_t, const RawLightmap& raw, size_t i, const glm::vec3& c) {
        EXPECT_NEAR(glm::length(c - (raw.samples[i].normal * 127.0f + 127.0f)), 0, 1e-3f);
    });
    LitMap border = lightMap(path, "-fast -border");
    size_t red = 0;
    mapped(border, [&](size_t, const RawLightmap& raw, size_t i, const glm::vec3& c) {
        const int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
        if (x == 0 || y == 0 || x == raw.width - 1 || y == raw.height - 1) {
            EXPECT_EQ(c, glm::vec3(255, 0, 0));
            ++red;
        }
    });
    EXPECT_GT(red, 50u);
    LitMap deluxe = lightMap(path, "-fast -debugdeluxe");
    size_t odd = 0;
    for (const BspSurface& s : deluxe.run.bsp.surfaces)
        if (s.lightmapNum >= 0) {
            EXPECT_EQ(s.lightmapNum % 2, 1);
            ++odd;
        }
    EXPECT_GT(odd, 0u);
}

// -cpma: a lightmapped surface's vertex colours come from light at the
// vertices themselves, unshadowed, instead of from its lightmap: a floor
// corner a block hides from the light is dark in the lightmap's colours and
// lit as the inverse square says with -cpma.
TEST(LightFeatures, CpmaLightsLightmappedVertexesUnshadowed) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
    m.solids.push_back({{-150, -150, 70}, {-90, -90, 130}});
    const auto path = m.write(t.path(), "cpma");
    auto cornerColour = [&](const std::string& options) {
        LitMap lit = lightMap(path, options);
        for (const BspDrawVert& v : lit.run.bsp.drawVerts)
            if (v.xyz.x == -256 && v.xyz.y == -256 && v.xyz.z == 0 && v.normal.z > 0.5f) return int(v.color[0]);
        return -1;
    };
    const int shadowed = cornerColour("-fast");
    const int direct = cornerColour("-fast -cpma");
    ASSERT_GE(shadowed, 0);
    // 300 * 7500 * cos / d^2 at the corner: d^2 = 2 * 256^2 + 200^2, cos = 200 / d.
    const float d2 = 2 * 256.0f * 256.0f + 200.0f * 200.0f;
    const float want = 300 * 7500 * (200 / std::sqrt(d2)) / d2;
    EXPECT_LT(shadowed, 2);
    EXPECT_NEAR(float(direct), want, 1.5f);
}

// -approx N: a lightmap whose light the vertex colours give within N steps
// is dropped for vertex light. A room lit only by _minlight is flat: every
// lightmap goes. A point light near the floor makes the floor's luxels differ
// from what its corner colours interpolate: the floor keeps its lightmap.
TEST(LightFeatures, ApproxDropsOnlyLightmapsTheVertexesGive) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap flat;
    flat.worldspawnKeys = "\"_minlight\" \"40\"\n";
    LitMap a = lightMap(flat.write(t.path(), "flat"), "-fast -approx 2");
    for (const BspSurface& s : a.run.bsp.surfaces) EXPECT_EQ(s.lightmapNum, kLightmapByVertex);
    EXPECT_TRUE(a.run.bsp.lightmaps.empty());
    BoxMap lamp;
    lamp.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 32\"\n\"light\" \"300\"\n}\n";
    const auto path = lamp.write(t.path(), "lamp");
    LitMap b = lightMap(path, "-fast -approx 2");
    LitMap c = lightMap(path, "-fast");
    auto floorPage = [](const LitMap& lit) {
        for (const BspSurface& s : lit.run.bsp.surfaces)
            if (s.lightmapVecs[2].z > 0.5f) return s.lightmapNum;
        return -100;
    };
    EXPECT_GE(floorPage(b), 0);
    EXPECT_GE(floorPage(c), 0);
}

TEST(LightFeatures, PhongSharesNormalsWithinTheShadeAngle) {
    Bsp b = BoxMap().build();
    std::vector<SurfaceSettings> s(b.surfaces.size());
    for (auto& x : s) x.shadeAngleDegrees = 100;
    std::vector<Vec3f> smooth = smoothNormals(b, s);
    // A room corner: three faces meet, each at 90 degrees to the others.
    size_t found = 0;
    for (size_t i = 0; i < b.drawVerts.size(); ++i) {
        const Vec3f& p = b.drawVerts[i].xyz;
        if (p.x == -256 && p.y == -256 && p.z == 0) {
            EXPECT_NEAR(smooth[i].x, 1 / std::sqrt(3.0f), 1e-5f);
            EXPECT_NEAR(smooth[i].y, 1 / std::sqrt(3.0f), 1e-5f);
            EXPECT_NEAR(smooth[i].z, 1 / std::sqrt(3.0f), 1e-5f);
            ++found;
        }
    }
    EXPECT_EQ(found, 3u);
    for (auto& x : s) x.shadeAngleDegrees = 60;  // 90-degree edges stay sharp
    std::vector<Vec3f> sharp = smoothNormals(b, s);
    for (size_t i = 0; i < b.drawVerts.size(); ++i) EXPECT_FLOAT_EQ(sharp[i].z, b.drawVerts[i].normal.z);
}

// q3map2 gathers coincident vertices greedily in index order: the first
// not yet smoothed takes the later ones within the shade angle of its own
// normal, and those leave the pool. With normals 0, 40 and 80 degrees from z
// at a 50-degree angle, the first two share their mean and the third keeps
// its own (a per-vertex average would have smoothed all three).
TEST(LightFeatures, PhongGathersGreedilyAsQ3map2Does) {
    Bsp b;
    auto dir = [](float deg) {
        const float r = deg * 3.14159265f / 180.0f;
        return Vec3f{std::sin(r), 0, std::cos(r)};
    };
    for (float deg : {0.0f, 40.0f, 80.0f}) {
        BspDrawVert v{};
        v.xyz = {10, 20, 30};
        v.normal = dir(deg);
        b.drawVerts.push_back(v);
        BspSurface surf{};
        surf.surfaceType = SurfacePlanar;
        surf.firstVert = int(b.drawVerts.size()) - 1;
        surf.numVerts = 1;
        b.surfaces.push_back(surf);
    }
    std::vector<SurfaceSettings> s(3);
    for (auto& x : s) x.shadeAngleDegrees = 50;
    std::vector<Vec3f> n = smoothNormals(b, s);
    const Vec3f mean = dir(20);
    for (int k : {0, 1}) {
        EXPECT_NEAR(n[size_t(k)].x, mean.x, 1e-5f) << k;
        EXPECT_NEAR(n[size_t(k)].z, mean.z, 1e-5f) << k;
    }
    EXPECT_FLOAT_EQ(n[2].x, dir(80).x);
    // Without a shade angle on the third surface (0: its shader has none
    // and -shadeangle was not given), the first two still pair up.
    s[2].shadeAngleDegrees = 0;
    n = smoothNormals(b, s);
    EXPECT_NEAR(n[1].x, mean.x, 1e-5f);
    EXPECT_FLOAT_EQ(n[2].x, dir(80).x);
}

// -shade smooths only at a shader's q3map_shadeAngle or -shadeangle's
// angle, and nothing is smoothed without -shade (q3map2's light stage): the
// room's walls use a shader with q3map_shadeAngle 120, its ceiling one
// without.
TEST(LightFeatures, ShadeAnglesComeFromTheShaderOnlyWithShade) {
    TempDir t;
    writeShaders(t.path(), std::string(kShaders) + "\ntextures/test/smooth\n{\n\tq3map_shadeAngle 120\n\t{\n\t\tmap "
                                                   "$lightmap\n\t}\n}\n");
    BoxMap m;
    m.wallShader = "textures/test/smooth";
    m.ceilingShader = "textures/test/wall";
    const auto path = m.write(t.path(), "shade");
    auto angles = [&](const std::string& options) {
        LitMap lit = lightMap(path, options);
        std::set<float> out;
        for (const SurfaceSettings& ss : lit.run.settings)
            if (ss.lighting == SurfaceLighting::Lightmap) out.insert(ss.shadeAngleDegrees);
        return out;
    };
    EXPECT_EQ(angles("-fast"), (std::set<float>{0}));
    EXPECT_EQ(angles("-fast -shade"), (std::set<float>{0, 120}));
    EXPECT_EQ(angles("-fast -shadeangle 60"), (std::set<float>{60, 120}));
    EXPECT_EQ(angles("-fast -shadeangle 0"), (std::set<float>{0}));
}

// -randomsamples: the same stamps refined, each edge luxel the mean of
// q3map2's preset 16 random sub-samples, away from the edges untouched, and
// the same bytes at one thread as at two.
TEST(LightAnalytic, RandomSamplesRefineOnlyShadowEdgesAndRepeat) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const float z0 = 400;
    BoxMap m = sunHoleRoom(z0);
    std::filesystem::path bsp = m.write(t.path(), "sun");
    LitMap plain = lightMap(bsp, "");
    LitMap random = lightMap(bsp, "-randomsamples", 2);
    LitMap again = lightMap(bsp, "-randomsamples", 1);
    EXPECT_EQ(random.run.bsp.lightmaps, again.run.bsp.lightmaps);
    const float sunAdd = 100.0f * std::sin(glm::radians(60.0f));
    int edge = 0, between = 0, far = 0;
    for (float x = -400; x <= 0; x += 4) {
        auto a = probeLuxel(plain.run, plain.run.bsp, {x, 0, 0}, {0, 0, 1});
        auto b = probeLuxel(random.run, random.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(a && b);
        float xs = a->origin.x + (z0 - a->origin.z) / std::tan(glm::radians(60.0f));
        float margin = std::fabs(std::fabs(xs) - 64);
        if (margin > 40) {
            EXPECT_EQ(a->value.x, b->value.x) << "x=" << a->origin.x;
            ++far;
        } else if (b->value.x != a->value.x) {
            ++edge;
            between += b->value.x > 0.02f * sunAdd && b->value.x < 0.98f * sunAdd;
        }
    }
    EXPECT_GT(far, 20);
    EXPECT_GE(edge, 2);
    EXPECT_GE(between, 2);
}

TEST(LightAnalytic, AdaptiveSamplesRefineOnlyShadowEdges) {
    // The sun-through-a-hole room of the test above, with and without
    // -samples 2: luxels away from the hole's shadow edges keep their value
    // exactly; luxels on an edge (a 2x2 stamp the sun lights partly) become
    // an average of five samples, strictly between dark and lit.
    TempDir t;
    writeShaders(t.path(), kShaders);
    const float z0 = 400;
    BoxMap m = sunHoleRoom(z0);
    std::filesystem::path bsp = m.write(t.path(), "sun");
    LitMap plain = lightMap(bsp, "");
    LitMap adaptive = lightMap(bsp, "-samples 2");
    const float sunAdd = 100.0f * std::sin(glm::radians(60.0f));
    int edge = 0, between = 0, far = 0;
    for (float x = -400; x <= 0; x += 4) {
        auto a = probeLuxel(plain.run, plain.run.bsp, {x, 0, 0}, {0, 0, 1});
        auto b = probeLuxel(adaptive.run, adaptive.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(a && b);
        ASSERT_EQ(a->index, b->index);
        float xs = a->origin.x + (z0 - a->origin.z) / std::tan(glm::radians(60.0f));
        float margin = std::fabs(std::fabs(xs) - 64);
        if (margin > 40) {  // more than two luxels from an edge
            EXPECT_EQ(a->value.x, b->value.x) << "x=" << a->origin.x;
            ++far;
        } else if (b->value.x != a->value.x) {
            ++edge;
            between += b->value.x > 0.02f * sunAdd && b->value.x < 0.98f * sunAdd;
        }
    }
    EXPECT_GT(far, 20);
    EXPECT_GE(edge, 2);
    EXPECT_GE(between, 2);
}

// -samplessearchboxsize B: a refined luxel's four sub-samples sit B quarter
// luxels off its centre along both lightmap axes. In the sun-through-a-hole
// room, a luxel that -samples 2 changes is then exactly the mean of its own
// light and its four sub-samples', each lit or not as the ray to the sun
// passes the hole (inside it at the slab's bottom and top faces): at B = 1
// and B = 2 alike, with different luxels and values for the two.
TEST(LightAnalytic, SamplesSearchBoxSetsTheSubSampleOffsets) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const float z0 = 400;
    BoxMap m = sunHoleRoom(z0);
    std::filesystem::path bsp = m.write(t.path(), "sun");
    LitMap plain = lightMap(bsp, "");
    const float sunAdd = 100.0f * std::sin(glm::radians(60.0f));
    const float run = 1.0f / std::tan(glm::radians(60.0f));
    auto litAt = [&](float x, float z) {
        const float bottom = x + (z0 - z) * run, top = x + (z0 + 16 - z) * run;
        return bottom > -64 && bottom < 64 && top > -64 && top < 64 ? 1.0f : 0.0f;
    };
    std::map<int, std::vector<float>> changed;
    for (int box : {1, 2}) {
        LitMap refined = lightMap(bsp, "-samples 2 -samplessearchboxsize " + std::to_string(box));
        const float offset = 0.25f * float(box) * 16.0f;
        std::set<size_t> seen;
        for (float x = -400; x <= 0; x += 4) {
            auto a = probeLuxel(plain.run, plain.run.bsp, {x, 0, 0}, {0, 0, 1});
            auto b = probeLuxel(refined.run, refined.run.bsp, {x, 0, 0}, {0, 0, 1});
            ASSERT_TRUE(a && b);
            if (b->value.x == a->value.x || !seen.insert(a->index).second) continue;
            const glm::vec3 o = a->origin;
            const float subs = 2 * litAt(o.x - offset, o.z) + 2 * litAt(o.x + offset, o.z);
            const float want = (litAt(o.x, o.z) + subs) / 5.0f * sunAdd;
            EXPECT_NEAR(b->value.x, want, 0.01f * sunAdd) << "box " << box << " x=" << o.x;
            changed[box].push_back(o.x * 1000 + b->value.x);
        }
        EXPECT_GE(changed[box].size(), size_t(box)) << "box " << box;  // the wider box reaches both edges
    }
    EXPECT_NE(changed[1], changed[2]);
}

namespace {

// A one-row raw lightmap of `w` mapped luxels (for the filter's maths).
RawLightmap rowLightmap(int w, int h = 1) {
    RawLightmap raw;
    raw.width = w;
    raw.height = h;
    raw.samples.assign(size_t(w) * size_t(h), SurfaceSample{});
    for (SurfaceSample& s : raw.samples) s.cluster = 0;
    return raw;
}

}  // namespace

TEST(LightFilter, BoxWithHalfWeightBorderOnAStep) {
    // A step from 0 to 1 between columns 4 and 5 of a 10x3 lightmap. With
    // radius 1 the column weights are 1/2, 1, 1/2 (rows cancel): column 4
    // becomes 0.5/2 = 0.25 and column 5 1.5/2 = 0.75. With radius 2 the
    // weights are 1/2, 1, 1, 1, 1/2 (sum 4): columns 3..6 become 0.5/4,
    // 1.5/4, 2.5/4, 3.5/4. Luxels away from the step keep their value.
    for (int radius : {1, 2}) {
        RawLightmap raw = rowLightmap(10, 3);
        std::vector<SampleLight> v(raw.luxelCount());
        for (int y = 0; y < 3; ++y)
            for (int x = 5; x < 10; ++x) v[size_t(y * 10 + x)].color = glm::vec3(1);
        filterLight(raw, radius, v);
        std::map<int, float> expected = radius == 1 ? std::map<int, float>{{3, 0}, {4, 0.25f}, {5, 0.75f}, {6, 1}}
                                                    : std::map<int, float>{{2, 0}, {3, 0.125f}, {4, 0.375f},
                                                                           {5, 0.625f}, {6, 0.875f}, {7, 1}};
        for (auto [x, want] : expected)
            for (int y = 0; y < 3; ++y)
                EXPECT_NEAR(v[size_t(y * 10 + x)].color.x, want, 1e-6f) << "radius " << radius << " x " << x << " y " << y;
    }
}

TEST(LightFilter, UnmappedNeighboursDoNotCount) {
    // Luxel 0 and 2 mapped, luxel 1 (between them) not: radius 1 averages
    // luxel 0 (weight 1) and nothing else, so values stay; the unmapped one
    // is left alone.
    RawLightmap raw = rowLightmap(3);
    raw.samples[1].cluster = -1;
    std::vector<SampleLight> v(3);
    v[0].color = glm::vec3(2);
    v[1].color = glm::vec3(7);
    v[2].color = glm::vec3(4);
    filterLight(raw, 1, v);
    EXPECT_FLOAT_EQ(v[0].color.x, 2);
    EXPECT_FLOAT_EQ(v[1].color.x, 7);
    EXPECT_FLOAT_EQ(v[2].color.x, 4);
}

TEST(LightFilter, RadiusFromLightShaderAndOption) {
    RawLightmap raw = rowLightmap(4);
    raw.sampleSize = 16;
    Light l;
    LightOptions opt;
    EXPECT_EQ(luxelFilterRadius(raw, l, opt.filter), 0);
    opt.filter = true;
    EXPECT_EQ(luxelFilterRadius(raw, l, opt.filter), 1);
    l.filterRadius = 70;  // 70 / 16 = 4.4 luxels
    EXPECT_EQ(luxelFilterRadius(raw, l, opt.filter), 4);
    opt.filter = false;
    l.filterRadius = 8;  // under a luxel, still filtered
    EXPECT_EQ(luxelFilterRadius(raw, l, opt.filter), 1);
    ShaderInfo si;
    si.lightmapFilterRadius = 40;  // the larger of the two wins
    raw.shader = &si;
    EXPECT_EQ(luxelFilterRadius(raw, l, opt.filter), 2);
}

TEST(LightFilter, FilterRadiusKeyBlursThatLightOnly) {
    // A room with a block on the floor and two lights: one with
    // _filterradius 64 (4 luxels of 16 units), one without. Each light's
    // luxels equal, for the filtered one, the box filter of its unfiltered
    // light, and the lightmap is their sum. -samples leaves the filtered
    // light unrefined (q3map2: filtering replaces supersampling).
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.solids.push_back({{-32, -32, 0}, {32, 32, 96}});
    const std::string a = "{\n\"classname\" \"light\"\n\"origin\" \"-160 0 160\"\n\"light\" \"200\"\n";
    const std::string b = "{\n\"classname\" \"light\"\n\"origin\" \"160 64 200\"\n\"light\" \"150\"\n}\n";
    auto lit = [&](const std::string& entities, const std::string& name, const std::string& options) {
        BoxMap mm = m;
        mm.entities = entities;
        return lightMap(mm.write(t.path(), name), options);
    };
    LitMap onlyA = lit(a + "}\n", "a", "");
    LitMap onlyAFiltered = lit(a + "\"_filterradius\" \"64\"\n}\n", "af", "-samples 3");
    LitMap onlyB = lit(b, "b", "");
    LitMap both = lit(a + "\"_filterradius\" \"64\"\n}\n" + b, "ab", "");
    const auto& layout = onlyA.run.layout;
    ASSERT_EQ(layout.raws.size(), both.run.layout.raws.size());
    size_t checked = 0, blurred = 0;
    for (size_t r = 0; r < layout.raws.size(); ++r) {
        const RawLightmap& raw = layout.raws[r];
        std::vector<SampleLight> v(raw.luxelCount());
        for (size_t i = 0; i < v.size(); ++i) v[i].color = onlyA.run.stores[r].light[i];
        filterLight(raw, 4, v);
        for (size_t i = 0; i < v.size(); ++i) {
            if (raw.samples[i].cluster < 0) continue;
            const float want = v[i].color.x;
            EXPECT_NEAR(onlyAFiltered.run.stores[r].light[i].x, want, 1e-3f + 1e-5f * want) << "raw " << r << " luxel " << i;
            const float sum = want + onlyB.run.stores[r].light[i].x;
            EXPECT_NEAR(both.run.stores[r].light[i].x, sum, 1e-3f + 1e-5f * sum) << "raw " << r << " luxel " << i;
            blurred += std::fabs(want - onlyA.run.stores[r].light[i].x) > 0.05f * (1 + want);
            ++checked;
        }
    }
    EXPECT_GT(checked, 500u);
    EXPECT_GT(blurred, 200u);  // 2521 of 4641: the block's shadow edges and the room's corners moved
}

TEST(LightFilter, FilterOptionReplacesAdaptiveSamples) {
    // With -filter every light is filtered, so -samples adds nothing.
    TempDir t;
    writeShaders(t.path(), kShaders);
    std::filesystem::path bsp = sunHoleRoom(400).write(t.path(), "sun");
    LitMap a = lightMap(bsp, "-filter");
    LitMap b = lightMap(bsp, "-filter -samples 3");
    LitMap c = lightMap(bsp, "");
    ASSERT_EQ(a.run.stores.size(), b.run.stores.size());
    size_t differ = 0;
    for (size_t r = 0; r < a.run.stores.size(); ++r) {
        EXPECT_EQ(a.run.stores[r].light, b.run.stores[r].light) << "raw " << r;
        for (size_t i = 0; i < a.run.stores[r].light.size(); ++i)
            differ += a.run.stores[r].light[i] != c.run.stores[r].light[i];
    }
    EXPECT_GT(differ, 10u);  // and -filter does change the shadow edges
}

TEST(LightFeatures, DarkSeamsCountTheAmbientTwice) {
    // A floating triangle has luxels beyond its long edge that map to
    // nothing. Next to mapped ones they take the mapped neighbours' mean;
    // with -dark the ambient counts twice more: (sum + 2 a) / (count + 2).
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.worldspawnKeys = "\"_ambient\" \"10\"\n";
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"400\"\n}\n";
    m.polygons.push_back({{{-100, -100, 64}, {100, -100, 64}, {-100, 100, 64}}, {0, 0, 1}, "textures/test/wall"});
    std::filesystem::path bsp = m.write(t.path(), "tri");
    LitMap plain = lightMap(bsp, "");
    LitMap dark = lightMap(bsp, "-dark");
    size_t seams = 0;
    for (size_t r = 0; r < plain.run.layout.raws.size(); ++r) {
        const RawLightmap& raw = plain.run.layout.raws[r];
        // The triangle's lightmap only: -dark also leaves the room's corner
        // luxels in solid instead of nudging them out (q3map2_rules_test).
        if (raw.mins.z < 60.0f || raw.maxs.z > 70.0f) continue;
        const auto& a = plain.run.stores[r].light;
        const auto& b = dark.run.stores[r].light;
        for (size_t i = 0; i < raw.luxelCount(); ++i) {
            if (raw.samples[i].cluster >= 0) {
                EXPECT_EQ(a[i], b[i]);  // mapped luxels do not change
                continue;
            }
            glm::vec3 sum(0);
            int count = 0;
            int x = int(i % size_t(raw.width)), y = int(i / size_t(raw.width));
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= raw.width || yy >= raw.height) continue;
                    size_t j = size_t(yy) * size_t(raw.width) + size_t(xx);
                    if (raw.samples[j].cluster < 0) continue;
                    sum += a[j];
                    ++count;
                }
            if (count == 0) continue;  // filled in a later pass
            EXPECT_NEAR(a[i].x, sum.x / float(count), 1e-3f);
            EXPECT_NEAR(b[i].x, (sum.x + 20.0f) / float(count + 2), 1e-3f);
            EXPECT_LT(b[i].x, a[i].x);  // the lit neighbours are brighter than the ambient
            ++seams;
        }
    }
    EXPECT_GT(seams, 5u);
}

TEST(LightmapLayout, CoplanarSurfacesShareALightmapOnlyWhenTheyTouch) {
    // Three quads on one plane with one shader: A and C share an edge, B is
    // far from both. A and C get one raw lightmap; B its own (q3map2 merges
    // surfaces whose bounds touch, so far-apart ones do not waste a mostly
    // empty rectangle).
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    auto quad = [&](float x0, float x1) {
        m.quads.push_back({{{x0, -32, 64}, {x1, -32, 64}, {x1, 32, 64}, {x0, 32, 64}}, "textures/test/wall"});
    };
    quad(-200, -150);  // A
    quad(150, 200);    // B
    quad(-150, -100);  // C
    LitMap lit = lightMap(m.write(t.path(), "quads"), "");
    const Bsp& bsp = lit.run.bsp;
    auto rawAt = [&](float x) {
        for (size_t r = 0; r < lit.run.layout.raws.size(); ++r)
            for (uint32_t si : lit.run.layout.raws[r].surfaces) {
                const BspSurface& s = bsp.surfaces[si];
                float minX = 1e9f, maxX = -1e9f, z = 0;
                for (int v = 0; v < s.numVerts; ++v) {
                    const Vec3f& p = bsp.drawVerts[size_t(s.firstVert + v)].xyz;
                    minX = std::min(minX, p.x);
                    maxX = std::max(maxX, p.x);
                    z = p.z;
                }
                if (z == 64 && minX < x && x < maxX) return int(r);
            }
        return -1;
    };
    int a = rawAt(-175), b = rawAt(175), c = rawAt(-125);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    ASSERT_GE(c, 0);
    EXPECT_EQ(a, c);
    EXPECT_NE(a, b);
    EXPECT_EQ(lit.run.layout.raws[size_t(a)].surfaces.size(), 2u);
    EXPECT_EQ(lit.run.layout.raws[size_t(b)].surfaces.size(), 1u);
    // B's lightmap covers B alone: 50 x 64 units at 16 per luxel.
    EXPECT_LE(lit.run.layout.raws[size_t(b)].width, 6);
}

TEST(LightFeatures, DirtFilterRunsInPlaceAndSkipsFullyOccludedNeighbours) {
    // A row of three mapped luxels with dirt factors 1, 0, 0.2. Luxel 0
    // ignores its fully occluded neighbour: 1. Luxel 1 counts itself and
    // both neighbours: (0 + 1 + 0.2) / 3 = 0.4. Luxel 2 sees luxel 1 already
    // filtered: (0.2 + 0.4) / 2 = 0.3.
    std::vector<SurfaceSample> samples(3);
    for (SurfaceSample& s : samples) s.cluster = 0;
    std::vector<float> dirt = {1.0f, 0.0f, 0.2f};
    filterDirt(dirt, 3, 1, samples);
    EXPECT_FLOAT_EQ(dirt[0], 1.0f);
    EXPECT_FLOAT_EQ(dirt[1], 0.4f);
    EXPECT_FLOAT_EQ(dirt[2], 0.3f);
}

namespace {

// A room under a white-sun sky (kShaders' textures/test/sky), with a patch of
// a second sky shader on a wall whose sun is red, from the same direction.
BoxMap twoSkyRoom() {
    BoxMap m;
    m.ceilingShader = "textures/test/sky";
    m.quads.push_back({{{-255, -32, 100}, {-255, 32, 100}, {-255, 32, 164}, {-255, -32, 164}}, "textures/test/redsky"});
    return m;
}

const char* kRedSky = R"(
textures/test/redsky
{
	surfaceparm sky
	surfaceparm noimpact
	surfaceparm nolightmap
	q3map_sun 1 0 0 100 0 60
}
)";

}  // namespace

// As q3map2: a shader's sun shines only through that shader's own sky
// surfaces. The floor under the white sky gets the white sun alone (red =
// green = 100 sin 60); with -onesky every sky lets every sun through and red
// doubles.
TEST(LightAnalytic, ASunShinesThroughItsOwnSkyOnly) {
    TempDir t;
    writeShaders(t.path(), std::string(kShaders) + kRedSky);
    std::filesystem::path bsp = twoSkyRoom().write(t.path(), "skies");
    const float sunAdd = 100.0f * std::sin(glm::radians(60.0f));
    LitMap own = lightMap(bsp, "");
    LitMap any = lightMap(bsp, "-onesky");
    auto a = probeLuxel(own.run, own.run.bsp, {0, 0, 0}, {0, 0, 1});
    auto b = probeLuxel(any.run, any.run.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->value.x, sunAdd, 0.01f * sunAdd);
    EXPECT_NEAR(a->value.y, sunAdd, 0.01f * sunAdd);
    EXPECT_NEAR(b->value.x, 2 * sunAdd, 0.01f * sunAdd);
    EXPECT_NEAR(b->value.y, sunAdd, 0.01f * sunAdd);
}

// q3map_skyLight takes each sun's colour from the sky box towards it: six
// faces of one colour (200 100 50) give every sun that colour over its
// largest channel, so the floor's light is 1 : 0.5 : 0.25 whatever
// q3map_lightRGB says; sample_color 0 keeps q3map_lightRGB's white.
TEST(LightAnalytic, SkyLightTakesTheSkyBoxColour) {
    for (int sample : {1, 0}) {
        TempDir t;
        std::vector<uint8_t> rgb(8 * 8 * 3);
        for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = 200, rgb[i + 1] = 100, rgb[i + 2] = 50;
        for (const char* f : {"_lf", "_rt", "_ft", "_bk", "_up", "_dn"})
            writeFile(t / (std::string("baseq3/env/box") + f + ".tga"), encodeTga24(rgb, 8, 8));
        writeShaders(t.path(), std::string(kShaders) + "\ntextures/test/domesky\n{\n\tsurfaceparm sky\n\tsurfaceparm "
                                                       "nolightmap\n\tq3map_lightRGB 1 1 1\n\tq3map_skyLight 100 3 0 90 " +
                                   std::to_string(sample) + "\n\tskyParms env/box 512 -\n}\n");
        BoxMap m;
        m.ceilingShader = "textures/test/domesky";
        LitMap lit = lightMap(m.write(t.path(), "dome"), "");
        auto p = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p && p->value.x > 1);
        const float g = sample ? 0.5f : 1.0f, b = sample ? 0.25f : 1.0f;
        EXPECT_NEAR(p->value.y / p->value.x, g, 0.01f) << "sample_color " << sample;
        EXPECT_NEAR(p->value.z / p->value.x, b, 0.01f) << "sample_color " << sample;
    }
}
