// Regression on real maps, run as a mapper would: the q3map2 binary relights
// OpenArena maps from the Debian packages with the options recorded in
// their own _q3map2_cmdline (-bounce included), and the result must validate,
// keep every lump the light stage does not own byte for byte, load in
// ioquake3's dedicated server, and keep its lighting statistics within
// tolerance of tests/baselines/corpus_lighting.txt. A change that moves the
// statistics must update that file in the same commit and say why;
// Q3L_UPDATE_BASELINE=1 rewrites it from the current output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "bsp/bsp_file.h"
#include "bsp/entities.h"
#include "support/lightmap_metrics.h"
#include "command_line.h"
#include "common/strings.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

const fs::path kBaseline = fs::path(Q3L_SOURCE_DIR) / "tests" / "baselines" / "corpus_lighting.txt";

// Raw bytes of lump `i` as stored in the file.
std::vector<uint8_t> lumpBytes(const std::vector<uint8_t>& file, int i) {
    auto rd = [&](size_t at) {
        int32_t v;
        std::memcpy(&v, &file[at], 4);
        return v;
    };
    int32_t off = rd(8 + 8 * size_t(i)), len = rd(12 + 8 * size_t(i));
    return {file.begin() + off, file.begin() + off + len};
}

std::vector<uint8_t> readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::map<std::string, double> statsMap(const LightingStats& s) {
    return {{"pages", double(s.pages)},       {"meanR", s.meanR},
            {"meanG", s.meanG},               {"meanB", s.meanB},
            {"saturated", s.saturated},       {"black", s.black},
            {"vertexLuminance", s.vertexLuminance}, {"gridAmbient", s.gridAmbient},
            {"gridDirected", s.gridDirected}};
}

// "map key value" lines.
std::map<std::string, std::map<std::string, double>> readBaseline() {
    std::map<std::string, std::map<std::string, double>> out;
    std::ifstream in(kBaseline);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        std::string map, key;
        double v;
        if (ss >> map >> key >> v) out[map][key] = v;
    }
    return out;
}

struct Case {
    const char* map;
    const char* fallbackOptions;  // when the map records no -light options
};

}  // namespace

TEST(CorpusRegression, RelitMapsValidateLoadAndKeepTheirLightingStatistics) {
    SKIP_WITHOUT_CORPUS();
    const Case cases[] = {{"oa_dm1", ""}, {"oa_ctf2", ""}, {"aggressor", ""}};
    auto baseline = readBaseline();
    bool update = std::getenv("Q3L_UPDATE_BASELINE") != nullptr;
    std::string newBaseline =
        "# Lighting statistics of OpenArena maps relit by tests/corpus_regression_test.cpp\n"
        "# (lightingStats in tests/support/lightmap_metrics.h). map key value.\n";
    const fs::path& server = q3test::openArenaServer();
    for (const Case& c : cases) {
        SCOPED_TRACE(c.map);
        q3test::TempDir t;
        fs::path bsp = q3test::extractCorpusMap(c.map, t.path());
        std::vector<uint8_t> before = readAll(bsp);
        Bsp original = parseBsp(before, bsp.string());
        CaptureLog log;
        std::vector<Entity> ents = parseEntities(original.entityText(), c.map, log);
        std::vector<std::string> opts =
            recordedStageOptions(ents.front().value("_q3map2_cmdline"), "-light");
        if (opts.empty()) opts = splitWhitespace(c.fallbackOptions);
        std::vector<std::string> argv = {Q3MAP2_BINARY, "-game", "oa", "-fs_basepath",
                                         q3test::openArenaBasePath().string(), "-threads", "2", "-light"};
        argv.insert(argv.end(), opts.begin(), opts.end());
        argv.push_back(bsp.string());
        auto r = q3test::runCommand(argv);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        std::string joined;
        for (const std::string& o : opts) joined += o + " ";
        std::printf("%s: -light %s\n", c.map, joined.c_str());

        std::vector<uint8_t> after = readAll(bsp);
        Bsp relit = parseBsp(after, bsp.string() + " (relit)");  // validates
        EXPECT_TRUE(checkBsp(relit, c.map).errors.empty());
        // Lumps the light stage does not own, byte for byte.
        for (int lump : {LumpShaders, LumpPlanes, LumpNodes, LumpLeafs, LumpLeafSurfaces, LumpLeafBrushes, LumpModels,
                         LumpBrushes, LumpBrushSides, LumpDrawIndexes, LumpFogs, LumpVisibility})
            EXPECT_EQ(lumpBytes(before, lump), lumpBytes(after, lump)) << lumpName(lump);
        // Entities change only where q3map2's light stage changes them
        // (gridsize, and the compile record: "; -light <options>" appended).
        std::vector<Entity> relitEnts = parseEntities(relit.entityText(), c.map, log);
        ASSERT_EQ(relitEnts.size(), ents.size());
        for (size_t i = 0; i < ents.size(); ++i)
            for (const auto& kv : ents[i].pairs)
                if (!iequals(kv.first, "gridsize") && !iequals(kv.first, "_q3map2_cmdline") &&
                    !iequals(kv.first, "_q3map2_version")) {
                    EXPECT_EQ(relitEnts[i].value(kv.first), kv.second) << kv.first;
                }
        const std::string recorded = ents[0].value("_q3map2_cmdline"), record = relitEnts[0].value("_q3map2_cmdline");
        EXPECT_EQ(record.rfind(recorded.empty() ? "-light" : recorded + "; -light", 0), 0u) << record;
        // Drawverts keep position, texture st and normal; surfaces all but
        // their lightmap fields.
        ASSERT_EQ(original.drawVerts.size(), relit.drawVerts.size());
        for (size_t i = 0; i < original.drawVerts.size(); ++i) {
            const BspDrawVert &a = original.drawVerts[i], &b = relit.drawVerts[i];
            ASSERT_EQ(0, std::memcmp(&a.xyz, &b.xyz, sizeof(a.xyz) + sizeof(a.st))) << i;
            ASSERT_EQ(0, std::memcmp(&a.normal, &b.normal, sizeof(a.normal))) << i;
        }
        ASSERT_EQ(original.surfaces.size(), relit.surfaces.size());
        for (size_t i = 0; i < original.surfaces.size(); ++i) {
            BspSurface a = original.surfaces[i], b = relit.surfaces[i];
            a.lightmapNum = b.lightmapNum = 0;
            ASSERT_EQ(0, std::memcmp(&a, &b, sizeof(a))) << "surface " << i;
        }

        // Statistics against the stored baseline.
        LightingStats st = lightingStats(relit);
        auto now = statsMap(st);
        for (const auto& [key, value] : now) newBaseline += format("%s %s %.6f\n", c.map, key.c_str(), value);
        if (!update) {
            ASSERT_TRUE(baseline.count(c.map)) << "no baseline for " << c.map << " in " << kBaseline;
            for (const auto& [key, value] : now) {
                ASSERT_TRUE(baseline[c.map].count(key)) << key;
                double want = baseline[c.map][key];
                // The run is deterministic: any change is a change in the
                // light stage, to be looked at and re-baselined. The
                // tolerance absorbs the baseline's printed digits and the few luxels
                // that Embree's SSE and AVX code paths may trace differently.
                double tol = 0.002 + 0.002 * std::fabs(want);
                EXPECT_NEAR(value, want, tol) << c.map << " " << key;
            }
        }

        // The relit map runs in the stock engine's dedicated server
        // (scripts/install-deps.sh installs it; without it the test fails).
        ASSERT_TRUE(fs::exists(server)) << server << " is not installed";
        auto s = q3test::runDedicatedServer(t.path(), c.map, 50);
        EXPECT_EQ(s.exitCode, 0) << s.output;
        EXPECT_NE(s.output.find(std::string("Server: ") + c.map), std::string::npos) << s.output;
        EXPECT_NE(s.output.find("ShutdownGame"), std::string::npos) << s.output;
        EXPECT_EQ(s.output.find("ERROR"), std::string::npos) << s.output;
    }
    if (update) {
        std::ofstream(kBaseline) << newBaseline;
        std::printf("wrote %s\n", kBaseline.string().c_str());
    }
}
