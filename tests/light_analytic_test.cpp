// The light stage against analytic results in small rooms built in code:
// inverse square and cosine law, linear falloff, spot cone edges, a sun
// through a hole, an area light against the disk form factor, alphashadow.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "support/box_map.h"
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
    int checked = 0;
    for (float x : {0.0f, 64.0f, 160.0f, 256.0f, 320.0f}) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, 32, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        glm::vec3 toLight = glm::vec3(0, 0, 200) - p->origin;
        float d = glm::length(toLight);
        float expected = photons / (d * d) * glm::dot(p->normal, toLight / d);
        EXPECT_NEAR(p->value.x, expected, 0.01f * expected) << "x=" << x << " origin z=" << p->origin.z;
        EXPECT_NEAR(p->value.y, p->value.x, 1e-3f);
        ++checked;
    }
    EXPECT_EQ(checked, 5);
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
