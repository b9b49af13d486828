// q3map2 -info on real OpenArena maps reports every shader and where its
// script and image were found; the counts are pinned.
#include <gtest/gtest.h>

#include <regex>

#include "support/test_support.h"

namespace {

struct Expected {
    const char* map;
    int used, withScript, implicit, neither, imagesMissing;
};

}  // namespace

TEST(InfoCorpus, ReportsShaderResolutionForOpenArenaMaps) {
    SKIP_WITHOUT_CORPUS();
    q3test::TempDir t;
    const Expected cases[] = {
        // "neither" are brush-only names (noshader, textures/NULL) that no
        // surface draws, so no image is missing.
        {"oa_dm1", 44, 23, 19, 2, 0},
        {"oa_ctf2", 29, 19, 9, 1, 0},
        {"aggressor", 31, 30, 0, 1, 0},
    };
    for (const Expected& c : cases) {
        std::filesystem::path bsp = q3test::extractCorpusMap(c.map, t.path());
        auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-game", "quake3", "-fs_basepath",
                                     q3test::openArenaBasePath().string(), "-fs_game", "baseoa", "-info",
                                     bsp.string()});
        ASSERT_EQ(r.exitCode, 0) << r.output;
        std::smatch m;
        std::regex re("shaders: (\\d+) used; (\\d+) with a script, (\\d+) implicit \\(texture only\\), (\\d+) with neither");
        ASSERT_TRUE(std::regex_search(r.output, m, re)) << r.output;
        std::regex img("images: (\\d+) found, (\\d+) missing");
        std::smatch mi;
        ASSERT_TRUE(std::regex_search(r.output, mi, img));
        std::printf("%s: used %s, script %s, implicit %s, neither %s, images missing %s\n", c.map, m[1].str().c_str(),
                    m[2].str().c_str(), m[3].str().c_str(), m[4].str().c_str(), mi[2].str().c_str());
        EXPECT_EQ(std::stoi(m[1]), c.used) << c.map;
        EXPECT_EQ(std::stoi(m[2]), c.withScript) << c.map;
        EXPECT_EQ(std::stoi(m[3]), c.implicit) << c.map;
        EXPECT_EQ(std::stoi(m[4]), c.neither) << c.map;
        EXPECT_EQ(std::stoi(mi[2]), c.imagesMissing) << c.map;
        // Every shader is listed with where its script came from.
        EXPECT_NE(r.output.find("pak"), std::string::npos);
        EXPECT_NE(r.output.find("lightmaps:"), std::string::npos);
        EXPECT_NE(r.output.find("light grid:"), std::string::npos);
    }
}
