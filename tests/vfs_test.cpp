// The VFS follows the engine's precedence rules.
#include <gtest/gtest.h>

#include "common/log.h"
#include "support/test_support.h"
#include "vfs/vfs.h"
#include "command_line.h"

using namespace q3;
using q3test::TempDir;

namespace {

std::string readText(const Vfs& vfs, const std::string& p) {
    auto b = vfs.read(p);
    return b ? std::string(b->begin(), b->end()) : std::string("<missing>");
}

}  // namespace

TEST(Vfs, LaterPk3NamesBeatEarlierOnes) {
    TempDir t;
    q3test::writePk3(t / "base/baseq3/pak0.pk3", {{"scripts/a.shader", "from pak0"}, {"only0.txt", "0"}});
    q3test::writePk3(t / "base/baseq3/pak1.pk3", {{"scripts/a.shader", "from pak1"}});
    q3test::writePk3(t / "base/baseq3/zzz.pk3", {{"scripts/a.shader", "from zzz"}});
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "base"}, {"baseq3"}, {}}, log);
    EXPECT_EQ(readText(vfs, "scripts/a.shader"), "from zzz");
    EXPECT_EQ(readText(vfs, "only0.txt"), "0");
    EXPECT_NE(vfs.origin("scripts/a.shader").find("zzz.pk3:scripts/a.shader"), std::string::npos);
    EXPECT_EQ(vfs.sources().size(), 4u);  // three archives and the directory
}

TEST(Vfs, LooseFilesBeatArchivesOfTheirDirectory) {
    TempDir t;
    q3test::writePk3(t / "base/baseq3/pak0.pk3", {{"textures/x/wall.tga", "packed"}});
    q3test::writeFile(t / "base/baseq3/textures/x/wall.tga", std::string("loose"));
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "base"}, {"baseq3"}, {}}, log);
    EXPECT_EQ(readText(vfs, "textures/x/wall.tga"), "loose");
}

TEST(Vfs, FsGameBeatsBaseGameAndPathsAreCaseInsensitive) {
    TempDir t;
    q3test::writePk3(t / "base/baseq3/pak0.pk3", {{"Scripts/Common.shader", "base"}, {"maps/m.bsp", "m"}});
    q3test::writePk3(t / "base/mymod/mod.pk3", {{"scripts/common.shader", "mod"}});
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "base"}, {"baseq3", "mymod"}, {}}, log);
    EXPECT_EQ(readText(vfs, "SCRIPTS\\common.SHADER"), "mod");
    EXPECT_TRUE(vfs.exists("MAPS/M.BSP"));
    EXPECT_FALSE(vfs.exists("maps/none.bsp"));
    EXPECT_FALSE(vfs.read("maps/none.bsp").has_value());
}

TEST(Vfs, LaterBasePathsBeatEarlierOnes) {
    TempDir t;
    q3test::writeFile(t / "install/baseq3/scripts/s.shader", std::string("install"));
    q3test::writeFile(t / "home/baseq3/scripts/s.shader", std::string("home"));
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "install", t / "home"}, {"baseq3"}, {}}, log);
    EXPECT_EQ(readText(vfs, "scripts/s.shader"), "home");
}

TEST(Vfs, ListsEachFileOnceSorted) {
    TempDir t;
    q3test::writePk3(t / "b/baseq3/a.pk3", {{"scripts/b.shader", "1"}, {"scripts/a.shader", "1"},
                                              {"scripts/sub/c.shader", "1"}, {"scripts/readme.txt", "1"}});
    q3test::writeFile(t / "b/baseq3/scripts/a.shader", std::string("2"));
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "b"}, {"baseq3"}, {}}, log);
    std::vector<std::string> want = {"scripts/a.shader", "scripts/b.shader"};
    EXPECT_EQ(vfs.list("scripts", ".shader"), want);
    EXPECT_EQ(vfs.list("scripts/", ".shader", true).size(), 3u);
}

TEST(Vfs, BrokenArchiveIsSkippedWithAWarning) {
    TempDir t;
    q3test::writeFile(t / "b/baseq3/broken.pk3", std::string("this is not a zip file"));
    q3test::writeFile(t / "b/baseq3/x.txt", std::string("x"));
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "b"}, {"baseq3"}, {}}, log);
    EXPECT_TRUE(log.contains("broken.pk3: not a readable zip archive"));
    EXPECT_EQ(readText(vfs, "x.txt"), "x");
}

TEST(VfsConfig, GuessesBasePathFromTheMapAndFallsBackToBaseoa) {
    TempDir t;
    q3test::writeFile(t / "oa/baseoa/maps/m.bsp", std::string("x"));
    CaptureLog log;
    GameSettings gs;  // -game quake3 by default, but only baseoa exists
    VfsConfig c = makeVfsConfig(gs, t / "oa/baseoa/maps/m.bsp", log);
    ASSERT_EQ(c.basePaths.size(), 1u);
    EXPECT_EQ(c.basePaths[0], (t / "oa").lexically_normal());
    ASSERT_GE(c.gameDirs.size(), 1u);
    EXPECT_EQ(c.gameDirs[0], "baseoa");
}

TEST(VfsConfig, ExplicitGameSettings) {
    CaptureLog log;
    GameSettings gs;
    gs.game = "quake3";
    gs.basePaths = {"/x"};
    gs.fsGames = {"baseoa", "mod2"};
    VfsConfig c = makeVfsConfig(gs, "/elsewhere/m.bsp", log);
    std::vector<std::string> want = {"baseq3", "baseoa", "mod2"};
    EXPECT_EQ(c.gameDirs, want);
    gs.baseGame = "missionpack";
    EXPECT_EQ(makeVfsConfig(gs, "/elsewhere/m.bsp", log).gameDirs.front(), "missionpack");
    gs.baseGame.clear();
    gs.gameDir = "data";  // -game xonotic
    EXPECT_EQ(makeVfsConfig(gs, "/elsewhere/m.bsp", log).gameDirs.front(), "data");
}

TEST(VfsCorpus, MountsOpenArena) {
    SKIP_WITHOUT_CORPUS();
    CaptureLog log;
    Vfs vfs = Vfs::mount({{q3test::openArenaBasePath()}, {"baseoa"}, {}}, log);
    EXPECT_GE(vfs.sources().size(), 9u);
    EXPECT_GE(vfs.list("scripts", ".shader").size(), 90u);
    // oa_ctf2 is in pak1-maps.pk3 and again in pak6-patch088.pk3: the later wins.
    EXPECT_NE(vfs.origin("maps/oa_ctf2.bsp").find("pak6-patch088.pk3"), std::string::npos);
    auto bsp = vfs.read("maps/oa_ctf2.bsp");
    ASSERT_TRUE(bsp.has_value());
    EXPECT_EQ(bsp->size(), 1435000u);
}

TEST(Vfs, ForbiddenPatternsLeaveArchivesAndDirectoriesOut) {
    TempDir t;
    q3test::writePk3(t / "b/baseq3/pak0.pk3", {{"a.txt", "pak0"}});
    q3test::writePk3(t / "b/baseq3/zpatch.pk3", {{"a.txt", "zpatch"}, {"b.txt", "b"}});
    q3test::writeFile(t / "b/mod/c.txt", std::string("c"));
    CaptureLog log;
    VfsConfig c{{t / "b"}, {"baseq3", "mod"}, {}, {"zpatch.PK3", "mo?"}};
    Vfs vfs = Vfs::mount(c, log);
    EXPECT_EQ(readText(vfs, "a.txt"), "pak0");
    EXPECT_FALSE(vfs.exists("b.txt"));
    EXPECT_FALSE(vfs.exists("c.txt"));
    CommandLine cl = parseCommandLine({"-fs_forbiddenpath", "pak?.pk3", "-info", "m.bsp"});
    ASSERT_EQ(cl.common.game.forbidden.size(), 1u);
    EXPECT_EQ(cl.common.game.forbidden[0], "pak?.pk3");
}

TEST(VfsConfig, MissingBasePathAndGameDirectoriesAreWarnedAbout) {
    // A mistyped -fs_basepath would otherwise light the map with no shaders
    // (surface lights lost) and only per-shader warnings.
    TempDir t;
    q3test::writeFile(t / "base/baseq3/scripts/a.shader", std::string("textures/a/b\n{\n}\n"));
    CaptureLog log;
    GameSettings gs;
    gs.basePaths = {t / "nonexistent"};
    VfsConfig c = makeVfsConfig(gs, "/elsewhere/m.bsp", log);
    EXPECT_TRUE(log.contains("nonexistent: no such directory"));
    Vfs::mount(c, log);
    EXPECT_TRUE(log.contains("game directory baseq3 is under none of the base paths"));
    CaptureLog good;
    gs.basePaths = {t / "base"};
    Vfs vfs = Vfs::mount(makeVfsConfig(gs, "/elsewhere/m.bsp", good), good);
    EXPECT_EQ(good.count(LogLevel::Warning), 0u);
    EXPECT_TRUE(vfs.exists("scripts/a.shader"));
}
