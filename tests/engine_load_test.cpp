// A relit OpenArena map still loads in a stock engine: Debian's ioquake3
// dedicated server with the OpenArena game logic starts the map from a
// home path holding the relit BSP, spawns the game and quits cleanly.
#include <gtest/gtest.h>

#include <filesystem>

#include "bsp/bsp_file.h"
#include "support/light_probe.h"
#include "support/test_support.h"

using namespace q3;

TEST(EngineLoadCorpus, DedicatedServerLoadsARelitMap) {
    SKIP_WITHOUT_CORPUS();
    const std::filesystem::path& server = q3test::openArenaServer();
    if (!std::filesystem::exists(server)) GTEST_SKIP() << "openarena-server is not installed";
    q3test::TempDir t;
    auto bsp = q3test::extractCorpusMap("oa_ctf2", t.path());
    q3test::LitMap lit = q3test::lightMap(bsp, "-fast -patchshadows", 2, q3test::openArenaBasePath());
    q3test::writeFile(bsp, serializeBsp(lit.run.bsp));
    auto r = q3test::runDedicatedServer(t.path(), "oa_ctf2", 100);
    std::printf("%s\n", r.output.substr(r.output.size() > 1500 ? r.output.size() - 1500 : 0).c_str());
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.output.find("Server: oa_ctf2"), std::string::npos);
    EXPECT_NE(r.output.find("ShutdownGame"), std::string::npos);  // the game module ran the map
    EXPECT_EQ(r.output.find("ERROR"), std::string::npos);
    EXPECT_EQ(r.output.find("Couldn't load"), std::string::npos);
    EXPECT_EQ(r.output.find("LoadMap"), std::string::npos);  // CM_LoadMap errors name themselves
}

// A relit map's shipped bot file is refused as out of date, and -fixaas
// makes the engine's bot library load it again.
TEST(EngineLoadCorpus, FixAasMakesTheShippedBotFileLoadAfterARelight) {
    SKIP_WITHOUT_CORPUS();
    const std::filesystem::path& server = q3test::openArenaServer();
    if (!std::filesystem::exists(server)) GTEST_SKIP() << "openarena-server is not installed";
    q3test::TempDir t;
    auto bsp = q3test::extractCorpusMap("oa_ctf2", t.path());
    std::filesystem::path aas = bsp.parent_path() / "oa_ctf2.aas";
    q3test::writeFile(aas, q3test::readPk3Entry(q3test::openArenaBasePath() / "baseoa" / "pak6-patch088.pk3",
                                                "maps/oa_ctf2.aas"));
    auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-fs_basepath", q3test::openArenaBasePath().string(),
                                 "-fs_game", "baseoa", "-light", "-fast", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("oa_ctf2.aas was made for the BSP before this relight"), std::string::npos) << r.output;
    auto before = q3test::runDedicatedServer(t.path(), "oa_ctf2", 20, {"+set", "bot_enable", "1"});
    EXPECT_NE(before.output.find("aas file maps/oa_ctf2.aas is out of date"), std::string::npos) << before.output;
    r = q3test::runCommand({q3test::q3map2Binary().string(), "-fixaas", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto after = q3test::runDedicatedServer(t.path(), "oa_ctf2", 20, {"+set", "bot_enable", "1"});
    EXPECT_NE(after.output.find("loaded maps/oa_ctf2.aas"), std::string::npos) << after.output;
    EXPECT_EQ(after.output.find("out of date"), std::string::npos) << after.output;
}
