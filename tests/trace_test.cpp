// Trace queries on small scenes with known answers, for both backends.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "image/image.h"
#include "support/test_support.h"
#include "support/ray_sets.h"
#include "trace/trace_scene.h"

using namespace q3;

namespace {

// An axis-aligned quad at height z over [x0,x1]x[y0,y1], as two triangles.
void addQuad(TraceGeometry& g, float x0, float y0, float x1, float y1, float z, uint32_t surface, uint32_t material) {
    TraceTriangle a, b;
    a.v[0] = {x0, y0, z};
    a.v[1] = {x1, y0, z};
    a.v[2] = {x1, y1, z};
    a.st[0] = {0, 0};
    a.st[1] = {1, 0};
    a.st[2] = {1, 1};
    b.v[0] = {x0, y0, z};
    b.v[1] = {x1, y1, z};
    b.v[2] = {x0, y1, z};
    b.st[0] = {0, 0};
    b.st[1] = {1, 1};
    b.st[2] = {0, 1};
    a.surface = b.surface = surface;
    a.material = b.material = material;
    g.triangles.push_back(a);
    g.triangles.push_back(b);
}

std::shared_ptr<Image> solidImage(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
    auto img = std::make_shared<Image>();
    img->width = img->height = 2;
    img->rgba = {r, g, b, a, r, g, b, a, r, g, b, a, r, g, b, a};
    return img;
}

Ray down(float x, float y, float z, float tmax = 1e30f) {
    Ray r;
    r.origin = {x, y, z};
    r.dir = {0, 0, -1};
    r.tmax = tmax;
    return r;
}

std::vector<TraceBackendKind> backends() {
    std::vector<TraceBackendKind> b = {TraceBackendKind::Native};
    if (embreeAvailable()) b.push_back(TraceBackendKind::Embree);
    return b;
}

}  // namespace

class TraceBackends : public ::testing::TestWithParam<TraceBackendKind> {};

TEST_P(TraceBackends, ClosestHitDistanceBarycentricsAndOcclusion) {
    auto g = std::make_shared<TraceGeometry>();
    addQuad(*g, -100, -100, 100, 100, 0, 1, 0);
    addQuad(*g, -10, -10, 10, 10, 50, 2, 0);
    auto scene = buildTraceScene(g, GetParam());
    Hit h = scene->closestHitAll(down(0, 0, 100));
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.t, 50, 1e-4);
    EXPECT_EQ(g->triangles[h.triangle].surface, 2u);
    h = scene->closestHitAll(down(50, 25, 100));
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.t, 100, 1e-4);
    // Barycentrics reproduce the hit point.
    const TraceTriangle& t = g->triangles[h.triangle];
    glm::vec3 p = t.v[0] * (1 - h.u - h.v) + t.v[1] * h.u + t.v[2] * h.v;
    EXPECT_NEAR(p.x, 50, 1e-3);
    EXPECT_NEAR(p.y, 25, 1e-3);
    EXPECT_TRUE(scene->occluded(down(0, 0, 100)));
    EXPECT_FALSE(scene->occluded(down(0, 0, 100, 49.9f)));  // stops short of the small quad
    EXPECT_FALSE(scene->occluded(down(150, 0, 100)));       // misses everything
    Ray up = down(0, 0, 10);
    up.dir = {0, 0, 1};
    EXPECT_NEAR(scene->closestHitAll(up).t, 40, 1e-4);       // double-sided
}

TEST_P(TraceBackends, IgnoresItsOwnSurfaceNearTheEnds) {
    auto g = std::make_shared<TraceGeometry>();
    addQuad(*g, -100, -100, 100, 100, 0, 7, 0);
    auto scene = buildTraceScene(g, GetParam());
    Ray r = down(0, 0, 0.001f, 10);  // starts on the surface it leaves
    r.dir = {0, 0, -1};
    EXPECT_TRUE(scene->occluded(r));
    r.ignoreSurface = 7;
    r.ignoreRadius = 0.5f;
    EXPECT_FALSE(scene->occluded(r));
    EXPECT_FALSE(scene->closestHit(r, TraceSet::Opaque).hit);
    r.ignoreSurface = 8;
    EXPECT_TRUE(scene->occluded(r));
}

TEST_P(TraceBackends, AlphaShadowAndLightFilterTransmission) {
    auto g = std::make_shared<TraceGeometry>();
    TraceMaterial grate;
    grate.kind = TraceMaterialKind::AlphaShadow;
    grate.image = solidImage(255, 255, 255, 128);  // half transparent
    g->materials.push_back(grate);
    TraceMaterial glass;
    glass.kind = TraceMaterialKind::LightFilter;
    glass.image = solidImage(255, 128, 0, 255);
    g->materials.push_back(glass);
    addQuad(*g, -100, -100, 100, 100, 20, 1, 1);
    addQuad(*g, -100, -100, 0, 100, 40, 2, 2);
    auto scene = buildTraceScene(g, GetParam());
    Transmission t = scene->transmission(down(50, 0, 60, 60));
    EXPECT_NEAR(t.color.x, 1 - 128 / 255.0, 1e-5);
    EXPECT_NEAR(t.color.y, 1 - 128 / 255.0, 1e-5);
    t = scene->transmission(down(-50, 0, 60, 60));  // through the filter, then the grate
    EXPECT_NEAR(t.color.x, (1 - 128 / 255.0), 1e-5);
    EXPECT_NEAR(t.color.y, (128 / 255.0) * (1 - 128 / 255.0), 1e-5);
    EXPECT_NEAR(t.color.z, 0, 1e-6);
    t = scene->transmission(down(-50, 0, 60, 10));  // ends above both
    EXPECT_FLOAT_EQ(t.color.y, 1);
}

TEST_P(TraceBackends, SunRaysMustReachTheRightSky) {
    auto g = std::make_shared<TraceGeometry>();
    TraceMaterial sky;
    sky.kind = TraceMaterialKind::Sky;
    sky.skyShader = 3;
    g->materials.push_back(sky);
    addQuad(*g, -1000, -1000, 1000, 1000, 500, 1, 1);  // sky ceiling
    addQuad(*g, 100, -50, 200, 50, 100, 2, 0);       // a roof under part of it
    auto scene = buildTraceScene(g, GetParam());
    Ray r;
    r.origin = {0, 0, 0};
    r.dir = {0, 0, 1};
    Transmission t = scene->toSky(r);
    EXPECT_TRUE(t.reachedSky);
    EXPECT_EQ(t.skyShader, 3);
    EXPECT_FALSE(scene->toSky(r, 4).reachedSky);  // another sky shader's sun
    r.origin = {150, 0, 0};
    EXPECT_FALSE(scene->toSky(r).reachedSky);  // under the roof
    r.origin = {0, 0, 0};
    r.dir = {0, 0, -1};
    EXPECT_FALSE(scene->toSky(r).reachedSky);  // leaves the world without sky
    // A point light's ray that meets the sky is blocked.
    EXPECT_TRUE(scene->transmission(down(0, 0, 600, 200)).blocked());
}

TEST_P(TraceBackends, NoSelfShadowOnALargeMapFarFromTheOrigin) {
    // A gently sloped 16384-unit floor 60000 units from the origin, under a
    // ceiling. Points computed on the floor in float land a little above or
    // below it; rays leaving them upwards self-intersect unless the origin is
    // offset by rayEpsilon along the normal.
    auto g = std::make_shared<TraceGeometry>();
    const float o = 60000;
    TraceTriangle a, b;
    a.v[0] = {o - 8192, o - 8192, o - 100};
    a.v[1] = {o + 8192, o - 8192, o + 100};
    a.v[2] = {o + 8192, o + 8192, o + 100};
    b.v[0] = a.v[0];
    b.v[1] = a.v[2];
    b.v[2] = {o - 8192, o + 8192, o - 100};
    a.surface = b.surface = 1;
    g->triangles = {a, b};
    addQuad(*g, o - 8192, o - 8192, o + 8192, o + 8192, o + 512, 2, 0);
    auto scene = buildTraceScene(g, GetParam());
    glm::vec3 n = glm::normalize(glm::cross(a.v[1] - a.v[0], a.v[2] - a.v[0]));
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> U(0, 1);
    int rawSelfHits = 0, offsetSelfHits = 0;
    for (int i = 0; i < 20000; ++i) {
        const TraceTriangle& t = g->triangles[size_t(i % 2)];
        float s = U(rng), r = U(rng);
        if (s + r > 1) {
            s = 1 - s;
            r = 1 - r;
        }
        glm::vec3 p = t.v[0] + (t.v[1] - t.v[0]) * s + (t.v[2] - t.v[0]) * r;
        glm::vec3 d = cosineHemisphere(n, U(rng), U(rng));
        Ray raw;
        raw.origin = p;
        raw.dir = d;
        Hit h = scene->closestHitAll(raw);
        if (h.hit && g->triangles[h.triangle].surface == 1) ++rawSelfHits;
        Ray off = raw;
        off.origin = p + n * rayEpsilon(p);
        h = scene->closestHitAll(off);
        if (h.hit && g->triangles[h.triangle].surface == 1) ++offsetSelfHits;
    }
    std::printf("self hits without offset: %d of 20000; with rayEpsilon: %d\n", rawSelfHits, offsetSelfHits);
    EXPECT_GT(rawSelfHits, 100);  // the problem is real at these coordinates
    EXPECT_EQ(offsetSelfHits, 0);
    EXPECT_GT(rayEpsilon(glm::vec3(o)), 0.5f);
    EXPECT_FLOAT_EQ(rayEpsilon(glm::vec3(10)), 0.01f);
}

TEST_P(TraceBackends, BatchesMatchSingleRays) {
    auto g = std::make_shared<TraceGeometry>();
    for (int i = 0; i < 50; ++i) addQuad(*g, float(i * 20), 0, float(i * 20 + 10), 10, float(i % 7), uint32_t(i), 0);
    auto scene = buildTraceScene(g, GetParam());
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> X(0, 1000), Y(-5, 15);
    std::vector<Ray> rays;
    for (int i = 0; i < 3000; ++i) rays.push_back(down(X(rng), Y(rng), 20, 30));
    std::vector<uint8_t> occ(rays.size());
    std::vector<Hit> hits(rays.size());
    scene->occludedBatch(rays, occ);
    scene->closestHitBatch(rays, TraceSet::Opaque, hits);
    size_t any = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        EXPECT_EQ(occ[i] != 0, scene->occluded(rays[i]));
        EXPECT_EQ(hits[i].hit, occ[i] != 0);
        any += occ[i];
    }
    EXPECT_GT(any, 500u);
}

INSTANTIATE_TEST_SUITE_P(Backends, TraceBackends, ::testing::ValuesIn(backends()),
                         [](const auto& p) { return p.param == TraceBackendKind::Embree ? "Embree" : "Native"; });

TEST(TraceBuild, EmbreeIsTheDefaultWhenBuiltIn) {
#ifdef Q3L_EXPECT_EMBREE
    EXPECT_TRUE(embreeAvailable());
#endif
    auto g = std::make_shared<TraceGeometry>();
    addQuad(*g, 0, 0, 1, 1, 0, 0, 0);
    auto scene = buildTraceScene(g, embreeAvailable() ? TraceBackendKind::Embree : TraceBackendKind::Native);
    EXPECT_STREQ(scene->backendName(), embreeAvailable() ? "embree" : "native");
    EXPECT_GT(scene->memoryBytes(), 0u);
}
