// The light tree and its cuts for grid points and luxels: every node's bound
// holds the light model's exact light from its lights at points and surface
// samples near and far (and a node it calls empty gives nothing), a cut with
// error 0 is the exhaustive answer, and on a room lit by hundreds of area
// lights, with pillars casting shadows, the default cut stays within 1% mean
// and 5% largest of the exhaustive light at every grid point and luxel with
// under half the rays, the same at one and two threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "common/strings.h"
#include "form_factor.h"
#include "light_grid.h"
#include "light_model.h"
#include "light_reach_index.h"
#include "light_tree.h"
#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/test_support.h"

using namespace q3;
using namespace q3test;

namespace {

Light squareLight(const glm::vec3& centre, const glm::vec3& normal, float half, float value, bool fast, bool twoSided) {
    Light l;
    l.type = LightType::Area;
    l.origin = centre;
    l.normal = glm::normalize(normal);
    glm::vec3 u = std::fabs(l.normal.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    u = glm::normalize(glm::cross(l.normal, u));
    const glm::vec3 v = glm::cross(l.normal, u);
    // Counter-clockwise seen from the front, as the form factor wants.
    l.winding = {centre + (-u - v) * half, centre + (u - v) * half, centre + (u + v) * half, centre + (-u + v) * half};
    l.area = 4 * half * half;
    l.radius = half * std::sqrt(2.0f);
    l.add = value * kFormFactorValueScale * kAreaScale;
    l.photons = l.add * l.area;
    l.planeDist = glm::dot(centre, l.normal);
    l.fast = fast;
    l.twoSided = twoSided;
    l.cluster = 0;
    return l;
}

// The light model's luminance from one light at a point in space.
float exactGray(const LightModel& model, const Light& l, const glm::vec3& p) {
    Receiver r;
    r.origin = p;
    r.cluster = 0;
    r.surface = false;
    LightArrival a;
    FormFactorQuery q;
    Reach step = model.reach(l, r, a, q);
    if (step == Reach::None) return 0;
    if (step == Reach::NeedsFormFactor) {
        const float f = pointToPolygonFormFactor(q.point, q.normal, l.winding);
        if (!model.finishArea(l, r, q, f, a)) return 0;
    }
    return lightGray(a.color);
}

// The same at a surface sample with a normal, as illuminate() lights it.
float exactSurfaceGray(const LightModel& model, const Light& l, const glm::vec3& p, const glm::vec3& normal,
                       bool twoSided) {
    Receiver r;
    r.origin = p;
    r.normal = normal;
    r.cluster = 0;
    r.surface = true;
    r.twoSided = twoSided;
    LightArrival a;
    FormFactorQuery q;
    if (!model.areaQuery(l, r, q)) return 0;
    const float f = pointToPolygonFormFactor(q.point, q.normal, l.winding);
    if (!model.finishArea(l, r, q, f, a)) return 0;
    return lightGray(a.color);
}

// Every node's bound against the sum of its lights' exact light at one
// receiver (`exact`, per light): a node called empty gives nothing, any
// other's bound holds the sum. Counts the nodes checked and the empty ones.
template <class Bound>
void checkBounds(const LightTree& tree, const std::vector<float>& exact, const Bound& bound, int receiver,
                 size_t& checked, size_t& zeros) {
    for (uint32_t ni = 0; ni < tree.size(); ++ni) {
        const LightTreeNode& n = tree.node(ni);
        double sum = 0;
        for (uint32_t j = n.first; j < n.first + n.count; ++j) sum += exact[tree.order()[j]];
        bool zero = false;
        const float b = bound(n, zero);
        if (zero) {
            ++zeros;
            EXPECT_EQ(sum, 0.0) << "node " << ni << " called empty at receiver " << receiver;
        } else {
            EXPECT_GE(double(b) * 1.0001 + 1e-6, sum) << "node " << ni << " (" << n.count << " lights) at receiver "
                                                      << receiver;
        }
        ++checked;
    }
}

std::vector<Light> scatteredLights(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1, 1);
    std::vector<Light> lights;
    for (int i = 0; i < 300; ++i) {
        const glm::vec3 c(400 * u(rng), 400 * u(rng), 200 + 150 * u(rng));
        const glm::vec3 n(u(rng), u(rng), u(rng) - 0.5f);
        lights.push_back(squareLight(c, glm::length(n) > 0.1f ? n : glm::vec3(0, 0, -1), 4 + 12 * (u(rng) + 1),
                                     100 + 400 * (u(rng) + 1), i % 3 != 0, i % 7 == 0));
    }
    return lights;
}

const char* kShaders = R"(
textures/test/wall
{
	{
		map $lightmap
	}
}

textures/test/panel
{
	q3map_surfacelight 400
	q3map_lightRGB 1 0.9 0.8
	q3map_lightSubdivide 48
	{
		map $lightmap
	}
}

textures/test/strip
{
	q3map_surfacelight 1500
	q3map_lightRGB 0.6 0.8 1
	q3map_lightSubdivide 32
	{
		map $lightmap
	}
}
)";

// A 2048 x 2048 x 384 hall: a ceiling of light panels, glowing strips low
// on two walls, and pillars between them.
BoxMap hall() {
    BoxMap m;
    m.mins = {-1024, -1024, 0};
    m.maxs = {1024, 1024, 384};
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
            const float x = -832.0f + 416.0f * float(i), y = -832.0f + 416.0f * float(j), z = 383.0f;
            m.quads.push_back({{{x - 96, y - 96, z}, {x - 96, y + 96, z}, {x + 96, y + 96, z}, {x + 96, y - 96, z}},
                               "textures/test/panel"});
        }
    for (float side : {-1023.0f, 1023.0f}) {
        const float s = side < 0 ? 1.0f : -1.0f;
        // Facing into the room (+x on the -x wall, -x on the +x wall).
        if (s > 0)
            m.quads.push_back({{{side, -960, 40}, {side, 960, 40}, {side, 960, 72}, {side, -960, 72}}, "textures/test/strip"});
        else
            m.quads.push_back({{{side, -960, 40}, {side, -960, 72}, {side, 960, 72}, {side, 960, 40}}, "textures/test/strip"});
    }
    for (float x : {-624.0f, -208.0f, 208.0f, 624.0f})
        for (float y : {-416.0f, 0.0f, 416.0f}) m.solids.push_back({{x - 32, y - 32, 0}, {x + 32, y + 32, 300}});
    return m;
}


}  // namespace

TEST(LightTree, EveryNodesBoundHoldsTheExactLightOfItsLights) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    const Bsp bsp = m.build();
    const BspTree bspTree(bsp);
    const LightVisibility visibility(bspTree, nullptr, false);
    const LightModel model(visibility);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    const std::vector<Light> lights = scatteredLights(rng);
    const LightTree tree(lights, false);
    ASSERT_EQ(tree.size(), 2 * lights.size() - 1);
    size_t checked = 0, zeros = 0;
    for (int k = 0; k < 200; ++k) {
        // Points among the lights, a few units from them, and far away.
        glm::vec3 p(400 * u(rng), 400 * u(rng), 200 + 150 * u(rng));
        if (k % 4 == 1) p = lights[size_t(k) % lights.size()].origin + lights[size_t(k) % lights.size()].normal * (2.0f + 6 * (u(rng) + 1));
        if (k % 4 == 2) p *= 6.0f;
        std::vector<float> exact(lights.size());
        for (size_t i = 0; i < lights.size(); ++i) exact[i] = exactGray(model, lights[i], p);
        checkBounds(tree, exact, [&](const LightTreeNode& n, bool& zero) { return tree.pointBound(n, p, zero); },
                    k, checked, zeros);
    }
    EXPECT_GT(zeros, checked / 20) << "the bounds find nodes that give nothing";
}

TEST(LightTree, EveryNodesSurfaceBoundHoldsTheExactLightOfItsLights) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    const Bsp bsp = m.build();
    const BspTree bspTree(bsp);
    const LightVisibility visibility(bspTree, nullptr, false);
    const LightModel model(visibility);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1, 1);
    const std::vector<Light> lights = scatteredLights(rng);
    const LightTree tree(lights, false);
    size_t checked = 0, zeros = 0;
    for (int k = 0; k < 200; ++k) {
        // Samples among the lights, a few units from them, far away, and on
        // planes through a light (grazing); one in three two-sided.
        glm::vec3 p(400 * u(rng), 400 * u(rng), 200 + 150 * u(rng));
        const Light& near = lights[size_t(k) % lights.size()];
        if (k % 4 == 1) p = near.origin + near.normal * (2.0f + 6 * (u(rng) + 1));
        if (k % 4 == 2) p *= 6.0f;
        glm::vec3 normal(u(rng), u(rng), u(rng));
        normal = glm::length(normal) > 0.1f ? glm::normalize(normal) : glm::vec3(0, 0, 1);
        if (k % 4 == 3) {
            p = near.origin + glm::normalize(glm::cross(near.normal, normal)) * (8.0f + 40 * (u(rng) + 1));
            normal = glm::normalize(glm::cross(p - near.origin, glm::vec3(u(rng), u(rng), u(rng))));
        }
        const bool twoSided = k % 3 == 0;
        std::vector<float> exact(lights.size());
        for (size_t i = 0; i < lights.size(); ++i) exact[i] = exactSurfaceGray(model, lights[i], p, normal, twoSided);
        checkBounds(tree, exact,
                    [&](const LightTreeNode& n, bool& zero) { return tree.surfaceBound(n, p, normal, twoSided, zero); },
                    k, checked, zeros);
    }
    EXPECT_GT(zeros, checked / 10) << "the bounds find nodes that give a surface nothing";
}

TEST(LightTree, ACutWithErrorZeroIsTheExhaustiveAnswer) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const auto bsp = hall().write(t.path(), "hall");
    LitMap exhaustive = lightMap(bsp, "-hdr -nolighttree");
    LitMap exact = lightMap(bsp, "-hdr -lighttreeerror 0");
    GridLightError err;
    ASSERT_TRUE(gridLightError(exhaustive.run.grid, exact.run.grid, err));
    EXPECT_GT(err.cells, 100u);
    EXPECT_LT(err.largest, 1e-4);
    for (size_t i = 0; i < exact.run.grid.size(); ++i) {
        const float a = lightGray(exhaustive.run.grid[i].ambient + exhaustive.run.grid[i].directed);
        EXPECT_NEAR(lightGray(exact.run.grid[i].ambient + exact.run.grid[i].directed), a, 1e-4f * a + 1e-4f) << "cell " << i;
    }
}

TEST(LightTree, TheDefaultCutOnHundredsOfLightsStaysWithinItsErrorWithFewerRays) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const auto bsp = hall().write(t.path(), "hall");
    // Without -fast (which, as in q3map2, cuts the grid's area lights off at
    // their falloff tolerance too), every area light reaches every cell.
    const uint64_t luxelRays = lightMap(bsp, "-nogrid").run.summary.count("rays traced");
    LitMap exhaustive = lightMap(bsp, "-hdr -nolighttree");
    LitMap cut = lightMap(bsp, "-hdr");
    LitMap cut1 = lightMap(bsp, "-hdr", 1);
    const uint64_t lights = cut.run.summary.count("lights");
    EXPECT_GT(lights, 300u) << "the hall has hundreds of area lights";
    const uint64_t exhaustiveLuxelRays = lightMap(bsp, "-nolighttree -nogrid").run.summary.count("rays traced");
    const uint64_t exhaustiveRays = exhaustive.run.summary.count("rays traced") - exhaustiveLuxelRays;
    const uint64_t cutRays = cut.run.summary.count("rays traced") - luxelRays;
    EXPECT_LT(cutRays * 2, exhaustiveRays) << "grid rays: cut " << cutRays << ", exhaustive " << exhaustiveRays;
    std::printf("%llu lights; grid rays: cut %llu, exhaustive %llu\n", (unsigned long long)lights,
                (unsigned long long)cutRays, (unsigned long long)exhaustiveRays);
    GridLightError err;
    ASSERT_TRUE(gridLightError(exhaustive.run.grid, cut.run.grid, err));
    ASSERT_GT(err.cells, 100u);
    std::printf("grid: mean difference %.3f%%, largest %.2f%% over %zu cells\n", 100 * err.mean, 100 * err.largest,
                err.cells);
    EXPECT_LT(err.mean, 0.01) << "mean difference";
    EXPECT_LT(err.largest, 0.05) << "largest difference";
    EXPECT_GT(err.mean, 0.0) << "the cut is an approximation, not the exhaustive sum";
    // Thread count does not change a cut.
    for (size_t i = 0; i < cut.run.grid.size(); ++i) {
        const GridSample& b = cut.run.grid[i];
        const GridSample& c = cut1.run.grid[i];
        EXPECT_EQ(c.ambient, b.ambient);
        EXPECT_EQ(c.directed, b.directed);
        EXPECT_EQ(c.cube, b.cube);
    }
}

// Luxels take cuts where many lights without the -fast cut-off reach them
// (model/illuminator.cpp): the hall without -fast, at a coarse sample size.
TEST(LightTree, TheLuxelsCutsOnHundredsOfLightsStayWithinTheirErrorWithFewerRays) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const auto bsp = hall().write(t.path(), "hall");
    LitMap exhaustive = lightMap(bsp, "-nogrid -samplesize 48 -nolighttree");
    LitMap cut = lightMap(bsp, "-nogrid -samplesize 48");
    LitMap cut1 = lightMap(bsp, "-nogrid -samplesize 48", 1);
    const uint64_t exhaustiveRays = exhaustive.run.summary.count("rays traced");
    const uint64_t cutRays = cut.run.summary.count("rays traced");
    std::printf("luxel rays: cut %llu, exhaustive %llu\n", (unsigned long long)cutRays,
                (unsigned long long)exhaustiveRays);
    EXPECT_LT(cutRays * 2, exhaustiveRays);
    GridLightError luxels;
    ASSERT_TRUE(luxelLightError(exhaustive.run, cut.run, luxels));
    ASSERT_GT(luxels.cells, 1000u);
    std::printf("luxels: mean difference %.3f%%, largest %.2f%% over %zu luxels\n", 100 * luxels.mean,
                100 * luxels.largest, luxels.cells);
    EXPECT_LT(luxels.mean, 0.01) << "mean luxel difference";
    EXPECT_LT(luxels.largest, 0.05) << "largest luxel difference";
    EXPECT_GT(luxels.mean, 0.0) << "the luxels' cuts are an approximation, not the exhaustive sum";
    LitMap exact = lightMap(bsp, "-nogrid -samplesize 48 -lighttreeerror 0");
    ASSERT_TRUE(luxelLightError(exhaustive.run, exact.run, luxels));
    EXPECT_LT(luxels.largest, 1e-4) << "error 0: the exhaustive answer but for the order of the sums";
    ASSERT_EQ(cut.run.stores.size(), cut1.run.stores.size());
    for (size_t r = 0; r < cut.run.stores.size(); ++r) EXPECT_EQ(cut.run.stores[r].light, cut1.run.stores[r].light) << r;
}

// The reach index that candidate lists start from: for random boxes among
// thousands of lights of random reach, it returns every light whose envelope
// reaches the box (the brute-force answer), suns and lights without an
// envelope always, lights that light no surface never, in index order and
// without repeats.
// The surfaces' index holds the lights that light surfaces, the grid's those
// that light grid points; each returns every light it holds whose envelope
// reaches the box, in index order, and nothing it does not hold.
TEST(LightReachIndex, ReturnsEveryLightWhoseEnvelopeReachesTheBoxInOrder) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-4096, 4096), reach(16, 700), size(0, 300);
    std::vector<Light> lights(5000);
    for (size_t i = 0; i < lights.size(); ++i) {
        Light& l = lights[i];
        l.type = i % 97 == 0 ? LightType::Sun : (i % 3 ? LightType::Area : LightType::Point);
        l.origin = glm::vec3(pos(rng), pos(rng), pos(rng) * 0.25f);
        l.envelope = i % 211 == 0 ? kWorldEnvelope : reach(rng);
        l.surfaces = i % 13 != 0;
        l.grid = i % 7 != 0;
    }
    for (const auto receivers : {LightReachIndex::Receivers::Surfaces, LightReachIndex::Receivers::Grid}) {
        const bool grid = receivers == LightReachIndex::Receivers::Grid;
        auto held = [&](const Light& l) { return grid ? l.grid : l.surfaces; };
        const LightReachIndex index(lights, receivers);
        size_t found = 0;
        for (int q = 0; q < 300; ++q) {
            const glm::vec3 mins(pos(rng), pos(rng), pos(rng) * 0.25f);
            const glm::vec3 maxs = mins + glm::vec3(size(rng), size(rng), size(rng));
            std::vector<uint32_t> got;
            index.query(mins, maxs, got);
            ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
            ASSERT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
            std::vector<uint8_t> in(lights.size(), 0);
            for (uint32_t i : got) in[i] = 1;
            for (uint32_t i = 0; i < lights.size(); ++i) {
                const Light& l = lights[i];
                const glm::vec3 d = glm::max(glm::max(mins - l.origin, l.origin - maxs), glm::vec3(0));
                const bool must = held(l) && (l.type == LightType::Sun || glm::length(d) <= l.envelope);
                if (!held(l)) {
                    ASSERT_FALSE(in[i]) << "light " << i << " is not held (grid index: " << grid << ")";
                }
                if (must) {
                    ASSERT_TRUE(in[i]) << "query " << q << ": light " << i << " reaches the box";
                }
                found += must && l.type != LightType::Sun && l.envelope < kWorldEnvelope;
            }
            // A superset, but a tight one: nothing beyond the cube of its envelope.
            for (uint32_t i : got) {
                const Light& l = lights[i];
                if (l.type == LightType::Sun || l.envelope >= kWorldEnvelope) continue;
                const glm::vec3 d = glm::max(glm::max(mins - l.origin, l.origin - maxs), glm::vec3(0));
                ASSERT_LE(std::max({d.x, d.y, d.z}), l.envelope) << "light " << i;
            }
        }
        std::printf("bounded lights reaching the boxes (grid index: %d): %zu\n", int(grid), found);
        EXPECT_GT(found, 300u);  // the boxes do meet lights of finite reach
    }
}
