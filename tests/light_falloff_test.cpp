// Source-style falloff on light entities: the formulas themselves, and
// luxel values in small rooms; plus proof that maps without these keys
// light exactly as before the feature existed.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "bsp/bsp_file.h"
#include "bsp/entities.h"
#include "light_sources.h"
#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/test_support.h"

using namespace q3;
using namespace q3test;

namespace {

const char* kShaders = "textures/test/wall\n{\n{\nmap $lightmap\n}\n}\n"
                       "textures/test/sky\n{\nsurfaceparm sky\nsurfaceparm nolightmap\n}\n";

Light parsed(const std::string& keys) {
    CaptureLog log;
    auto ents = parseEntities("{\n\"classname\" \"light\"\n" + keys + "}\n", "t", log);
    Light l;
    EXPECT_TRUE(parseSourceFalloff(ents[0], l, log));
    return l;
}

float denominator(const Light& l, float d) { return 1.0f / sourceFalloff(l, d); }

std::string light(const std::string& origin, const std::string& keys, const std::string& cls = "light") {
    return "{\n\"classname\" \"" + cls + "\"\n\"origin\" \"" + origin + "\"\n" + keys + "}\n";
}

}  // namespace

TEST(Falloff, FiftyAndZeroPercentDistancesFitTheCurve) {
    Light l = parsed("\"_fifty_percent_distance\" \"100\"\n\"_zero_percent_distance\" \"2000\"\n");
    EXPECT_FLOAT_EQ(l.constantAttn, 1);
    EXPECT_NEAR(denominator(l, 100), 2.0f, 1e-4f);
    EXPECT_NEAR(denominator(l, 2000), 256.0f, 1e-2f);
    EXPECT_GT(l.linearAttn, 0);
    EXPECT_GT(l.quadraticAttn, 0);
    // A zero distance closer than about 16 times the fifty percent one has no
    // falling quadratic through all three points: the fifty percent point is
    // kept and the curve stays monotonic.
    CaptureLog log;
    auto ents = parseEntities("{\n\"_fifty_percent_distance\" \"200\"\n\"_zero_percent_distance\" \"600\"\n}\n", "t", log);
    Light near;
    ASSERT_TRUE(parseSourceFalloff(ents[0], near, log));
    EXPECT_TRUE(log.contains("too close to _fifty_percent_distance"));
    EXPECT_NEAR(denominator(near, 200), 2.0f, 1e-4f);
    for (float d = 1; d < 600; d += 10) EXPECT_LT(denominator(near, d), denominator(near, d + 10));
    Light only50 = parsed("\"_fifty_percent_distance\" \"128\"\n");
    EXPECT_NEAR(denominator(only50, 128), 2.0f, 1e-4f);
    EXPECT_FLOAT_EQ(only50.linearAttn, 0);
}

TEST(Falloff, ConstantLinearQuadraticAndTheDefault) {
    Light l = parsed("\"_constant_attn\" \"0.5\"\n\"_linear_attn\" \"0.01\"\n\"_quadratic_attn\" \"0.0001\"\n");
    EXPECT_NEAR(denominator(l, 100), 0.5f + 1.0f + 1.0f, 1e-5f);
    EXPECT_NEAR(denominator(l, 0.25f), 0.5f + 0.01f + 0.0001f, 1e-6f);  // distance clamped to 1
    Light zero = parsed("\"_constant_attn\" \"0\"\n\"_linear_attn\" \"0\"\n\"_quadratic_attn\" \"0\"\n");
    EXPECT_FLOAT_EQ(zero.constantAttn, 1);  // all zero means constant 1
    EXPECT_FLOAT_EQ(denominator(zero, 1000), 1);
}

TEST(Falloff, HardFalloffReachesZeroSmoothly) {
    Light l = parsed("\"_fifty_percent_distance\" \"200\"\n\"_zero_percent_distance\" \"600\"\n\"_hardfalloff\" \"1\"\n");
    EXPECT_FLOAT_EQ(l.fadeStart, 0.75f * 600 + 0.25f * 200);
    EXPECT_FLOAT_EQ(l.fadeEnd, 600);
    EXPECT_FLOAT_EQ(sourceFalloff(l, 600), 0.0f);
    EXPECT_FLOAT_EQ(sourceFalloff(l, 700), 0.0f);
    EXPECT_NEAR(sourceFalloff(l, l.fadeStart), 1.0f / denominator(Light(parsed("\"_fifty_percent_distance\" \"200\"\n\"_zero_percent_distance\" \"600\"\n")), l.fadeStart), 1e-9f);
    // Continuous, and flat at both ends of the fade.
    const float h = 0.01f;
    for (float e : {l.fadeStart, l.fadeEnd}) {
        float slope = (fadeFactor(e + h, l.fadeStart, l.fadeEnd) - fadeFactor(e - h, l.fadeStart, l.fadeEnd)) / (2 * h);
        EXPECT_NEAR(slope, 0.0f, 1e-4f);
    }
    float prev = 1;
    for (float d = l.fadeStart; d <= l.fadeEnd; d += 1) {
        float f = fadeFactor(d, l.fadeStart, l.fadeEnd);
        EXPECT_LE(f, prev + 1e-6f);
        EXPECT_LT(prev - f, 0.02f);  // no jumps
        prev = f;
    }
    EXPECT_NEAR(fadeFactor(0.5f * (l.fadeStart + l.fadeEnd), l.fadeStart, l.fadeEnd), 0.5f, 1e-6f);
}

TEST(Falloff, SourceConeInnerOuterAndExponent) {
    Light l;
    l.coneInnerCos = std::cos(glm::radians(20.0f));
    l.coneOuterCos = std::cos(glm::radians(40.0f));
    l.coneExponent = 2;
    EXPECT_FLOAT_EQ(sourceConeFactor(l, 1.0f), 1.0f);
    EXPECT_FLOAT_EQ(sourceConeFactor(l, l.coneInnerCos), l.coneInnerCos);
    EXPECT_FLOAT_EQ(sourceConeFactor(l, l.coneOuterCos), 0.0f);
    float mid = 0.5f * (l.coneInnerCos + l.coneOuterCos);
    EXPECT_NEAR(sourceConeFactor(l, mid), mid * 0.25f, 1e-6f);
    l.coneExponent = 0;  // no exponent: a hard edge at the outer cone
    EXPECT_FLOAT_EQ(sourceConeFactor(l, mid), mid);
}

TEST(FalloffMap, QuadraticSourceLightIsItsBrightnessAtOneHundredUnits) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-512, -512, 0};
    m.maxs = {512, 512, 512};
    m.entities = light("0 0 101", "\"_light\" \"255 128 64 200\"\n\"_quadratic_attn\" \"1\"\n");
    LitMap lit = lightMap(m.write(t.path(), "quad"), "");
    for (float x : {0.0f, 150.0f, 300.0f}) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        glm::vec3 toL = glm::vec3(0, 0, 101) - p->origin;
        float d = glm::length(toL);
        float expected = 200.0f * 10000.0f / (d * d) * (toL.z / d);
        EXPECT_NEAR(p->value.x, expected, 0.01f * expected) << x;
        EXPECT_NEAR(p->value.y, expected * 128.0f / 255.0f, 0.01f * expected) << x;
    }
}

namespace {

// A map lit by one Source light at (0 0 64), probed along the floor's
// diagonal: returns (distance, value) pairs, the value divided by the
// cosine so it is the falloff curve itself. -nofastpoint keeps the light's
// contributions below q3map2's cut-off of 1, so the whole curve shows.
std::vector<std::pair<float, float>> floorCurve(const std::string& keys) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-768, -768, 0};
    m.maxs = {768, 768, 256};
    m.entities = light("0 0 64", "\"_light\" \"255 255 255 100\"\n" + keys);
    LitMap lit = lightMap(m.write(t.path(), "curve"), "-nofastpoint");
    std::vector<std::pair<float, float>> out;
    for (float x = 0; x <= 740; x += 20) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, x, 0}, {0, 0, 1});
        EXPECT_TRUE(p.has_value());
        if (!p) continue;
        glm::vec3 toL = glm::vec3(0, 0, 64) - p->origin;
        float d = glm::length(toL);
        out.emplace_back(d, p->value.x / (toL.z / d));
    }
    return out;
}

float smoothFade(double d, double start, double end) {
    double t = std::clamp((d - start) / (end - start), 0.0, 1.0);
    return float(1 - t * t * t * (t * (6 * t - 15) + 10));
}

}  // namespace

TEST(FalloffMap, HardFalloffLightIsZeroPastItsZeroDistance) {
    // The curve from its definition (VRAD's): the denominator
    // D(d) = 1 + L d + Q d^2 through D(50) = 2 and D(900) = 256, the light at
    // 100 units its brightness, and between 0.75 * 900 + 0.25 * 50 = 687.5
    // and 900 a fade of 1 - t^3 (t (6t - 15) + 10).
    const double a = 50, b = 900, det = a * b * b - b * a * a;
    const double L = (b * b - 255.0 * a * a) / det, Q = (255.0 * a - b) / det;
    ASSERT_GT(L, 0);
    ASSERT_GT(Q, 0);
    auto D = [&](double d) { return 1 + L * d + Q * d * d; };
    int zeros = 0, fading = 0;
    for (auto [d, v] : floorCurve("\"_fifty_percent_distance\" \"50\"\n\"_zero_percent_distance\" \"900\"\n"
                                  "\"_hardfalloff\" \"1\"\n")) {
        float expected = float(100.0 * D(100) / D(std::max(1.0f, d))) * smoothFade(d, 687.5, 900);
        EXPECT_NEAR(v, expected, 0.01f * expected + 1e-4f) << "d=" << d;
        zeros += d >= 900;
        fading += d > 687.5 && d < 900;
        if (d >= 900) {
            EXPECT_EQ(v, 0.0f) << "d=" << d;
        }
    }
    EXPECT_GT(zeros, 3);
    EXPECT_GT(fading, 3);
}

TEST(FalloffMap, AZeroPercentDistanceTooCloseFallsBackToTheFiftyPercentQuadratic) {
    // Through (0, 1), (150, 2) and (400, 256) the quadratic would have a
    // negative linear term (its light would rise with distance near the
    // light); the light then falls as 1 / (1 + d^2 / 150^2), with a warning.
    CaptureLog log;
    auto ents = parseEntities("{\n\"classname\" \"light\"\n\"_fifty_percent_distance\" \"150\"\n"
                              "\"_zero_percent_distance\" \"400\"\n}\n",
                              "t", log);
    Light l;
    ASSERT_TRUE(parseSourceFalloff(ents[0], l, log));
    EXPECT_TRUE(log.contains("too close to _fifty_percent_distance"));
    for (auto [d, v] : floorCurve("\"_fifty_percent_distance\" \"150\"\n\"_zero_percent_distance\" \"400\"\n")) {
        float expected = float(100.0 * (1 + 100.0 * 100.0 / 22500.0) / (1 + double(d) * d / 22500.0));
        EXPECT_NEAR(v, expected, 0.01f * expected + 1e-4f) << "d=" << d;
    }
}

TEST(FalloffMap, LightSpotCones) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.mins = {-768, -768, 0};
    m.maxs = {768, 768, 512};
    m.entities = light("0 0 300", "\"_light\" \"255 255 255 300\"\n\"_quadratic_attn\" \"1\"\n\"_inner_cone\" \"20\"\n"
                                  "\"_cone\" \"40\"\n\"_exponent\" \"1\"\n\"pitch\" \"-90\"\n",
                       "light_spot");
    LitMap lit = lightMap(m.write(t.path(), "spot"), "");
    float ci = std::cos(glm::radians(20.0f)), co = std::cos(glm::radians(40.0f));
    int inside = 0, between = 0, outside = 0;
    for (float x = 0; x <= 400; x += 16) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {x, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(p.has_value());
        glm::vec3 toL = glm::vec3(0, 0, 300) - p->origin;
        float d = glm::length(toL), axis = toL.z / d;
        float cone = axis <= co ? 0 : axis >= ci ? axis : axis * (axis - co) / (ci - co);
        float expected = 300.0f * 10000.0f / (d * d) * (toL.z / d) * cone;
        if (expected <= 1.0f) expected = 0;  // point and spot lights drop contributions below 1
        EXPECT_NEAR(p->value.x, expected, 0.01f * expected + 1e-4f) << "x=" << x;
        (axis >= ci ? inside : axis > co ? between : outside)++;
    }
    EXPECT_GT(inside, 2);
    EXPECT_GT(between, 2);
    EXPECT_GT(outside, 2);
}

TEST(FalloffMap, LightEnvironmentSunAndSkyAmbient) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.ceilingShader = "textures/test/sky";
    m.entities = light("0 0 128", "\"_light\" \"255 255 255 80\"\n\"_ambient\" \"255 255 255 40\"\n\"pitch\" \"-90\"\n",
                       "light_environment");
    LitMap lit = lightMap(m.write(t.path(), "env"), "");
    auto p = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(p.has_value());
    // Sun straight down (80) plus the open-sky ambient (40 for a fully open
    // sky; the walls hide part of it from this point).
    EXPECT_GT(p->value.x, 80.0f + 0.3f * 40.0f);
    EXPECT_LT(p->value.x, 80.0f + 40.0f + 0.5f);
    auto wall = probeLuxel(lit.run, lit.run.bsp, {256, 0, 128}, {-1, 0, 0});
    ASSERT_TRUE(wall.has_value());
    EXPECT_LT(wall->value.x, 40.0f);  // walls see no sun, only part of the sky
    EXPECT_GT(wall->value.x, 0.0f);
}

TEST(FalloffMap, MapsWithoutTheKeysAreByteIdenticalToBefore) {
    // The hash of this map's output without Source falloff (re-taken when
    // q3map2's own rules or the test maps' layout change the output).
    TempDir t;
    writeShaders(t.path(), "textures/test/wall\n{\n{\nmap $lightmap\n}\n}\n");
    BoxMap m;
    m.solids.push_back({{-32, -32, 0}, {32, 32, 128}});
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"100 60 200\"\n\"light\" \"400\"\n}\n"
                 "{\n\"classname\" \"light\"\n\"origin\" \"-150 -100 100\"\n\"light\" \"250\"\n\"spawnflags\" \"1\"\n"
                 "\"_color\" \"1 0.5 0.2\"\n}\n"
                 "{\n\"classname\" \"light\"\n\"origin\" \"0 0 240\"\n\"light\" \"300\"\n\"target\" \"t\"\n\"radius\" \"100\"\n}\n"
                 "{\n\"classname\" \"target_position\"\n\"targetname\" \"t\"\n\"origin\" \"0 0 0\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "g"), "-super 2");
    std::vector<uint8_t> b = serializeBsp(lit.run.bsp);
    uint64_t h = 1469598103934665603ull;
    for (uint8_t c : b) {
        h ^= c;
        h *= 1099511628211ull;
    }
    EXPECT_EQ(b.size(), 56992u);
    EXPECT_EQ(h, 0x92b0809f2a77ed01ull);
}

// Jittered suns (light_environment SunSpreadAngle, a spot with _sun and
// _deviance): the copies share the light and lie within the spread of the
// main direction, spread over it rather than along one line.
TEST(SunJitter, CopiesShareTheLightWithinTheSpread) {
    CaptureLog log;
    auto ents = parseEntities(
        "{\n\"classname\" \"worldspawn\"\n}\n" +
            light("0 0 0", "\"angles\" \"-60 45 0\"\n\"_light\" \"255 255 255 200\"\n\"SunSpreadAngle\" \"10\"\n"
                           "\"_ambient\" \"0 0 0 0\"\n",
                  "light_environment") +
            light("0 0 0", "\"target\" \"t\"\n\"_sun\" \"1\"\n\"_samples\" \"8\"\n\"_deviance\" \"4\"\n\"light\" \"100\"\n") +
            "{\n\"classname\" \"target_position\"\n\"targetname\" \"t\"\n\"origin\" \"0 0 -100\"\n}\n",
        "t", log);
    std::vector<Light> lights = createEntityLights(ents, SourceSettings{}, log);
    std::vector<Light> env, spot;
    for (const Light& l : lights) {
        ASSERT_EQ(l.type, LightType::Sun);
        (l.normal.z > 0.9f ? spot : env).push_back(l);
    }
    ASSERT_EQ(env.size(), 16u);
    ASSERT_EQ(spot.size(), 8u);
    auto check = [](const std::vector<Light>& suns, glm::vec3 base, float halfAngleDeg, float total) {
        SCOPED_TRACE(halfAngleDeg);
        float sum = 0, farthest = 0;
        glm::vec3 mean(0);
        for (const Light& l : suns) {
            sum += l.photons;
            float a = glm::degrees(std::acos(std::clamp(glm::dot(l.normal, base), -1.0f, 1.0f)));
            farthest = std::max(farthest, a);
            mean += l.normal;
        }
        EXPECT_NEAR(sum, total, 1e-3f * total);
        EXPECT_EQ(suns[0].normal, base);  // the first copy is the direction itself
        // Offsets of azimuth and elevation up to the half angle each: at most
        // sqrt(2) of it away, and more than a tenth of it on average.
        EXPECT_LE(farthest, halfAngleDeg * 1.42f);
        EXPECT_GT(farthest, halfAngleDeg * 0.3f);
        EXPECT_GT(glm::dot(glm::normalize(mean), base), std::cos(glm::radians(halfAngleDeg)));
    };
    // The entity's angles: pitch -60 (Source: negative looks down, so the
    // light shines from below here), yaw 45.
    float pr = glm::radians(60.0f), yr = glm::radians(45.0f);
    glm::vec3 toSun = -glm::vec3(std::cos(pr) * std::cos(yr), std::cos(pr) * std::sin(yr), std::sin(pr));
    EXPECT_NEAR(glm::dot(env[0].normal, toSun), 1.0f, 1e-5f);
    check(env, env[0].normal, 5.0f, 200.0f);
    check(spot, glm::vec3(0, 0, 1), 4.0f, 8 * 100.0f / 8);
}
