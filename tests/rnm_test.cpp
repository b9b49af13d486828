// Radiosity normal mapping against analytic values: the basis itself
// (orthonormal, 54.74 degrees from the normal, sum of squared projections 1),
// the split of one light among the three directions, and whole light runs
// of a room with a bumped wall: a point light on one side makes the basis
// facing it the brightest by the analytic ratio, a flat normal map
// reconstructs the flat value, a mirrored texture mapping keeps the basis
// facing the light, bounced light fills all three, and the output is the
// same at one and two threads.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "common/strings.h"
#include "hdr/hdr_files.h"
#include "image/image.h"
#include "image/tga_write.h"
#include "rnm_basis.h"
#include "ssbump.h"
#include "support/box_map.h"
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

textures/test/bumped
{
	q3map_rnm 1
	{
		map $lightmap
	}
}
)";

const float kSqrt3 = std::sqrt(3.0f);

// A room with a bumped wall at x = 200 (a quad facing -x) and a point light.
BoxMap bumpedRoom(const glm::vec3& light, float intensity = 300) {
    BoxMap m;
    m.mins = {-256, -256, 0};
    m.maxs = {256, 256, 256};
    // A bumped quad standing in front of the +x wall.
    BoxMap::Quad q;
    q.v[0] = {200, -200, 20};  // wound to face -x
    q.v[1] = {200, -200, 236};
    q.v[2] = {200, 200, 236};
    q.v[3] = {200, 200, 20};
    q.shader = "textures/test/bumped";
    m.quads.push_back(q);
    m.entities = format("{\n\"classname\" \"light\"\n\"origin\" \"%g %g %g\"\n\"light\" \"%g\"\n}\n", light.x, light.y,
                        light.z, intensity);
    return m;
}

struct BasisProbe {
    glm::vec3 flat;
    glm::vec3 basis[3];
    glm::vec3 origin, normal;
    size_t raw;
};

BasisProbe probeBasis(const LitMap& lit, const glm::vec3& point, const glm::vec3& normal) {
    auto p = probeLuxel(lit.run, lit.run.bsp, point, normal);
    EXPECT_TRUE(p.has_value());
    BasisProbe b{};
    if (!p) return b;
    const LuxelStore& st = lit.run.stores[p->raw];
    EXPECT_TRUE(st.bumped());
    b.flat = st.light[p->index];
    for (size_t i = 0; i < 3; ++i) b.basis[i] = st.bumped() ? st.basis[i][p->index] : glm::vec3(0);
    b.origin = p->origin;
    b.normal = p->normal;
    b.raw = p->raw;
    return b;
}

}  // namespace

TEST(RnmBasis, IsOrthonormalAt5474DegreesFromTheNormal) {
    const RnmBasis& b = rnmTangentBasis();
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(glm::length(b[size_t(i)]), 1.0f, 1e-6f);
        EXPECT_NEAR(std::acos(b[size_t(i)].z) * 180 / 3.14159265f, 54.7356f, 1e-3f);
        for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(b[size_t(i)], b[size_t(j)]), 0.0f, 1e-6f);
    }
    // In the world, for any normal and texture axis.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    for (int k = 0; k < 200; ++k) {
        glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        glm::vec3 s(u(rng), u(rng), u(rng));
        RnmBasis w = rnmWorldBasis(n, s, k % 2 == 1);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(glm::dot(w[size_t(i)], n), 1 / kSqrt3, 1e-5f);
            for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(w[size_t(i)], w[size_t(j)]), 0.0f, 1e-5f);
        }
        // b0 leans along s (projected into the plane).
        glm::vec3 sp = glm::normalize(s - n * glm::dot(s, n));
        EXPECT_NEAR(glm::dot(w[0], sp), std::sqrt(2.0f / 3.0f), 1e-4f);
    }
}

TEST(RnmBasis, SquaredProjectionsOfAnyDirectionAboveTheSurfaceSumToOne) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1, 1);
    const RnmBasis& b = rnmTangentBasis();
    for (int k = 0; k < 1000; ++k) {
        glm::vec3 l(u(rng), u(rng), std::fabs(u(rng)));
        l = glm::normalize(l);
        float sum = 0;
        for (const glm::vec3& bi : b) sum += glm::dot(bi, l) * glm::dot(bi, l);
        EXPECT_NEAR(sum, 1.0f, 1e-5f);
    }
}

TEST(RnmBasis, LightSplitsByTheBasisCosinesAndAFlatNormalMapReconstructsTheFlatValue) {
    const RnmBasis& b = rnmTangentBasis();
    const glm::vec3 n(0, 0, 1);
    // Along the normal: the flat value in each.
    glm::vec3 out[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
    addToBasis(b, n, n, glm::vec3(90), 1.0f, out);
    for (auto& o : out) EXPECT_NEAR(o.x, 90.0f, 1e-3f);
    // From 30 degrees off the normal towards +x: flat = I cos 30; basis i =
    // sqrt(3) I (b_i . L); the mean of the three is the flat value.
    glm::vec3 l = glm::normalize(glm::vec3(0.5f, 0, std::sqrt(3.0f) / 2));
    const float I = 100;
    glm::vec3 flat(I * glm::dot(n, l));
    glm::vec3 o2[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
    addToBasis(b, n, l, flat, glm::dot(n, l), o2);
    float mean = 0;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(o2[i].x, kSqrt3 * I * std::max(0.0f, glm::dot(b[size_t(i)], l)), 1e-3f);
        mean += o2[i].x / 3;
    }
    EXPECT_NEAR(mean, flat.x, 1e-3f);
    // Grazing from -x: b0 (leaning +x) gets nothing, b1 and b2 the same.
    glm::vec3 g = glm::normalize(glm::vec3(-1, 0, 0.2f));
    glm::vec3 o3[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
    addToBasis(b, n, g, glm::vec3(I * g.z), g.z, o3);
    EXPECT_EQ(o3[0].x, 0.0f);
    EXPECT_NEAR(o3[1].x, o3[2].x, 1e-3f);
    EXPECT_GT(o3[1].x, I * g.z);  // brighter than the flat value: the bumps facing the light catch it
}

TEST(RnmLight, APointLightBesideABumpedWallLightsTheBasisFacingItByTheAnalyticRatio) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    // The light in front of the wall and off to +y and up: towards one side of the tangent plane.
    const glm::vec3 lightPos(100, 150, 200);
    LitMap lit = lightMap(bumpedRoom(lightPos).write(t.path(), "rnm"), "-rnm");
    const float photons = 300.0f * 7500.0f;
    int meanChecked = 0;
    for (glm::vec3 p : {glm::vec3(200, 0, 128), glm::vec3(200, 100, 60), glm::vec3(200, -150, 200), glm::vec3(200, 140, 190)}) {
        BasisProbe b = probeBasis(lit, p, {-1, 0, 0});
        glm::vec3 toLight = lightPos - b.origin;
        float d = glm::length(toLight);
        glm::vec3 l = toLight / d;
        EXPECT_NEAR(b.flat.x, photons / (d * d) * glm::dot(b.normal, l), 0.01f * b.flat.x);
        // The wall's texture axes: s along +y, t along +z (planar projection).
        RnmBasis w = rnmWorldBasis(b.normal, glm::vec3(0, 1, 0), glm::dot(b.normal, glm::cross(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1))) < 0);
        int brightest = 0, facing = 0;
        bool allFacing = true;
        for (int i = 0; i < 3; ++i) {
            allFacing = allFacing && glm::dot(w[size_t(i)], l) > 0;
            float expect = kSqrt3 * photons / (d * d) * std::max(0.0f, glm::dot(w[size_t(i)], l));
            EXPECT_NEAR(b.basis[i].x, expect, 0.01f * expect + 0.01f) << "basis " << i << " at " << p.y << " " << p.z;
            if (b.basis[i].x > b.basis[brightest].x) brightest = i;
            if (glm::dot(w[size_t(i)], l) > glm::dot(w[size_t(facing)], l)) facing = i;
        }
        EXPECT_EQ(brightest, facing);
        // Where the light is above all three basis directions, their mean is the flat value.
        if (allFacing) {
            ++meanChecked;
            EXPECT_NEAR((b.basis[0].x + b.basis[1].x + b.basis[2].x) / 3, b.flat.x, 0.01f * b.flat.x);
        } else {
            EXPECT_GT((b.basis[0].x + b.basis[1].x + b.basis[2].x) / 3, b.flat.x);
        }
    }
    EXPECT_GE(meanChecked, 1);
    // The other walls are not bumped.
    auto floor = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(floor.has_value());
    EXPECT_FALSE(lit.run.stores[floor->raw].bumped());
}

TEST(RnmLight, AMirroredMappingKeepsTheBasisFacingTheLight) {
    // The same wall with its texture's s axis reversed (st mirrored): the
    // frame's y flips with it, so basis 1 and 2 trade their world directions
    // and the one facing the light is still the brightest.
    TempDir t;
    writeShaders(t.path(), kShaders);
    // Level with a row of the wall's luxels (its grid starts at its lowest
    // corner, z = 20), off to +y.
    const glm::vec3 lightPos(100, 180, 132);
    BoxMap m = bumpedRoom(lightPos);
    auto run = [&](bool mirror) {
        Bsp b = m.build();
        if (mirror)
            for (BspSurface& s : b.surfaces)
                if (std::string(b.shaders[size_t(s.shaderNum)].name) == "textures/test/bumped")
                    for (int k = 0; k < s.numVerts; ++k) b.drawVerts[size_t(s.firstVert + k)].st[0] *= -1;
        std::filesystem::path p = t / "baseq3" / "maps" / (mirror ? "mirrored.bsp" : "plain.bsp");
        std::filesystem::create_directories(p.parent_path());
        writeFile(p, serializeBsp(b));
        return lightMap(p, "-rnm");
    };
    LitMap plain = run(false), mirrored = run(true);
    BasisProbe a = probeBasis(plain, {200, 0, 132}, {-1, 0, 0});
    BasisProbe b = probeBasis(mirrored, {200, 0, 132}, {-1, 0, 0});
    EXPECT_NEAR(a.flat.x, b.flat.x, 1e-3f * a.flat.x);
    // s reversed: b0 leans the other way (towards -y), and b1/b2 keep one
    // on each side; whichever faces +y (the light) is the brightest.
    glm::vec3 l = glm::normalize(lightPos - a.origin);
    RnmBasis wa = rnmWorldBasis(a.normal, {0, 1, 0}, glm::dot(a.normal, glm::cross(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1))) < 0);
    RnmBasis wb = rnmWorldBasis(b.normal, {0, -1, 0}, glm::dot(b.normal, glm::cross(glm::vec3(0, -1, 0), glm::vec3(0, 0, 1))) < 0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a.basis[i].x, kSqrt3 * a.flat.x / glm::dot(a.normal, l) * std::max(0.0f, glm::dot(wa[size_t(i)], l)),
                    0.01f * a.flat.x);
        EXPECT_NEAR(b.basis[i].x, kSqrt3 * b.flat.x / glm::dot(b.normal, l) * std::max(0.0f, glm::dot(wb[size_t(i)], l)),
                    0.01f * b.flat.x);
    }
    // Plain: s = +y, b0 leans towards the light; mirrored: b0 leans away.
    EXPECT_GT(a.basis[0].x, a.basis[1].x);
    EXPECT_GT(a.basis[0].x, a.basis[2].x);
    EXPECT_LT(b.basis[0].x, b.basis[1].x + b.basis[2].x);
    EXPECT_LT(b.basis[0].x, a.basis[0].x * 0.5f);
    // The vertical component of the light is zero: the two side bases
    // (up-leaning and down-leaning) get the same in both runs.
    EXPECT_NEAR(a.basis[1].x, a.basis[2].x, 0.01f * a.flat.x);
    EXPECT_NEAR(b.basis[1].x, b.basis[2].x, 0.01f * b.flat.x);
}

TEST(RnmLight, BouncedLightFillsAllThreeBases) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    // Direct light reaches the bumped wall from the room's middle; bounced
    // light from the floor, ceiling and side walls reaches it from every side.
    LitMap direct = lightMap(bumpedRoom({0, 0, 128}).write(t.path(), "bounce"), "-rnm -fast");
    LitMap bounced = lightMap(t / "baseq3" / "maps" / "bounce.bsp", "-rnm -fast -radiosity -bouncescale 0.25 -bounce 2");
    BasisProbe d = probeBasis(direct, {200, 0, 128}, {-1, 0, 0});
    BasisProbe b = probeBasis(bounced, {200, 0, 128}, {-1, 0, 0});
    for (int i = 0; i < 3; ++i) EXPECT_GT(b.basis[i].x, d.basis[i].x * 1.01f) << i;
    EXPECT_GT(b.flat.x, d.flat.x * 1.01f);
    // The bounced part, basis by basis, averages to the bounced flat part
    // within the spread of its directions.
    float flatGain = b.flat.x - d.flat.x, meanGain = 0;
    for (int i = 0; i < 3; ++i) meanGain += (b.basis[i].x - d.basis[i].x) / 3;
    EXPECT_NEAR(meanGain, flatGain, 0.25f * flatGain);
}

TEST(RnmLight, SidecarsCarryTheBasisLayersAndAreTheSameAtAnyThreadCount) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    std::filesystem::path bsp = bumpedRoom({100, 150, 200}).write(t.path(), "threads");
    LitMap one = lightMap(bsp, "-rnm", 1), two = lightMap(bsp, "-rnm", 2);
    // One bumped surface (the quad), so one bumped raw lightmap, lit at
    // both thread counts with the same basis light luxel for luxel.
    ASSERT_EQ(one.run.stores.size(), two.run.stores.size());
    size_t bumpedStores = 0, litBasisLuxels = 0;
    for (size_t r = 0; r < one.run.stores.size(); ++r) {
        const LuxelStore &a = one.run.stores[r], &b = two.run.stores[r];
        ASSERT_EQ(a.bumped(), b.bumped()) << "raw " << r;
        if (!a.bumped()) continue;
        ++bumpedStores;
        ASSERT_EQ(a.basis[0].size(), size_t(a.width) * size_t(a.height));
        for (size_t i = 0; i < 3; ++i) {
            EXPECT_EQ(a.basis[i], b.basis[i]) << "raw " << r << " basis " << i;
            for (const glm::vec3& v : a.basis[i]) litBasisLuxels += v.x > 0;
        }
    }
    EXPECT_EQ(bumpedStores, 1u);
    EXPECT_GT(litBasisLuxels, 100u);
    const size_t pages = one.run.bsp.lightmapPageCount();
    ASSERT_GE(pages, 1u);
    EXPECT_EQ(one.run.bsp.lightmaps, two.run.bsp.lightmaps);

    CaptureLog log;
    const LightOptions opt = parseLightOptions({"-rnm"}, log).options;
    auto a = hdrSidecars(one.run, OutputFileSettings::from(opt)), b = hdrSidecars(two.run, OutputFileSettings::from(opt));
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    std::map<std::string, const std::vector<uint8_t>*> files;
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].first, b[i].first);
        EXPECT_EQ(a[i].second, b[i].second) << a[i].first;
        files[a[i].first] = &a[i].second;
    }
    // An EXR per lump page with the flat layer and the three basis layers;
    // the basis layers light up somewhere (on the bumped wall's page).
    size_t litBasisTexels[3] = {0, 0, 0};
    for (size_t p = 0; p < pages; ++p) {
        const std::string name = format("lm_%04zu.exr", p);
        ASSERT_TRUE(files.count(name)) << name << " missing";
        writeFile(t / name, *files[name]);
        int w = 0, h = 0;
        auto layers = readExr((t / name).string(), w, h);
        EXPECT_EQ(w, 128);
        EXPECT_EQ(h, 128);
        std::vector<std::string> names;
        for (auto& l : layers) names.push_back(l.name);
        ASSERT_EQ(names, (std::vector<std::string>{"", "rnm0", "rnm1", "rnm2"})) << name;
        for (size_t k = 0; k < 3; ++k) {
            ASSERT_EQ(layers[k + 1].rgb.size(), size_t(w) * size_t(h) * 3) << name;
            for (size_t i = 0; i < layers[k + 1].rgb.size(); i += 3) litBasisTexels[k] += layers[k + 1].rgb[i] > 0;
        }
    }
    for (size_t k = 0; k < 3; ++k) EXPECT_GT(litBasisTexels[k], 100u) << "rnm" << k;
    EXPECT_FALSE(files.count(format("lm_%04zu.exr", pages))) << "one EXR per page";
    // Nine floats (three basis colours) for every drawvert.
    ASSERT_TRUE(files.count("vertexrnm.q3lf"));
    std::string kind;
    uint32_t comps = 0;
    std::vector<float> vrnm = decodeFloatSidecar(*files["vertexrnm.q3lf"], kind, comps);
    EXPECT_EQ(kind, "VRNM");
    EXPECT_EQ(comps, 9u);
    EXPECT_EQ(vrnm.size(), one.run.bsp.drawVerts.size() * 9);
    EXPECT_FALSE(one.run.bsp.drawVerts.empty());
}

namespace {

Image heightImage(int w, int h, const std::function<float(int, int)>& f) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * size_t(h) * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint8_t v = uint8_t(std::lround(std::clamp(f(x, y), 0.0f, 1.0f) * 255));
            uint8_t* p = &img.rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
            p[0] = p[1] = p[2] = v;
            p[3] = 255;
        }
    return img;
}

}  // namespace

TEST(Ssbump, AFlatHeightFieldIsOpenInEveryChannel) {
    ThreadPool pool(2);
    std::vector<uint8_t> out = makeSsbump(heightImage(32, 32, [](int, int) { return 0.5f; }), {}, pool);
    ASSERT_EQ(out.size(), 32u * 32u * 3u);
    for (uint8_t v : out) EXPECT_EQ(v, 255);
}

TEST(Ssbump, ABumpShadowsTheSideAwayFromEachBasisDirection) {
    // A cone 24 texels across and 8 high in a 64 x 64 field.
    ThreadPool pool(2);
    SsbumpOptions opt;
    opt.height = 8;
    auto cone = [](int x, int y) {
        float d = std::sqrt(float((x - 32) * (x - 32) + (y - 32) * (y - 32)));
        return std::max(0.0f, 1 - d / 12);
    };
    std::vector<uint8_t> out = makeSsbump(heightImage(64, 64, cone), opt, pool);
    ASSERT_EQ(out.size(), 64u * 64u * 3u);
    auto at = [&](int x, int y, int c) { return int(out[(size_t(y) * 64 + size_t(x)) * 3 + size_t(c)]); };
    // b0 leans +x. West of the cone, the cone stands in b0's sky: channel 0
    // is lower there than at the same distance east.
    EXPECT_LT(at(17, 32, 0), at(47, 32, 0) - 10);
    // b1 leans +y (down the image), b2 -y: the mirror images about the row.
    EXPECT_NEAR(at(17, 32, 1), at(17, 32, 2), 3);
    EXPECT_LT(at(32, 17, 1), at(32, 47, 1) - 10);
    EXPECT_LT(at(32, 47, 2), at(32, 17, 2) - 10);
    // On the cone's flanks: the east flank faces b0, the west flank away from it.
    EXPECT_GT(at(38, 32, 0), at(26, 32, 0) + 30);
    // Far from the cone, open ground.
    EXPECT_GE(at(2, 2, 0), 250);
    EXPECT_GE(at(2, 2, 1), 250);
}

TEST(Ssbump, TheStageWritesATga) {
    TempDir t;
    Image img = heightImage(16, 16, [](int x, int) { return x < 8 ? 0.0f : 1.0f; });
    std::vector<uint8_t> rgb(16 * 16 * 3);
    for (size_t i = 0; i < 256; ++i) rgb[i * 3] = rgb[i * 3 + 1] = rgb[i * 3 + 2] = img.rgba[i * 4];
    writeFile(t / "h.tga", encodeTga24(rgb, 16, 16));
    auto r = runCommand({Q3MAP2_BINARY, "-ssbump", "-height", "4", (t / "h.tga").string(), (t / "s.tga").string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto out = decodeImage(readFile(t / "s.tga"), "s.tga");
    ASSERT_TRUE(out.has_value());
    EXPECT_EQ(out->width, 16);
    EXPECT_EQ(out->height, 16);
    ASSERT_EQ(out->rgba.size(), 16u * 16u * 4u);
    // A step up at x = 8 facing -x: the texel at the foot of the step (x = 7) loses the b0 sky.
    EXPECT_LT(out->rgba[(4 * 16 + 7) * 4 + 0], out->rgba[(4 * 16 + 12) * 4 + 0]);
    r = runCommand({Q3MAP2_BINARY, "-ssbump", (t / "missing.tga").string(), (t / "s2.tga").string()});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("missing.tga: no such file"), std::string::npos) << r.output;
}
