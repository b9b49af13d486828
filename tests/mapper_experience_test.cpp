// What a mapper meets running the binary: messages for mistakes, the game's
// files not found, maps whose lights were stripped, the output file kept as
// it was (mode, owner, symbolic links, read-only, a kill in mid-write), and
// bot files brought up to date with -fixaas.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>
#include <unistd.h>

#include "bsp/bsp_file.h"
#include "bsp/entities.h"
#include "common/md4.h"
#include "common/log.h"
#include "common/progress.h"
#include "common/strings.h"
#include "fixaas.h"
#include "support/box_map.h"
#include "support/test_support.h"
#include "support/write_faults.h"

using namespace q3test;
namespace fs = std::filesystem;

namespace {

const char* kShaders = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

std::string hex(const std::array<uint8_t, 16>& d) {
    std::string s;
    char b[3];
    for (uint8_t v : d) {
        std::snprintf(b, sizeof b, "%02x", v);
        s += b;
    }
    return s;
}

RunResult q3map2(std::vector<std::string> args) {
    args.insert(args.begin(), q3map2Binary().string());
    return runCommand(args);
}

// A lit-able room in <dir>/baseq3/maps/room.bsp with its shader script.
fs::path room(const TempDir& t, bool withLight = true) {
    writeShaders(t.path(), kShaders);
    BoxMap m;
    if (withLight) m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    return m.write(t.path(), "room");
}

bool mentions(const RunResult& r, const std::string& s) { return r.output.find(s) != std::string::npos; }

}  // namespace

TEST(Messages, MistakesOnTheCommandLine) {
    TempDir t;
    RunResult r = q3map2({"-info", t.path().string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(mentions(r, "is a folder, not a BSP file")) << r.output;
    r = q3map2({"-light", "-fast", "x.bsp", "y.bsp"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(mentions(r, "\"x.bsp\" is not a light option: -light takes one map")) << r.output;
    r = q3map2({"-help", "foo"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(mentions(r, "-help foo: no such topic")) << r.output;
    r = q3map2({"-game", "q4", "-light", "x.bsp"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(mentions(r, "-game q4: not a game this q3map2 knows")) << r.output;
    r = q3map2({"-fs_basepth", "/x", "-light", "x.bsp"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(mentions(r, "did you mean -fs_basepath?")) << r.output;
    r = q3map2({"-help", "light"});
    EXPECT_EQ(r.exitCode, 0);
}

TEST(Messages, GameFilesNotFoundStopsBeforeLighting) {
    TempDir t;
    BoxMap m;
    fs::path bsp = m.write(t.path(), "room");  // shaders named, no scripts or images anywhere
    std::vector<uint8_t> before = readFile(bsp);
    RunResult r = q3map2({"-fs_basepath", (t / "nowhere").string(), "-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(mentions(r, "the game's files were not found")) << r.output;
    EXPECT_TRUE(mentions(r, (t / "nowhere" / "baseq3").string() + " (no such folder)")) << r.output;
    EXPECT_TRUE(mentions(r, "-force")) << r.output;
    EXPECT_FALSE(mentions(r, "illuminating")) << "it stops before lighting";
    EXPECT_EQ(readFile(bsp), before);
    r = q3map2({"-force", "-fs_basepath", (t / "nowhere").string(), "-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(Messages, StrippedLightsAndAMissingSrfAreNotedOnce) {
    TempDir t;
    fs::path bsp = room(t, false);
    RunResult r = q3map2({"-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(mentions(r, "note: 0 light entities")) << r.output;
    EXPECT_TRUE(mentions(r, "Put the map's source room.map next to the BSP")) << r.output;
    EXPECT_TRUE(mentions(r, "note: no room.srf beside the BSP")) << r.output;
    EXPECT_FALSE(mentions(r, "WARNING")) << r.output;
    // With the .map beside it, its lights are used and nothing is said.
    writeFile(t / "baseq3/maps/room.map",
              "{\n\"classname\" \"worldspawn\"\n}\n{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n}\n");
    r = q3map2({"-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_FALSE(mentions(r, "0 light entities")) << r.output;
}

TEST(Messages, ShaderScriptWarningsNameTheirArchive) {
    TempDir t;
    fs::path bsp = room(t);
    writePk3(t / "baseq3/zz_extra.pk3", {{"scripts/broken.shader", "textures/x/y\n{\n\tq3map_surfacelight abc\n}\n"}});
    RunResult r = q3map2({"-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(mentions(r, "zz_extra.pk3:scripts/broken.shader:3")) << r.output;
}

TEST(OutputFile, ModeOwnerAndSymbolicLinksAreKept) {
    TempDir t;
    fs::path bsp = room(t);
    ::chmod(bsp.c_str(), 0600);
    RunResult r = q3map2({"-light", "-fast", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    struct stat st {};
    ASSERT_EQ(::stat(bsp.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0600u);
    EXPECT_EQ(st.st_uid, ::getuid());

    // A link to a BSP elsewhere: the link stays, its target is relit.
    fs::path target = t / "store" / "real.bsp";
    fs::create_directories(target.parent_path());
    fs::remove(bsp);
    q3::Bsp unlit = BoxMap().build();
    unlit.lightmaps.clear();
    writeFile(target, q3::serializeBsp(unlit));
    fs::create_symlink(target, bsp);
    std::vector<uint8_t> before = readFile(target);
    r = q3map2({"-light", "-fast", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::is_symlink(bsp));
    EXPECT_EQ(fs::read_symlink(bsp), target);
    EXPECT_NE(readFile(target), before);
    EXPECT_FALSE(q3::readBspFile(target).lightmaps.empty());
    EXPECT_TRUE(fs::is_regular_file(target));
}

// Killed while it writes the relit BSP, a run leaves the old BSP as it was:
// the bytes go to a temporary file beside it until the write is whole. The
// disk holds the run in its first write to the maps folder (far longer than
// the test waits), and the test kills it there.
TEST(OutputFile, AKillInMidWriteLeavesTheOldBsp) {
    TempDir t;
    const fs::path bsp = room(t), started = t / "write-started";
    const std::vector<uint8_t> before = readFile(bsp);
    const auto heldDisk = writeFaultEnvironment({bsp.parent_path(), -1, 600000, started});
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        for (const auto& [k, v] : heldDisk) ::setenv(k.c_str(), v.c_str(), 1);
        std::string bin = q3map2Binary().string();
        ::execl(bin.c_str(), bin.c_str(), "-light", "-fast", bsp.c_str(), (char*)nullptr);
        ::_exit(127);
    }
    // Until the first write has happened (or the run ended without one); the
    // deadline only keeps a broken run from hanging the test.
    bool writing = false, ended = false;
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
        if (fs::exists(started)) {
            writing = true;
            break;
        }
        if (::waitpid(pid, &status, WNOHANG) == pid) {
            ended = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!ended) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
    }
    ASSERT_TRUE(writing) << "the run never wrote to " << bsp.parent_path();
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run was not held in its write";
    EXPECT_EQ(readFile(bsp), before) << "the old BSP was damaged by a write in progress";
    // What was written so far is in a file of its own beside the BSP.
    size_t partial = 0;
    for (const auto& e : fs::directory_iterator(bsp.parent_path()))
        if (e.path() != bsp && e.is_regular_file() && e.file_size() > 0) ++partial;
    EXPECT_EQ(partial, 1u);
}

TEST(OutputFile, ReadOnlyFilesAndFoldersAreRefusedBeforeLighting) {
    TempDir t;
    fs::path bsp = room(t);
    std::vector<uint8_t> before = readFile(bsp);
    ::chmod(bsp.c_str(), 0444);
    RunResult r = q3map2({"-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(mentions(r, "is read-only: not replaced")) << r.output;
    EXPECT_FALSE(mentions(r, "illuminating"));
    EXPECT_EQ(readFile(bsp), before);
    r = q3map2({"-force", "-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    struct stat st {};
    ::stat(bsp.c_str(), &st);
    EXPECT_EQ(st.st_mode & 07777, 0444u);

    // A folder that takes no new files (root writes into any folder, so this
    // part holds only for other users).
    if (::geteuid() == 0) return;
    ::chmod(bsp.c_str(), 0644);
    ::chmod(bsp.parent_path().c_str(), 0555);
    r = q3map2({"-light", "-fast", "-hdr", bsp.string()});
    ::chmod(bsp.parent_path().c_str(), 0755);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(mentions(r, "does not take new files")) << r.output;
    EXPECT_FALSE(mentions(r, "illuminating"));
    EXPECT_FALSE(mentions(r, "filesystem error")) << r.output;
}

TEST(FixAas, Md4MatchesTheRfcVectors) {
    auto h = [](const std::string& s) { return hex(q3::md4(reinterpret_cast<const uint8_t*>(s.data()), s.size())); };
    EXPECT_EQ(h(""), "31d6cfe0d16ae931b73c59d7e0c089c0");
    EXPECT_EQ(h("a"), "bde52cb31de33e46245e05fbdbd6fb24");
    EXPECT_EQ(h("abc"), "a448017aaf21d8525fc10ae87aa6729d");
    EXPECT_EQ(h("message digest"), "d9130a8164549fe818874806e1c7014b");
    EXPECT_EQ(h("12345678901234567890123456789012345678901234567890123456789012345678901234567890"),
              "e33b4ddc9c38f2199c3e7b164fcc0536");
}

TEST(FixAas, ARelitMapsBotFileIsNotedAndFixed) {
    TempDir t;
    fs::path bsp = room(t);
    // A bot file made for the BSP as it is now.
    std::vector<uint8_t> aas = {'E', 'A', 'A', 'S', 5, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 4};
    aas = q3::withBspChecksum(aas, readFile(bsp));
    fs::path aasPath = t / "baseq3/maps/room.aas";
    writeFile(aasPath, aas);
    EXPECT_TRUE(q3::aasMatches(readFile(aasPath), readFile(bsp)));
    RunResult r = q3map2({"-light", "-fast", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(mentions(r, "room.aas was made for the BSP before this relight")) << r.output;
    EXPECT_TRUE(mentions(r, "run q3map2 -fixaas")) << r.output;
    EXPECT_FALSE(q3::aasMatches(readFile(aasPath), readFile(bsp)));
    r = q3map2({"-fixaas", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::vector<uint8_t> fixed = readFile(aasPath);
    EXPECT_TRUE(q3::aasMatches(fixed, readFile(bsp)));
    EXPECT_EQ(fixed.size(), aas.size());
    EXPECT_TRUE(std::equal(fixed.begin() + 12, fixed.end(), aas.begin() + 12)) << "only the checksum changes";
    // Stored scrambled as the bot library reads it: byte i XOR i * 119.
    std::vector<uint8_t> b = readFile(bsp);
    uint32_t c = q3::blockChecksum(b.data(), b.size());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(fixed[size_t(8 + i)], uint8_t(uint8_t(c >> (8 * i)) ^ uint8_t(i * 119)));
}

// A build window reads the output through a pipe: each line must arrive as
// it is printed, not all at the end. The run is held in its final write
// (a slow disk sleeps after each write to the maps folder), and the earlier
// lines must already be readable while it still runs.
TEST(Messages, OutputThroughAPipeArrivesLineByLine) {
    TempDir t;
    fs::path bsp = room(t);
    const auto slowDisk = writeFaultEnvironment({bsp.parent_path(), -1, 1500});
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(fds[1], 1);
        ::dup2(fds[1], 2);
        ::close(fds[0]);
        for (const auto& [k, v] : slowDisk) ::setenv(k.c_str(), v.c_str(), 1);
        std::string bin = q3map2Binary().string();
        ::execl(bin.c_str(), bin.c_str(), "-light", "-fast", bsp.c_str(), (char*)nullptr);
        ::_exit(127);
    }
    ::close(fds[1]);
    std::string got;
    char buf[256];
    while (got.find("raw lightmaps") == std::string::npos) {
        ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n <= 0) break;
        got.append(buf, size_t(n));
    }
    auto seen = std::chrono::steady_clock::now();
    while (::read(fds[0], buf, sizeof buf) > 0) {
    }
    double beforeEnd = std::chrono::duration<double>(std::chrono::steady_clock::now() - seen).count();
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_NE(got.find("raw lightmaps"), std::string::npos) << got;
    // The held write takes 1.5 s; a line buffered to the end comes with the rest.
    EXPECT_GT(beforeEnd, 1.0) << "the lines came only when the process ended";
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

// A relight removes the files an earlier run wrote beside the BSP and this
// one does not (the -hdr sidecars of a run with -hdr), says so, and leaves
// files it did not write alone; with -hdr again every sidecar is rewritten.
TEST(OutputFile, ARelightRemovesTheSidecarsItNoLongerWrites) {
    TempDir t;
    const fs::path bsp = room(t);
    const fs::path dir = bsp.parent_path() / "room";
    RunResult hdr = q3map2({"-light", "-fast", "-hdr", bsp.string()});
    ASSERT_EQ(hdr.exitCode, 0) << hdr.output;
    ASSERT_TRUE(fs::exists(dir / "lm_0000.exr"));
    ASSERT_TRUE(fs::exists(dir / "lightgrid.raw"));
    ASSERT_TRUE(fs::exists(dir / "q3light-files.txt"));
    writeFile(dir / "notes.txt", std::string("a mapper's own file"));
    writeFile(dir / "lm_0000.png", std::string("-preview -lightpages wrote this"));
    RunResult plain = q3map2({"-light", "-fast", "-scale", "0.1", bsp.string()});
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_TRUE(mentions(plain, "files an earlier light run wrote and this one does not")) << plain.output;
    for (const char* f : {"lm_0000.exr", "lm_0000.hdr", "lightmaps.rgbe", "lightgrid.raw", "vertlight.raw",
                          "lightgrid.q3lf", "lightgrid_cube.q3lf", "vertexlight.q3lf", "q3light-files.txt"})
        EXPECT_FALSE(fs::exists(dir / f)) << f;
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));
    EXPECT_TRUE(fs::exists(dir / "lm_0000.png"));
    // -hdr again: the sidecars are back, from this run's light.
    RunResult again = q3map2({"-light", "-fast", "-hdr", bsp.string()});
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_TRUE(fs::exists(dir / "lm_0000.exr"));
    EXPECT_FALSE(mentions(again, "files an earlier light run wrote"));
}

// Notes that say what matters: -preview without the game's files refuses
// as -light does (it would draw grey), -ssbump on a missing file says so,
// a stage this q3map2 lacks lists the ones it has, -lightpages counts pages.
TEST(Messages, PreviewSsbumpStagesAndPagesSayWhatTheyMean) {
    TempDir t;
    const fs::path bsp = room(t);
    ASSERT_EQ(q3map2({"-light", "-fast", bsp.string()}).exitCode, 0);
    // The room outside any game tree: no scripts, no images.
    const fs::path lone = t / "lone.bsp";
    fs::copy_file(bsp, lone);
    RunResult grey = q3map2({"-preview", "-camera", "0", "0", "64", "0", "0", lone.string(), (t / "shot.png").string()});
    EXPECT_NE(grey.exitCode, 0);
    EXPECT_TRUE(mentions(grey, "the picture would show untextured grey surfaces")) << grey.output;
    EXPECT_FALSE(fs::exists(t / "shot.png"));
    RunResult ss = q3map2({"-ssbump", (t / "missing.tga").string(), (t / "out.tga").string()});
    EXPECT_NE(ss.exitCode, 0);
    EXPECT_TRUE(mentions(ss, "missing.tga: no such file")) << ss.output;
    RunResult vis = runCommand({q3map2Binary().string(), "-vis", bsp.string()}, {{"Q3MAP2_UPSTREAM", ""}});
    EXPECT_TRUE(mentions(vis, "-bsp, -light, -preview, -info, -fixaas and -ssbump")) << vis.output;
    RunResult pages = q3map2({"-preview", "-lightpages", bsp.string()});
    ASSERT_EQ(pages.exitCode, 0) << pages.output;
    const q3::Bsp lit = q3::parseBsp(readFile(bsp), bsp.string(), false);
    EXPECT_TRUE(mentions(pages, q3::format("%zu lightmap page%s written", lit.lightmapPageCount(),
                                       lit.lightmapPageCount() == 1 ? "" : "s"))) << pages.output;
}

// A long stage's progress lines give the time left at the rate so far.
TEST(Messages, ProgressLinesGiveTheTimeLeft) {
    q3::CaptureLog log;
    {
        q3::Progress p(log, "work", 100);
        p.advance(10);
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));
        p.advance(10);  // 20 of 100 after about 1.1 s: about 4.4 s left
    }
    EXPECT_TRUE(log.contains("work:  20.0% (20/100"));
    EXPECT_TRUE(log.contains(" s left)"));
}

// Lights taken from a .map edited after the BSP was written: a note says so.
TEST(Messages, AMapNewerThanItsBspIsNoted) {
    TempDir t;
    const fs::path bsp = room(t, false);
    const fs::path map = bsp.parent_path() / "room.map";
    writeFile(map, std::string("{\n\"classname\" \"worldspawn\"\n}\n{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n}\n"));
    fs::last_write_time(map, fs::last_write_time(bsp) + std::chrono::seconds(10));
    RunResult r = q3map2({"-light", "-fast", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(mentions(r, "room.map was changed after room.bsp was last written")) << r.output;
}

// The compile record: -bsp writes "_q3map2_cmdline" "-bsp <options>", each
// -light adds "; -light <options>" (as q3map2), and _q3map2_version.
TEST(Messages, TheCompileRecordIsKept) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const fs::path maps = t / "baseq3" / "maps";
    fs::create_directories(maps);
    writeFile(maps / "r.map", std::string(
        "{\n\"classname\" \"worldspawn\"\n"
        "{\n( -16 0 0 ) ( -16 1 0 ) ( -16 0 1 ) test/wall 0 0 0 0.5 0.5 0 0 0\n( 16 0 0 ) ( 16 0 1 ) ( 16 1 0 ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
        "( 0 -16 0 ) ( 0 -16 1 ) ( 1 -16 0 ) test/wall 0 0 0 0.5 0.5 0 0 0\n( 0 16 0 ) ( 1 16 0 ) ( 0 16 1 ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
        "( 0 0 -16 ) ( 1 0 -16 ) ( 0 1 -16 ) test/wall 0 0 0 0.5 0.5 0 0 0\n( 0 0 16 ) ( 0 1 16 ) ( 1 0 16 ) test/wall 0 0 0 0.5 0.5 0 0 0\n}\n}\n"));
    ASSERT_EQ(q3map2({"-bsp", "-samplesize", "8", (maps / "r.map").string()}).exitCode, 0);
    const fs::path bsp = maps / "r.bsp";
    auto record = [&] {
        q3::CaptureLog log;
        const q3::Bsp b = q3::parseBsp(readFile(bsp), bsp.string(), false);
        const std::vector<q3::Entity> e = q3::parseEntities(b.entityText(), "bsp", log);
        return e.empty() ? std::string() : e[0].value("_q3map2_cmdline");
    };
    EXPECT_EQ(record(), "-bsp -samplesize 8");
    ASSERT_EQ(q3map2({"-light", "-fast", "-threads", "1", "-bounce", "2", bsp.string()}).exitCode, 0);
    EXPECT_EQ(record(), "-bsp -samplesize 8; -light -fast -bounce 2");
    q3::CaptureLog log;
    const q3::Bsp b = q3::parseBsp(readFile(bsp), bsp.string(), false);
    EXPECT_FALSE(q3::parseEntities(b.entityText(), "bsp", log)[0].value("_q3map2_version").empty());
}

// A BSP only inside the game's pk3: -info reads it from there, -light says
// where it is and how to extract it.
TEST(Messages, ABspInsideAPk3) {
    TempDir t;
    const fs::path bsp = room(t);
    const std::vector<uint8_t> bytes = readFile(bsp);
    const fs::path base = t / "game";
    fs::create_directories(base / "baseq3");
    writePk3(base / "baseq3" / "maps.pk3", {{"maps/packed.bsp", std::string(bytes.begin(), bytes.end())}});
    const fs::path wanted = t / "work" / "maps" / "packed.bsp";
    RunResult info = q3map2({"-fs_basepath", base.string(), "-info", wanted.string()});
    EXPECT_EQ(info.exitCode, 0) << info.output;
    EXPECT_TRUE(mentions(info, "read from " + (base / "baseq3" / "maps.pk3").string() + ":maps/packed.bsp")) << info.output;
    RunResult light = q3map2({"-fs_basepath", base.string(), "-light", wanted.string()});
    EXPECT_NE(light.exitCode, 0);
    EXPECT_TRUE(mentions(light, "the map is inside " + (base / "baseq3" / "maps.pk3").string())) << light.output;
    EXPECT_TRUE(mentions(light, "unzip -j")) << light.output;
}
