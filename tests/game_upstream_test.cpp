// Every game's format and light defaults against upstream q3map2's own
// output: sample maps compiled by upstream's BSP stage for each game
// (tests/data/upstream-games), lit here with that game's profile, and their
// named luxels compared with the values upstream's light stage stored.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <fstream>
#include <sstream>

#include "bsp/bsp_file.h"
#include "support/bsp_luxel_probe.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

fs::path dataDir() { return fs::path(Q3L_SOURCE_DIR) / "tests" / "data" / "upstream-games"; }

std::string folderOf(const std::string& game) {
    if (game == "quake3" || game == "quakelive") return "baseq3";
    if (game == "xonotic") return "data";
    if (game == "et") return "etmain";
    return "base";
}

std::map<std::string, float> upstreamValues(const fs::path& file) {
    std::map<std::string, float> out;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        std::string name, value;
        ss >> name >> value;
        if (value != "-") out[name] = std::stof(value);
    }
    return out;
}

struct Case {
    std::string game, map;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const auto& g : fs::directory_iterator(dataDir()))
        if (g.is_directory())
            for (const auto& f : fs::directory_iterator(g.path()))
                if (f.path().extension() == ".bsp") out.push_back({g.path().filename().string(), f.path().stem().string()});
    std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.game + a.map < b.game + b.map; });
    return out;
}

}  // namespace

TEST(GameUpstream, NamedLuxelsMatchUpstreamInEveryGame) {
    const std::vector<Case> all = cases();
    ASSERT_GE(all.size(), 7u * 5u);
    std::set<std::string> games;
    size_t compared = 0;
    for (const Case& c : all) {
        SCOPED_TRACE(c.game + " " + c.map);
        q3test::TempDir dir;
        const fs::path maps = q3test::makeSampleGame(dir.path());
        fs::path base = dir.path() / "baseq3";
        if (folderOf(c.game) != "baseq3") {
            fs::rename(base, dir.path() / folderOf(c.game));
            base = dir.path() / folderOf(c.game);
        }
        if (c.game == "ja") fs::rename(base / "scripts", base / "shaders");
        const fs::path bsp = base / "maps" / (c.map + ".bsp");
        fs::copy_file(dataDir() / c.game / (c.map + ".bsp"), bsp, fs::copy_options::overwrite_existing);
        const std::vector<uint8_t> unlit = q3test::readFile(bsp);
        auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-game", c.game, "-fs_basepath",
                                     dir.path().string(), "-threads", "2", "-light", "-samples", "2", bsp.string()});
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(r.output.find("but -game " + c.game + " writes"), std::string::npos) << "format mismatch: " << r.output;
        const std::vector<uint8_t> lit = q3test::readFile(bsp);
        EXPECT_EQ(std::string(lit.begin(), lit.begin() + 8), std::string(unlit.begin(), unlit.begin() + 8));
        Bsp out = parseBsp(lit, bsp.string(), false);
        // Read and written back unchanged, upstream's file is byte for byte
        // itself; lit, every lump but the light stage's is as it was.
        const Bsp in = parseBsp(unlit, "unlit", false);
        EXPECT_EQ(serializeBsp(in), unlit);
        auto same = [](const auto& a, const auto& b) {
            return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
        };
        EXPECT_TRUE(same(in.planes, out.planes) && same(in.nodes, out.nodes) && same(in.leafs, out.leafs) &&
                    same(in.brushes, out.brushes) && same(in.brushSides, out.brushSides) &&
                    same(in.shaders, out.shaders) && same(in.models, out.models) &&
                    same(in.drawIndexes, out.drawIndexes) && same(in.visibility, out.visibility) &&
                    same(in.raven.brushSideSurfaces, out.raven.brushSideSurfaces) &&
                    same(in.leafSurfaces, out.leafSurfaces) && same(in.fogs, out.fogs));
        ASSERT_EQ(in.drawVerts.size(), out.drawVerts.size());
        for (size_t i = 0; i < in.drawVerts.size(); ++i) {
            EXPECT_EQ(std::memcmp(&in.drawVerts[i].xyz, &out.drawVerts[i].xyz, sizeof(float) * 5), 0) << i;
            EXPECT_EQ(std::memcmp(&in.drawVerts[i].normal, &out.drawVerts[i].normal, sizeof(Vec3f)), 0) << i;
        }
        out.lightmapPageSize = (c.game == "tenebrae" || c.game == "qfusion") ? 512 : 128;
        const auto want = upstreamValues(dataDir() / c.game / (c.map + ".upstream"));
        for (const q3test::PointCheck& p : q3test::readPointChecks(q3test::sampleMapsDir() / (c.map + ".points"))) {
            auto it = want.find(p.name);
            if (it == want.end()) continue;
            auto got = q3test::probeLightmap(out, p.point, p.normal);
            ASSERT_TRUE(got) << p.name;
            EXPECT_NEAR(got->value, it->second, std::max(1.0f, 0.03f * it->second)) << p.name;
            ++compared;
        }
        games.insert(c.game);
    }
    EXPECT_EQ(games.size(), 7u);
    EXPECT_GT(compared, 100u);
}

// -extlmhacksize 256 on upstream-compiled quake3 maps: the custom shaders
// (their names, a hash of their text, and the text) are those upstream wrote
// for the same maps (tests/data/upstream-games/quake3/<map>.extlmhack256.shader,
// comments aside); the pages are external 256-texel TGAs and lump 14 empty,
// lightmapped surfaces are marked -3 and draw a custom shader, and a flare
// surface first in the list draws the pages' nomipmaps shader.
TEST(GameUpstream, ExtLightmapHackShadersAreUpstreamsOwn) {
    auto withoutComments = [](const fs::path& p) {
        std::ifstream in(p);
        std::string line, out;
        while (std::getline(in, line))
            if (line.rfind("//", 0) != 0) out += line + "\n";
        return out;
    };
    for (const char* map : {"point_room", "surface_light_room", "patch_arch"}) {
        SCOPED_TRACE(map);
        q3test::TempDir dir;
        q3test::makeSampleGame(dir.path());
        const fs::path base = dir.path() / "baseq3";
        const fs::path bsp = base / "maps" / (std::string(map) + ".bsp");
        fs::copy_file(dataDir() / "quake3" / (std::string(map) + ".bsp"), bsp, fs::copy_options::overwrite_existing);
        auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-game", "quake3", "-fs_basepath",
                                     dir.path().string(), "-threads", "2", "-light", "-fast", "-extlmhacksize", "256",
                                     bsp.string()});
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const fs::path script = base / "scripts" / ("q3map2_" + std::string(map) + ".shader");
        ASSERT_TRUE(fs::exists(script));
        EXPECT_EQ(withoutComments(script), withoutComments(dataDir() / "quake3" / (std::string(map) + ".extlmhack256.shader")));
        const std::vector<uint8_t> page = q3test::readFile(base / "maps" / map / "lm_0000.tga");
        ASSERT_GE(page.size(), 18u);
        EXPECT_EQ(page[12] | (page[13] << 8), 256);
        EXPECT_EQ(page[14] | (page[15] << 8), 256);
        const Bsp out = parseBsp(q3test::readFile(bsp), bsp.string(), false);
        EXPECT_TRUE(out.lightmaps.empty());
        ASSERT_FALSE(out.surfaces.empty());
        EXPECT_EQ(out.surfaces[0].surfaceType, SurfaceFlare);
        EXPECT_EQ(out.shaders[size_t(out.surfaces[0].shaderNum)].nameString(), "maps/" + std::string(map) + "/nomipmaps0");
        size_t custom = 0;
        for (const BspSurface& s : out.surfaces) {
            EXPECT_LT(s.lightmapNum, 0);
            const std::string name = out.shaders[size_t(s.shaderNum)].nameString();
            custom += name.rfind(std::string(map) + "/", 0) == 0 && name.size() == std::strlen(map) + 33;
        }
        EXPECT_GT(custom, 0u);
    }
}
