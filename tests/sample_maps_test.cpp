// The sample maps of maps/: each is compiled by this project's BSP stage
// (the real q3map2 binary), checked for a sound BSP, lit with the default
// and a high-quality option set, and its named luxels (maps/<name>.points)
// compared with analytic values or reviewed baselines. The lit BSPs are
// then loaded by ioquake3's dedicated server.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "bsp/bsp_file.h"
#include "bsp/srf_file.h"
#include <glm/geometric.hpp>
#include "common/strings.h"
#include "support/light_probe.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::string> kOptionSets = {
    {"default", ""},
    {"hq", "-super 2 -samples 2 -patchshadows"},
};

class SampleMaps : public ::testing::TestWithParam<std::string> {
protected:
    static void SetUpTestSuite() {
        dir_ = new q3test::TempDir();
        mapsDir_ = new fs::path(q3test::makeSampleGame(dir_->path()));
    }
    static void TearDownTestSuite() {
        delete mapsDir_;
        delete dir_;
    }
    // Compiles the map once per test; returns the BSP path.
    fs::path compile(const std::string& name) {
        fs::path map = *mapsDir_ / (name + ".map");
        std::vector<std::string> cmd = {Q3MAP2_BINARY};
        for (const std::string& a : gameArgs(name)) cmd.push_back(a);
        cmd.insert(cmd.end(), {"-bsp", map.string()});
        auto r = q3test::runCommand(cmd);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(q3::toLower(withoutGameWarnings(r.output)).find("warning"), std::string::npos) << r.output;
        return *mapsDir_ / (name + ".bsp");
    }
    // A map that uses OpenArena's files: its common options (skipped, by
    // the caller, when the packages are missing).
    static std::vector<std::string> gameArgs(const std::string& name) { return q3test::sampleMapGameArgs(name, gameRoot()); }
    // OpenArena's own scripts have a faulty line or two the stage warns about.
    static std::string withoutGameWarnings(const std::string& out) {
        std::string kept, line;
        std::istringstream in(out);
        while (std::getline(in, line))
            if (line.find(".pk3:scripts/") == std::string::npos) kept += line + "\n";
        return kept;
    }
    bool skipWithoutGame(const std::string& name) {
        return !gameArgs(name).empty() && q3test::openArenaBasePath().empty();
    }
    static fs::path gameRoot() { return dir_->path(); }
    static q3test::TempDir* dir_;
    static fs::path* mapsDir_;
};
q3test::TempDir* SampleMaps::dir_ = nullptr;
fs::path* SampleMaps::mapsDir_ = nullptr;

float mean(const glm::vec3& v) { return (v.x + v.y + v.z) / 3.0f; }

}  // namespace

TEST_P(SampleMaps, CompilesToASoundBsp) {
    const std::string name = GetParam();
    if (skipWithoutGame(name)) GTEST_SKIP() << name << " needs the OpenArena packages";
    fs::path bspPath = compile(name);
    Bsp bsp = readBspFile(bspPath);
    BspCheck check = checkBsp(bsp, bspPath.string());
    EXPECT_TRUE(check.errors.empty()) << check.errors.front();
    ASSERT_FALSE(bsp.nodes.empty());
    ASSERT_FALSE(bsp.models.empty());
    EXPECT_GT(bsp.surfaces.size(), 0u);
    // Every world surface is in at least one leaf with a cluster, and every
    // world brush in at least one leaf; the first six sides of each brush
    // are its axial bounds (-x +x -y +y -z +z), as collision code assumes.
    std::vector<int> surfaceLeafs(bsp.surfaces.size(), 0), brushLeafs(bsp.brushes.size(), 0);
    for (const BspLeaf& l : bsp.leafs) {
        for (int i = 0; i < l.numLeafSurfaces; ++i)
            if (l.cluster >= 0) ++surfaceLeafs[size_t(bsp.leafSurfaces[size_t(l.firstLeafSurface + i)])];
        for (int i = 0; i < l.numLeafBrushes; ++i) ++brushLeafs[size_t(bsp.leafBrushes[size_t(l.firstLeafBrush + i)])];
    }
    for (int i = 0; i < bsp.models[0].numSurfaces; ++i) EXPECT_GT(surfaceLeafs[size_t(i)], 0) << "surface " << i;
    for (int i = 0; i < bsp.models[0].numBrushes; ++i) {
        EXPECT_GT(brushLeafs[size_t(i)], 0) << "brush " << i;
        const BspBrush& b = bsp.brushes[size_t(i)];
        ASSERT_GE(b.numSides, 6);
        for (int k = 0; k < 6; ++k) {
            const BspPlane& p = bsp.planes[size_t(bsp.brushSides[size_t(b.firstSide + k)].planeNum)];
            float want[3] = {0, 0, 0};
            want[k / 2] = k % 2 ? 1.0f : -1.0f;
            EXPECT_EQ(p.normal.x, want[0]);
            EXPECT_EQ(p.normal.y, want[1]);
            EXPECT_EQ(p.normal.z, want[2]);
        }
    }
    // Light entities stay in the .map (q3map2's rule without _keepLights).
    EXPECT_EQ(bsp.entityText().find("\"classname\" \"light\""), std::string::npos);

    // Unlit, as q3map2's BSP stage leaves a map: every surface -3, no lightmaps.
    EXPECT_TRUE(bsp.lightmaps.empty());
    for (size_t i = 0; i < bsp.surfaces.size(); ++i) EXPECT_EQ(bsp.surfaces[i].lightmapNum, kLightmapByVertex) << i;

    // The .srf carries what q3map2's light stage reads for each surface: its
    // shader; for lightmapped ones a sample size and the signed major axis of
    // the plane (or, for curved patches, an axis or none); for vertex-lit ones
    // neither.
    q3::CaptureLog log;
    auto srf = readSrfFile(*mapsDir_ / (name + ".srf"), log);
    ASSERT_TRUE(srf.has_value());
    EXPECT_EQ(log.count(q3::LogLevel::Warning), 0u);
    ASSERT_EQ(srf->surfaces.size(), bsp.surfaces.size());
    EXPECT_EQ(srf->defaults.sampleSize, 16);
    size_t lightmapped = 0;
    for (size_t i = 0; i < bsp.surfaces.size(); ++i) {
        const BspSurface& s = bsp.surfaces[i];
        const SurfaceExtra& e = srf->surfaces[i];
        EXPECT_EQ(e.shader, std::string(bsp.shaders[size_t(s.shaderNum)].name)) << i;
        const bool vertexLit = s.surfaceType == SurfaceTriangles ||
                               (bsp.shaders[size_t(s.shaderNum)].surfaceFlags & (flags::SurfNoLightmap | flags::SurfPointLight));
        glm::vec3 axis(e.lightmapAxis.x, e.lightmapAxis.y, e.lightmapAxis.z);
        if (vertexLit) {
            EXPECT_EQ(e.sampleSize, 0) << i;
            EXPECT_EQ(glm::length(axis), 0.0f) << i;
            continue;
        }
        ++lightmapped;
        EXPECT_GT(e.sampleSize, 0) << i;
        glm::vec3 n(s.lightmapVecs[2].x, s.lightmapVecs[2].y, s.lightmapVecs[2].z);
        if (s.surfaceType == SurfacePatch && glm::length(n) == 0) {
            EXPECT_TRUE(glm::length(axis) == 0 || std::fabs(glm::length(axis) - 1) < 1e-6f) << i;
            continue;
        }
        // A signed unit axis, the one nearest the plane normal.
        ASSERT_NEAR(glm::length(axis), 1.0f, 1e-6f) << i;
        int a = std::fabs(axis.x) == 1 ? 0 : std::fabs(axis.y) == 1 ? 1 : 2;
        ASSERT_EQ(std::fabs(axis[a]), 1.0f) << i;
        if (glm::length(n) > 0) {
            EXPECT_GT(axis[a] * n[a], 0) << i;
            for (int k = 0; k < 3; ++k) EXPECT_GE(std::fabs(n[a]) + 1e-4f, std::fabs(n[k])) << i;
        }
    }
    EXPECT_GT(lightmapped, 0u);
}

TEST_P(SampleMaps, NamedLuxelsMatchAnalyticValuesAndBaselines) {
    const std::string name = GetParam();
    if (skipWithoutGame(name)) GTEST_SKIP() << name << " needs the OpenArena packages";
    fs::path bspPath = compile(name);
    auto checks = q3test::readPointChecks(q3test::sampleMapsDir() / (name + ".points"));
    ASSERT_FALSE(checks.empty());
    for (const auto& [set, options] : kOptionSets) {
        q3test::LitMap lit = q3test::lightMap(bspPath, options, 2, gameRoot(), gameArgs(name));
        for (const q3test::PointCheck& c : checks) {
            if (c.set != "all" && c.set != set) continue;
            auto p = q3test::probeLuxel(lit.run, lit.run.bsp, c.point, c.normal);
            ASSERT_TRUE(p) << name << ".points:" << c.line << " " << c.name << ": no luxel there";
            float got = mean(p->value);
            float want = q3test::expectedValue(c, p->origin, p->normal);
            std::printf("%-20s %-22s %-8s value %10.3f  expected %10.3f  (%s) at %.1f %.1f %.1f\n", name.c_str(),
                        c.name.c_str(), set.c_str(), got, want, c.kind.c_str(), p->origin.x, p->origin.y,
                        p->origin.z);
            std::string where = name + ".points:" + std::to_string(c.line) + " " + c.name + " [" + set + "]";
            if (c.kind == "zero") EXPECT_LE(std::fabs(got), c.tolerance) << where;
            else if (c.kind == "above") EXPECT_GE(got, want) << where;
            else EXPECT_NEAR(got, want, c.tolerance * std::max(1.0f, std::fabs(want))) << where;
        }
    }
}

TEST_P(SampleMaps, LitMapLoadsInTheDedicatedServer) {
    const fs::path& server = q3test::openArenaServer();
    if (!fs::exists(server))
        GTEST_SKIP() << "openarena-server is not installed (scripts/install-deps.sh installs it)";
    const std::string name = GetParam();
    if (skipWithoutGame(name)) GTEST_SKIP() << name << " needs the OpenArena packages";
    fs::path bspPath = compile(name);
    q3test::LitMap lit = q3test::lightMap(bspPath, "-fast", 2, gameRoot(), gameArgs(name));
    q3test::TempDir home;
    fs::create_directories(home.path() / "baseoa" / "maps");
    q3test::writeFile(home.path() / "baseoa" / "maps" / (name + ".bsp"), serializeBsp(lit.run.bsp));
    auto r = q3test::runDedicatedServer(home.path(), name, 50, {"+set", "developer", "1"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Server: " + name), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ShutdownGame"), std::string::npos) << r.output;
    for (const char* bad : {"ERROR", "WARNING", "Couldn't", "LoadMap:", "funny lump size"})
        EXPECT_EQ(r.output.find(bad), std::string::npos) << bad << "\n" << r.output;
}

INSTANTIATE_TEST_SUITE_P(Maps, SampleMaps, ::testing::ValuesIn(q3test::sampleMapNames()),
                         [](const auto& p) { return p.param; });

TEST(SampleTextures, TheGeneratorReproducesTheCommittedImages) {
    q3test::TempDir t;
    auto r = q3test::runCommand({MAKE_SAMPLE_TEXTURES_BINARY, t.path().string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(q3test::sampleMapsDir() / "textures" / "samples")) {
        fs::path made = t.path() / "textures" / "samples" / e.path().filename();
        ASSERT_TRUE(fs::exists(made)) << made;
        EXPECT_EQ(q3test::readFile(made), q3test::readFile(e.path())) << e.path().filename();
        ++n;
    }
    EXPECT_EQ(n, 11u);
}
