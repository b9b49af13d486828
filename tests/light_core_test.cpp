// The light core that every pass stands on: the raw store and its finishing
// order, the world-point-to-luxel lookup, and the values the light stage
// writes (grid cells, vertex colours, deluxe directions, the colour chain)
// against what they must be.
#include <gtest/gtest.h>

#include "tangent_frames.h"

#include <cmath>
#include <algorithm>
#include <random>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "color_convert.h"
#include "light_options.h"
#include "light_dirt.h"
#include "light_trace.h"
#include "support/luxel_locator.h"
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
textures/test/vertexlit
{
	surfaceparm nolightmap
}
)";

// The nearest mapped luxel facing `normal`, by looking at every one.
std::optional<LuxelRef> exhaustive(const LightmapLayout& layout, const glm::vec3& p, const glm::vec3& n) {
    std::optional<LuxelRef> best;
    for (uint32_t r = 0; r < layout.raws.size(); ++r) {
        const RawLightmap& raw = layout.raws[r];
        for (uint32_t i = 0; i < raw.luxelCount(); ++i) {
            const SurfaceSample& s = raw.samples[i];
            if (raw.luxelTri[i] < 0 || s.cluster < 0 || glm::dot(s.normal, n) < 0.9f) continue;
            float d = glm::length(s.origin - s.normal * raw.sampleOffset - p);
            if (!best || d < best->distance) best = LuxelRef{r, i, d};
        }
    }
    return best;
}

}  // namespace

TEST(LuxelLocator, FindsTheNearestLuxelAsAnExhaustiveSearchDoes) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.solids.push_back({{-40, -40, 0}, {40, 40, 100}});
    LitMap lit = lightMap(m.write(t.path(), "room"), "-fast");
    LuxelLocator locator(lit.run.layout);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> U(-260, 260), Z(-4, 260);
    const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    int found = 0;
    for (int k = 0; k < 600; ++k) {
        glm::vec3 p(U(rng), U(rng), Z(rng));
        const glm::vec3& n = normals[k % 6];
        auto a = locator.find(p, n, 1e6f), b = exhaustive(lit.run.layout, p, n);
        ASSERT_EQ(a.has_value(), b.has_value());
        if (!a) continue;
        ++found;
        EXPECT_EQ(a->raw, b->raw) << k;
        EXPECT_EQ(a->luxel, b->luxel) << k;
        EXPECT_FLOAT_EQ(a->distance, b->distance) << k;
    }
    EXPECT_EQ(found, 600);
    // Beyond the search distance nothing is found.
    EXPECT_FALSE(locator.find({0, 0, 5000}, {0, 0, 1}, 100.0f).has_value());
}

TEST(RawStore, DirectLightStaysLightAndTheFinishingTermsComeOnceAtTheEnd) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.worldspawnKeys = "\"_ambient\" \"10\"\n\"_minlight\" \"30\"\n\"_minvertexlight\" \"25\"\n";
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    m.quads.push_back({{{-200, -200, 16}, {-150, -200, 16}, {-150, -150, 16}, {-200, -150, 16}}, "textures/test/vertexlit"});
    LitMap lit = lightMap(m.write(t.path(), "room"), "-fast");
    size_t checked = 0, atMinimum = 0, unmapped = 0;
    for (size_t r = 0; r < lit.run.layout.raws.size(); ++r) {
        const RawLightmap& raw = lit.run.layout.raws[r];
        const LuxelStore& st = lit.run.stores[r];
        EXPECT_TRUE(st.indirect.empty()) << "no bounce pass ran";
        for (size_t i = 0; i < st.size(); ++i) {
            if (raw.samples[i].cluster < 0) {
                ++unmapped;
                continue;
            }
            // The direct light is the point light alone (inverse square and
            // cosine), with nothing of the ambient or the minimum in it.
            const SurfaceSample& s = raw.samples[i];
            // (the floor in the vertex-lit quad's shadow is left out)
            bool shadowed = s.origin.z < 16 && s.origin.x > -240 && s.origin.x < -140 && s.origin.y > -240 &&
                            s.origin.y < -140;
            if (shadowed) continue;
            glm::vec3 toLight = glm::vec3(0, 0, 128) - s.origin;
            float d = glm::length(toLight), cosine = glm::dot(s.normal, toLight / d);
            float want = cosine > 0 ? 300.0f * 7500.0f / std::max(256.0f, d * d) * cosine : 0.0f;
            EXPECT_NEAR(st.direct[i].x, want, 1e-3f * want + 1e-4f) << "raw " << r << " luxel " << i << " at " << s.origin.x << " " << s.origin.y << " " << s.origin.z;
            float finished = std::max(st.direct[i].x + 10.0f, 30.0f);
            EXPECT_FLOAT_EQ(st.light[i].x, finished);
            atMinimum += finished == 30.0f;
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000u);
    EXPECT_GT(atMinimum, 0u) << "some luxels (the ceiling's far corners) are held at the minimum";
    // Vertex-lit vertices: direct light, then ambient and the vertex minimum.
    const Bsp& b = lit.run.bsp;
    const BspSurface& vs = b.surfaces.back();
    ASSERT_EQ(vs.lightmapNum, kLightmapByVertex);
    for (int v = 0; v < vs.numVerts; ++v) {
        size_t k = size_t(vs.firstVert + v);
        EXPECT_GT(lit.run.vertexes.direct[k].x, 0.0f);
        EXPECT_FLOAT_EQ(lit.run.vertexes.light[k].x, std::max(lit.run.vertexes.direct[k].x + 10.0f, 25.0f));
        // and only the encoder turned it into a byte
        EXPECT_EQ(b.drawVerts[k].color[0], uint8_t(std::min(255.0f, lit.run.vertexes.light[k].x)));
    }
}

// The colour chain against q3map2's formulas, worked out by hand here: a
// value v on the 0..255 scale, times the scale, contrast, to the power
// 1/gamma on the 0..1 scale, with -exposure E the largest channel m mapped to
// 255 (1 - exp(-m/E)) and the others in proportion, saturation, divided by
// -compensate, then clamped keeping the colour (largest channel 255), and
// truncated.
TEST(ColorChain, GammaExposureCompensateAndTheColourKeepingClamp) {
    auto bytes = [](glm::vec3 c, float scale, const char* opts) {
        CaptureLog log;
        std::vector<std::string> args;
        for (std::string o : {std::string(opts)}) {
            size_t p = 0;
            while (p < o.size()) {
                size_t q = o.find(' ', p);
                if (q == std::string::npos) q = o.size();
                if (q > p) args.push_back(o.substr(p, q - p));
                p = q + 1;
            }
        }
        LightParseResult r = parseLightOptions(args, log);
        EXPECT_TRUE(r.errors.empty());
        return colorToBytes(c, scale, ColorConversion::fromOptions(r.options));
    };
    using B = std::array<uint8_t, 3>;
    // Defaults: values pass through, truncated.
    EXPECT_EQ(bytes({100.7f, 0.4f, 254.99f}, 1, ""), (B{100, 0, 254}));
    // The scale (a shader's q3map_lightmapBrightness, -vertexscale) first.
    EXPECT_EQ(bytes({50, 60, 70}, 2, ""), (B{100, 120, 140}));
    // Over 255: the colour is kept, the largest channel becomes 255.
    EXPECT_EQ(bytes({510, 255, 0}, 1, ""), (B{255, 127, 0}));
    // -gamma 2: 64 -> 255 * sqrt(64 / 255) = 127.75.
    EXPECT_EQ(bytes({64, 255, 16}, 1, "-gamma 2"), (B{127, 255, 63}));
    // -compensate 2 halves before the clamp: 510 -> 255, 100 -> 50; 600 -> 300
    // -> 255 with the others scaled by 255 / 300.
    EXPECT_EQ(bytes({510, 100, 0}, 1, "-compensate 2"), (B{255, 50, 0}));
    EXPECT_EQ(bytes({600, 300, 60}, 1, "-compensate 2"), (B{255, 127, 25}));
    // -contrast 50: factor 259 (50 + 255) / (255 (259 - 50)) = 1.4822 about 128,
    // before gamma: 200 -> 234.72, 100 -> 86.50.
    EXPECT_EQ(bytes({200, 100, 128}, 1, "-contrast 50"), (B{234, 86, 128}));
    // -exposure 100: the largest channel 300 -> 255 (1 - e^-3) = 242.30, the
    // others scaled by the same factor: 150 -> 121.15.
    EXPECT_EQ(bytes({300, 150, 0}, 1, "-exposure 100"), (B{242, 121, 0}));
    // Gamma comes before exposure: 200 with gamma 2 is 225.83, then
    // 255 (1 - e^(-225.83 / 100)) = 228.35.
    EXPECT_EQ(bytes({200, 200, 200}, 1, "-gamma 2 -exposure 100"), (B{228, 228, 228}));
    // -saturation 0: the Rec. 601-like luminance weights q3map2 uses.
    glm::vec3 c(200, 100, 50);
    float gray = 200 * 0.3086f + 100 * 0.6094f + 50 * 0.0820f;
    uint8_t g = uint8_t(gray);
    EXPECT_EQ(bytes(c, 1, "-saturation 0"), (B{g, g, g}));
}

// One point light seen from a grid cell: the directed light is the light's
// inverse-square value at the cell (no angle term for a point in space), the
// direction points at the light, and the ambient is worldspawn's; the lump
// holds their bytes and the direction's latitude/longitude.
TEST(LightGrid, APointLightGivesItsAnalyticValueAndDirection) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;  // interior -256..256 x -256..256 x 0..256; walls 16 thick
    m.worldspawnKeys = "\"_ambient\" \"10\"\n";
    const glm::vec3 light(32, 16, 200);
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"32 16 200\"\n\"light\" \"100\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "grid"), "");
    // Cells every 64 x 64 x 128 from (-256, -256, 0): 9 x 9 x 3.
    ASSERT_EQ(lit.run.grid.size(), 9u * 9u * 3u);
    int checked = 0;
    for (int gx : {2, 4, 6})
        for (int gy : {3, 4}) {
            size_t index = size_t(1 * 81 + gy * 9 + gx);
            glm::vec3 p(-256.0f + 64.0f * float(gx), -256.0f + 64.0f * float(gy), 128.0f);
            const GridSample& g = lit.run.grid[index];
            ASSERT_TRUE(g.valid) << index;
            glm::vec3 toLight = light - p;
            float d = glm::length(toLight);
            float want = 100.0f * 7500.0f / (d * d);
            EXPECT_NEAR(g.directed.x, want, 1e-3f * want) << "cell " << gx << " " << gy;
            EXPECT_NEAR(glm::dot(g.dir, toLight / d), 1.0f, 1e-5f);
            EXPECT_NEAR(g.ambient.x, 10.0f, 1e-4f);
            const uint8_t* b = &lit.run.bsp.lightGrid[index * 8];
            EXPECT_EQ(b[0], 10);
            EXPECT_EQ(b[3], uint8_t(std::min(255.0f, want)));
            // The engine's decoding of the two direction bytes.
            float lng = float(b[7]) * 2.0f * 3.14159265f / 255.0f, lat = float(b[6]) * 2.0f * 3.14159265f / 255.0f;
            glm::vec3 decoded(std::cos(lng) * std::sin(lat), std::sin(lng) * std::sin(lat), std::cos(lat));
            EXPECT_GT(glm::dot(decoded, toLight / d), 0.995f) << "cell " << gx << " " << gy;
            ++checked;
        }
    EXPECT_EQ(checked, 6);
}

// With -deluxe the stored direction at a luxel points at the light that
// lights it, in the store and in the deluxe page after each lightmap page.
TEST(Deluxe, TheStoredDirectionPointsAtASingleLight) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    const glm::vec3 light(-60, 40, 150);
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"-60 40 150\"\n\"light\" \"300\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "deluxe"), "-fast -deluxe");
    size_t checked = 0;
    for (size_t r = 0; r < lit.run.layout.raws.size(); ++r) {
        const RawLightmap& raw = lit.run.layout.raws[r];
        const LuxelStore& st = lit.run.stores[r];
        ASSERT_TRUE(st.directional());
        for (size_t i = 0; i < st.size(); ++i) {
            const SurfaceSample& s = raw.samples[i];
            if (s.cluster < 0 || st.direct[i].x <= 0) continue;
            glm::vec3 want = glm::normalize(light - s.origin);
            EXPECT_GT(glm::dot(glm::normalize(st.dir[i]), want), 0.9999f) << "raw " << r << " luxel " << i;
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000u);
    // The deluxe page: every lightmapped vertex's texel decodes to the
    // direction from that vertex to the light, within the byte precision and
    // the distance from the vertex to its luxel's sample.
    const Bsp& b = lit.run.bsp;
    ASSERT_EQ(b.lightmapPageCount() % 2, 0u);
    size_t vertices = 0;
    for (const BspSurface& s : b.surfaces) {
        if (s.lightmapNum < 0) continue;
        for (int v = 0; v < s.numVerts; ++v) {
            const BspDrawVert& dv = b.drawVerts[size_t(s.firstVert + v)];
            int x = std::clamp(int(dv.lightmap[0] * 128.0f), 0, 127), y = std::clamp(int(dv.lightmap[1] * 128.0f), 0, 127);
            const uint8_t* px = b.lightmaps.data() + size_t(s.lightmapNum + 1) * kLightmapPageBytes + size_t(y * 128 + x) * 3;
            glm::vec3 decoded(px[0] / 127.5f - 1.0f, px[1] / 127.5f - 1.0f, px[2] / 127.5f - 1.0f);
            glm::vec3 want = glm::normalize(light - glm::vec3(dv.xyz.x, dv.xyz.y, dv.xyz.z));
            EXPECT_GT(glm::dot(glm::normalize(decoded), want), 0.98f) << "vertex " << v;
            ++vertices;
        }
    }
    EXPECT_GE(vertices, 24u);
}

// -deluxemode 1: each texel holds the direction in its luxel's tangent frame
// (q3map2's: tangent n x z, flipped for normals with x > 0, y < 0 or z < 0),
// so decoding it back through that frame gives the world direction again;
// a light straight along the normal is (0 0 1) on every wall and floor.
TEST(Deluxe, TangentModeStoresTheDirectionInTheLuxelsFrame) {
    EXPECT_NEAR(glm::length(deluxeTangentSpace({0, 0, 1}, {0, 0, 1}) - glm::vec3(0, 0, 1)), 0, 1e-6);
    EXPECT_NEAR(glm::length(deluxeTangentSpace({1, 0, 0}, {0, 1, 0}) - glm::vec3(1, 0, 0)), 0, 1e-6);
    EXPECT_NEAR(glm::length(deluxeTangentSpace({0, 0, -1}, {1, 0, 0}) - glm::vec3(1, 0, 0)), 0, 1e-6);
    EXPECT_NEAR(glm::length(deluxeTangentSpace({0, -1, 0}, {0, 0, 1}) - glm::vec3(0, 1, 0)), 0, 1e-6);
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    const glm::vec3 light(-60, 40, 150);
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"-60 40 150\"\n\"light\" \"300\"\n}\n";
    const auto path = m.write(t.path(), "tangent");
    LitMap world = lightMap(path, "-fast -deluxe");
    LitMap tangent = lightMap(path, "-fast -deluxe -deluxemode 1");
    const Bsp& a = world.run.bsp;
    const Bsp& b = tangent.run.bsp;
    ASSERT_EQ(a.lightmaps.size(), b.lightmaps.size());
    size_t checked = 0;
    for (const BspSurface& s : a.surfaces) {
        if (s.lightmapNum < 0) continue;
        const glm::vec3 n(s.lightmapVecs[2].x, s.lightmapVecs[2].y, s.lightmapVecs[2].z);
        if (glm::length(n) < 0.5f) continue;
        for (int v = 0; v < s.numVerts; ++v) {
            const BspDrawVert& dv = a.drawVerts[size_t(s.firstVert + v)];
            int x = std::clamp(int(dv.lightmap[0] * 128.0f), 0, 127), y = std::clamp(int(dv.lightmap[1] * 128.0f), 0, 127);
            const size_t at = size_t(s.lightmapNum + 1) * kLightmapPageBytes + size_t(y * 128 + x) * 3;
            auto decode = [](const uint8_t* p) { return glm::vec3(p[0], p[1], p[2]) / 127.5f - glm::vec3(1); };
            const glm::vec3 w = glm::normalize(decode(&a.lightmaps[at]));
            const glm::vec3 want = deluxeTangentSpace(n, w);
            const glm::vec3 got = decode(&b.lightmaps[at]);
            EXPECT_NEAR(glm::length(got - want), 0, 0.02f) << "vertex " << v;
            ++checked;
        }
    }
    EXPECT_GE(checked, 24u);
}

// Dirt in a corner of known occlusion: a floor sample at distance h from a
// wall. q3map2's ordered cone (16 azimuths x 3 elevations at 14.67, 44 and
// 73.33 degrees from the normal, plus the normal itself) is traced here
// analytically against the wall plane: each ray that meets the wall within
// -dirtdepth at distance t gathers 1 - t / depth, and dirt = 1 - gather / 49.
TEST(Dirt, AFloorSampleNearAWallGathersTheAnalyticOcclusion) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;  // walls at x = +-256, y = +-256; ceiling at 256
    LitMap lit = lightMap(m.write(t.path(), "corner"), "-fast");
    CaptureLog log;
    LightOptions opt;
    opt.dirty = true;
    std::unique_ptr<TraceScene> scene = buildLightTraceScene(lit.inputs, opt, log);
    const float depth = 128;
    for (float h : {4.0f, 16.0f, 40.0f, 80.0f, 127.0f, 200.0f}) {
        SurfaceSample s;
        s.origin = {256.0f - h, 10.0f, 1.0f};
        s.normal = {0, 0, 1};
        s.cluster = 0;
        std::vector<float> dirt = dirtForSamples({s}, *scene, DirtSettings{}, 0);
        double gather = 0;
        const double pi = 3.14159265358979323846, step = 88.0 / 3.0 * pi / 180.0;
        auto trace = [&](double dx) {
            if (dx <= 0) return;
            double tHit = h / dx;
            if (tHit < depth) gather += 1.0 - tHit / depth;
        };
        for (int i = 0; i < 16; ++i)
            for (int j = 0; j < 3; ++j) trace(std::sin(step * (0.5 + j)) * std::cos(2 * pi * i / 16));
        trace(0);  // the normal itself never meets the wall
        float want = float(1.0 - gather / 49.0);
        EXPECT_NEAR(dirt[0], want, 2e-3f) << "h=" << h;
        if (h >= depth) {
            EXPECT_EQ(dirt[0], 1.0f);
        }
    }
}
