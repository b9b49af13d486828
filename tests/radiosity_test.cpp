// Bounced light against what it must be: the furnace (a closed box whose
// walls all emit and reflect converges to direct / (1 - reflectivity)), the
// form factor between parallel plates, energy that never grows from bounce
// to bounce, no light through a wall, and colour bleeding in the Cornell box.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "image/tga_write.h"
#include "directions.h"
#include "light_bounce.h"
#include "light_trace.h"
#include "support/luxel_locator.h"
#include "radiosity_transfers.h"
#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3;
using namespace q3test;

namespace {

// A flat colour texture the shader takes its reflectivity from.
void writeTexture(const TempDir& t, const std::string& name, uint8_t r, uint8_t g, uint8_t b) {
    std::vector<uint8_t> rgb(8 * 8 * 3);
    for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = r, rgb[i + 1] = g, rgb[i + 2] = b;
    writeFile(t / ("baseq3/textures/test/" + name + ".tga"), encodeTga24(rgb, 8, 8));
}

// Every wall emits (no backsplash, one piece per face) and reflects `grey`.
BoxMap furnace(const TempDir& t, uint8_t grey) { return furnaceBox(t.path(), grey); }

}  // namespace

// Closed box, every wall emitting E and reflecting rho: the light converges
// to E / (1 - rho) everywhere, so total / direct = 1 / (1 - rho) at every
// luxel, for two reflectivities.
TEST(Radiosity, FurnaceConvergesToDirectOverOneMinusReflectivity) {
    for (uint8_t grey : {uint8_t(128), uint8_t(204)}) {
        TempDir t;
        BoxMap m = furnace(t, grey);
        std::filesystem::path bsp = m.write(t.path(), "furnace");
        LitMap lit = lightMap(bsp, "-radiosity");
        const double rho = double(grey) / 255.0, want = 1.0 / (1.0 - rho);
        int probed = 0;
        double worst = 0;
        // Probes on each wall, away from its edges.
        const glm::vec3 points[] = {{0, 0, 0},       {100, -80, 0},  {0, 0, 512},   {-90, 60, 512}, {256, 0, 256},
                                    {256, 120, 100}, {-256, 0, 256}, {0, 256, 300}, {0, -256, 200}};
        const glm::vec3 normals[] = {{0, 0, 1},  {0, 0, 1}, {0, 0, -1}, {0, 0, -1}, {-1, 0, 0},
                                     {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}};
        for (size_t k = 0; k < std::size(points); ++k) {
            auto ref = LuxelLocator(lit.run.layout).find(points[k], normals[k], 32);
            ASSERT_TRUE(ref.has_value()) << k;
            const LuxelStore& st = lit.run.stores[ref->raw];
            ASSERT_FALSE(st.indirect.empty());
            double direct = st.direct[ref->luxel].x, total = direct + st.indirect[ref->luxel].x;
            ASSERT_GT(direct, 10.0);
            double ratio = total / direct;
            worst = std::max(worst, std::fabs(ratio / want - 1));
            EXPECT_NEAR(ratio, want, 0.01 * want) << "rho " << rho << " probe " << k;
            ++probed;
        }
        std::printf("furnace rho %.3f: total / direct wants %.4f, worst deviation %.3f%% over %d probes\n", rho, want,
                    100 * worst, probed);
    }
}

// -bounce N is q3map2's bounce: each wall of the furnace becomes an area
// light of 562.5 x 0.25 = 140.625 (q3map2's radiosity value times its bounce
// scale) coloured texture / 255 x light / 255, over the same windings as its
// surface light of 100 x 3 x 0.25 = 75 (q3map_lightSubdivide 4096 keeps both
// whole). A point sees the same form factors of both, so each bounce is the
// last one's light times r = 140.625 / 75 x rho x E / 255 (E: the light on
// the walls, about the probe's own). -bounce 1 gives 1 + r; -bounce 8 the
// sum of r^k to k = 8 (q3map2's own 1.38 here, against the physical 2.008).
TEST(Radiosity, FurnaceWithBounceNFollowsQ3map2sBounceLights) {
    TempDir t;
    BoxMap m = furnace(t, 128);
    std::filesystem::path bsp = m.write(t.path(), "furnace");
    const double rho = 128.0 / 255.0;
    for (int bounces : {1, 8}) {
        LitMap lit = lightMap(bsp, "-bounce " + std::to_string(bounces));
        for (const glm::vec3& p : {glm::vec3(0, 0, 0), glm::vec3(0, 0, 512), glm::vec3(256, 0, 256)}) {
            const glm::vec3 n = p.z == 0 ? glm::vec3(0, 0, 1) : p.z == 512 ? glm::vec3(0, 0, -1) : glm::vec3(-1, 0, 0);
            auto ref = LuxelLocator(lit.run.layout).find(p, n, 32);
            ASSERT_TRUE(ref.has_value());
            const LuxelStore& st = lit.run.stores[ref->raw];
            ASSERT_FALSE(st.indirect.empty());
            const double direct = st.direct[ref->luxel].x, total = direct + st.indirect[ref->luxel].x;
            const double r = 140.625 / 75.0 * rho * direct / 255.0;
            double want = 0, rk = 1;
            for (int k = 0; k <= bounces; ++k, rk *= r) want += rk;
            EXPECT_NEAR(total / direct, want, 0.02 * want) << "-bounce " << bounces << " at " << p.x << " " << p.z;
            std::printf("furnace -bounce %d at (%g %g %g): direct %.2f, total / direct %.4f, wants %.4f\n", bounces,
                        p.x, p.y, p.z, direct, total / direct, want);
        }
    }
}

// -dump writes each bounce's lights as q3map2 does, a prefab of point light
// entities beside the BSP: in the furnace every wall's two triangles, each a
// light of int(562.5 x 0.25) = 140 coloured 128/255 x 75/255.
TEST(Radiosity, DumpWritesEachBouncesLightsAsAPrefab) {
    auto readText = [](const std::filesystem::path& p) {
        std::vector<uint8_t> b = readFile(p);
        return std::string(b.begin(), b.end());
    };
    TempDir t;
    BoxMap m = furnace(t, 128);
    std::filesystem::path bsp = m.write(t.path(), "furnace");
    LitMap lit = lightMap(bsp, "-bounce 2 -dump");
    for (const char* name : {"furnace_bounce_000.map", "furnace_bounce_001.map"}) {
        const std::filesystem::path dump = bsp.parent_path() / name;
        ASSERT_TRUE(std::filesystem::exists(dump)) << dump;
        const std::string text = readText(dump);
        size_t lights = 0;
        for (size_t at = text.find("\"classname\" \"light\""); at != std::string::npos;
             at = text.find("\"classname\" \"light\"", at + 1))
            ++lights;
        EXPECT_EQ(lights, 12u) << name;
        EXPECT_NE(text.find("\"light\" \"140\""), std::string::npos) << name;
    }
    const std::string first = readText(bsp.parent_path() / "furnace_bounce_000.map");
    const size_t c = first.find("\"_color\" \"");
    ASSERT_NE(c, std::string::npos);
    const float red = std::stof(first.substr(c + 11));
    EXPECT_NEAR(red, 128.0f / 255.0f * 75.0f / 255.0f, 0.002f);
}

// The transfers from a receiver at the centre of a plate to a parallel
// square plate above it add up to the analytic form factor of the square.
TEST(Radiosity, ParallelPlatesMatchTheAnalyticFormFactor) {
    TempDir t;
    writeShaders(t.path(), "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;
    m.mins = {-1024, -1024, 0};
    m.maxs = {1024, 1024, 1024};
    // A 256 x 256 plate facing down at z = 300, over the floor's centre.
    m.solids.push_back({{-128, -128, 300}, {128, 128, 316}});
    LitMap lit = lightMap(m.write(t.path(), "plates"), "-fast");
    CaptureLog log;
    std::unique_ptr<TraceScene> scene = buildLightTraceScene(lit.inputs, LightOptions{}, log);
    PatchSettings ps;
    ps.patchSize = 2;
    PatchSet set = buildPatches(lit.inputs, lit.run.settings, lit.run.layout, lit.run.stores, lit.run.vertexes,
                                scene->geometry(), ps);
    // The receiver: the floor patch nearest the centre.
    size_t receiver = 0;
    float best = 1e30f;
    for (size_t i = 0; i < set.patches.size(); ++i) {
        const Patch& p = set.patches[i];
        if (p.normal.z < 0.9f) continue;
        float d = glm::length(p.origin - glm::vec3(0, 0, 0));
        if (d < best) best = d, receiver = i;
    }
    ASSERT_LT(best, 40.0f);
    std::vector<uint32_t> senders;
    std::vector<float> weights;
    receiverTransfers(set, lit.run.layout, lit.inputs.bsp, *scene, cosineHemisphere(16384), receiver, senders,
                      weights);
    double toPlate = 0, total = 0;
    for (size_t k = 0; k < senders.size(); ++k) {
        const Patch& s = set.patches[senders[k]];
        total += weights[k];
        // (the plate's edge patches take luxels up to one luxel past its edge)
        if (s.normal.z < -0.9f && std::fabs(s.origin.z - 300) < 1 && std::fabs(s.origin.x) < 144 &&
            std::fabs(s.origin.y) < 144)
            toPlate += weights[k];
    }
    // A differential area under the corner of an a x b rectangle at height h
    // (Howell's catalogue C-11): F = 1/(2 pi) [X / sqrt(1 + X^2) atan(Y / sqrt(1 + X^2)) + (X <-> Y)], X = a/h.
    auto corner = [](double a, double b, double h) {
        double X = a / h, Y = b / h;
        return (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
                Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y))) /
               (2 * 3.14159265358979323846);
    };
    const Patch& r = set.patches[receiver];
    double h = 300 - r.origin.z;
    double want = corner(128 - r.origin.x, 128 - r.origin.y, h) + corner(128 + r.origin.x, 128 - r.origin.y, h) +
                  corner(128 - r.origin.x, 128 + r.origin.y, h) + corner(128 + r.origin.x, 128 + r.origin.y, h);
    std::printf("plate form factor: transfers %.4f, analytic %.4f; all transfers %.4f\n", toPlate, want, total);
    // 16384 stratified rays: the count's noise is about 1%.
    EXPECT_NEAR(toPlate, want, 0.03 * want);
    EXPECT_LE(total, 1.0 + 1e-6);
}

// Energy: each bounce sends no more than the one before times the largest
// reflectivity, and the light each patch receives in a bounce is at most
// what its view of senders allows.
TEST(Radiosity, EnergyNeverGrowsFromBounceToBounce) {
    TempDir t;
    BoxMap m = furnace(t, 230);
    LitMap lit = lightMap(m.write(t.path(), "energy"), "-fast");
    CaptureLog log;
    std::unique_ptr<TraceScene> scene = buildLightTraceScene(lit.inputs, LightOptions{}, log);
    PatchSettings ps;
    PatchSet set = buildPatches(lit.inputs, lit.run.settings, lit.run.layout, lit.run.stores, lit.run.vertexes,
                                scene->geometry(), ps);
    ThreadPool pool(2);
    Transfers tr = computeTransfers(set, lit.run.layout, lit.inputs.bsp, *scene, 256, pool, log);
    for (size_t j = 0; j + 1 < tr.first.size(); ++j) {
        double sum = 0;
        for (uint64_t k = tr.first[j]; k < tr.first[j + 1]; ++k) sum += tr.weight[k];
        EXPECT_LE(sum, 1.0 + 1e-6) << "patch " << j << " sees more than its hemisphere";
    }
    BounceLog blog;
    solveRadiosity(set, tr, 30, 0.0, pool, log, &blog);
    ASSERT_GE(blog.energy.size(), 10u);
    const double rhoMax = 230.0 / 255.0;
    for (size_t k = 1; k < blog.energy.size(); ++k)
        EXPECT_LE(blog.energy[k], blog.energy[k - 1] * rhoMax * 1.03) << "bounce " << k;
}

// A light behind a wall lights one room; the other room gets no bounced
// light (rays do not pass walls, patches gather only what they see).
TEST(Radiosity, NoBouncedLightThroughAWall) {
    TempDir t;
    writeTexture(t, "wall", 200, 200, 200);
    writeShaders(t.path(), "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;
    m.mins = {-512, -256, 0};
    m.maxs = {512, 256, 256};
    // A wall across the middle from floor to ceiling: two sealed rooms.
    m.solids.push_back({{-8, -272, -16}, {8, 272, 272}});
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"-256 0 128\"\n\"light\" \"400\"\n}\n";
    LitMap lit = lightMap(m.write(t.path(), "walled"), "-radiosity");
    double litSide = 0, darkSide = 0;
    size_t darkLuxels = 0;
    for (size_t r = 0; r < lit.run.layout.raws.size(); ++r) {
        const RawLightmap& raw = lit.run.layout.raws[r];
        const LuxelStore& st = lit.run.stores[r];
        for (size_t i = 0; i < st.size(); ++i) {
            if (raw.samples[i].cluster < 0 || st.indirect.empty()) continue;
            float x = raw.samples[i].origin.x;
            if (x < -16) litSide += st.indirect[i].x;
            if (x > 16) {
                darkSide += st.indirect[i].x + st.direct[i].x;
                ++darkLuxels;
            }
        }
    }
    EXPECT_GT(litSide, 1000.0);
    EXPECT_GT(darkLuxels, 500u);
    EXPECT_EQ(darkSide, 0.0);
}

// The Cornell box sample: the floor next to the red wall takes a red tint
// from bounced light, and is neutral without it.
TEST(Radiosity, CornellBoxFloorNextToTheRedWallIsRedTinted) {
    TempDir t;
    std::filesystem::path maps = makeSampleGame(t.path());
    RunResult r = runCommand({q3map2Binary().string(), "-bsp", (maps / "cornell_box.map").string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::filesystem::path bsp = maps / "cornell_box.bsp";
    LitMap plain = lightMap(bsp, "", 2, t.path());
    LitMap bounced = lightMap(bsp, "-radiosity", 2, t.path());
    // The red wall is at -y (y = -128), the green one at +y: floor points 16
    // units from each. The direct light alone has the same colour at both.
    auto redOverGreen = [&](const LitMap& lit, float y) {
        auto p = probeLuxel(lit.run, lit.run.bsp, {40, y, 0}, {0, 0, 1});
        EXPECT_TRUE(p.has_value());
        return p ? p->value.x / std::max(1e-3f, p->value.y) : 0.0f;
    };
    float redSide = redOverGreen(plain, -112), greenSide = redOverGreen(plain, 112);
    float redSideB = redOverGreen(bounced, -112), greenSideB = redOverGreen(bounced, 112);
    std::printf("cornell floor, red / green: by the red wall %.3f without, %.3f with radiosity; by the green wall "
                "%.3f without, %.3f with\n",
                redSide, redSideB, greenSide, greenSideB);
    EXPECT_NEAR(redSide, greenSide, 0.01f * redSide) << "without bounced light both sides have the light's colour";
    EXPECT_GT(redSideB, redSide * 1.05f);
    EXPECT_LT(greenSideB, greenSide / 1.05f);
}

// q3map2's -bouncescale multiplies its 0.25: a build line tuned under q3map2
// (-bounce 8 -fastbounce -bouncescale 1) bounces as much here as there.
TEST(Radiosity, BounceScaleMultipliesTheModesReflectivityScale) {
    auto scale = [](const std::string& line) {
        std::vector<std::string> args;
        for (size_t i = 0, j; i < line.size(); i = j + 1) {
            j = line.find(' ', i);
            if (j == std::string::npos) j = line.size();
            if (j > i) args.push_back(line.substr(i, j - i));
        }
        q3::CaptureLog log;
        q3::LightParseResult r = q3::parseLightOptions(args, log);
        EXPECT_TRUE(r.errors.empty()) << line;
        if (auto b = q3::BounceSettings::from(r.options)) return b->patches.reflectivityScale;
        auto q = q3::Q3map2BounceSettings::from(r.options);
        return q ? q->lights.scale : -1.0f;
    };
    EXPECT_FLOAT_EQ(scale("-bounce 8"), 0.25f);
    EXPECT_FLOAT_EQ(scale("-bounce 8 -fastbounce -bouncescale 1"), 0.25f);
    EXPECT_FLOAT_EQ(scale("-bounce 8 -bouncescale 3"), 0.75f);
    EXPECT_FLOAT_EQ(scale("-bounce 8 -bouncescale 2 -bouncescale 2"), 1.0f);
    EXPECT_FLOAT_EQ(scale("-radiosity"), 1.0f);
    EXPECT_FLOAT_EQ(scale("-radiosity -bouncescale 0.25"), 0.25f);
}

// Surfaces of different shaders share a lightmap when they touch on one
// plane (as q3map2 merges them); each luxel's patch then reflects as its own
// surface's shader does: half the floor with q3map_bounceScale 0 reflects
// nothing, the other half a mid grey.
TEST(Radiosity, EachLuxelOfASharedLightmapReflectsAsItsOwnShader) {
    TempDir t;
    writeShaders(t.path(), "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n"
                           "textures/test/black\n{\n\tq3map_bounceScale 0\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
    m.polygons.push_back({{{-200, -64, 40}, {0, -64, 40}, {0, 64, 40}, {-200, 64, 40}}, {0, 0, 1}, "textures/test/black"});
    m.polygons.push_back({{{0, -64, 40}, {200, -64, 40}, {200, 64, 40}, {0, 64, 40}}, {0, 0, 1}, "textures/test/wall"});
    LitMap lit = lightMap(m.write(t.path(), "halves"), "-fast");
    const Bsp& b = lit.run.bsp;
    std::vector<int> raws;
    for (size_t si = 0; si < b.surfaces.size(); ++si)
        if (std::fabs(b.drawVerts[size_t(b.surfaces[si].firstVert)].xyz.z - 40.0f) < 0.01f)
            raws.push_back(lit.run.layout.surfaceRaw[si]);
    ASSERT_EQ(raws.size(), 2u);
    ASSERT_EQ(raws[0], raws[1]) << "one lightmap for both halves";
    CaptureLog log;
    std::unique_ptr<TraceScene> scene = buildLightTraceScene(lit.inputs, LightOptions{}, log);
    PatchSettings ps;
    ps.patchSize = 2;
    PatchSet set = buildPatches(lit.inputs, lit.run.settings, lit.run.layout, lit.run.stores, lit.run.vertexes,
                                scene->geometry(), ps);
    size_t black = 0, grey = 0;
    for (const Patch& p : set.patches) {
        if (p.normal.z < 0.9f || std::fabs(p.origin.z - 40) > 1 || std::fabs(p.origin.y) > 48) continue;
        if (p.origin.x < -40) {
            ++black;
            EXPECT_EQ(p.reflectivity.x, 0.0f) << "at x " << p.origin.x;
        } else if (p.origin.x > 40) {
            ++grey;
            EXPECT_NEAR(p.reflectivity.x, 0.5f, 1e-4f) << "at x " << p.origin.x;
        }
    }
    EXPECT_GT(black, 4u);
    EXPECT_GT(grey, 4u);
}
