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
