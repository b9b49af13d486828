// Output never damages the existing file: failures at creation, during the
// write (disk full) and a kill in mid-write all leave the old bytes intact.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "common/safe_file.h"
#include "support/test_support.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
    std::vector<uint8_t> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = uint8_t(i * 31 + seed);
    return v;
}

size_t tempFilesIn(const fs::path& dir) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".tmp") ++n;
    return n;
}

}  // namespace

TEST(SafeFile, ReplacesAtomically) {
    q3test::TempDir t;
    fs::path dest = t / "map.bsp";
    q3test::writeFile(dest, pattern(1000, 1));
    writeFileAtomic(dest, pattern(5000, 2));
    EXPECT_EQ(q3test::readFile(dest), pattern(5000, 2));
    EXPECT_EQ(tempFilesIn(t.path()), 0u);
}

TEST(SafeFile, UnwritableDirectoryNamesTheFileAndKeepsTheOriginal) {
    // /proc/self cannot hold new files even for root; as a normal user a
    // read-only directory does the same.
    fs::path dest = "/proc/self/q3light-test.bsp";
    try {
        writeFileAtomic(dest, pattern(100, 3));
        FAIL() << "write into /proc/self succeeded";
    } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("/proc/self/q3light-test.bsp: cannot create temporary file"),
                  std::string::npos)
            << e.what();
    }
    if (geteuid() != 0) {
        q3test::TempDir t;
        fs::path dest2 = t / "ro/map.bsp";
        q3test::writeFile(dest2, pattern(100, 4));
        fs::permissions(t / "ro", fs::perms::owner_read | fs::perms::owner_exec);
        EXPECT_THROW(writeFileAtomic(dest2, pattern(200, 5)), WriteError);
        fs::permissions(t / "ro", fs::perms::owner_all);
        EXPECT_EQ(q3test::readFile(dest2), pattern(100, 4));
    }
}

TEST(SafeFile, DiskFullLeavesOriginalAndNoTemporary) {
    q3test::TempDir t;
    fs::path dest = t / "map.bsp";
    q3test::writeFile(dest, pattern(3000, 6));
    WriteFaults faults;
    faults.failAfterBytes = 100000;
    try {
        writeFileAtomic(dest, pattern(1 << 20, 7), faults);
        FAIL() << "injected disk-full did not fail";
    } catch (const WriteError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("map.bsp: write failed"), std::string::npos) << m;
        EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
        EXPECT_NE(m.find("existing file is unchanged"), std::string::npos) << m;
    }
    EXPECT_EQ(q3test::readFile(dest), pattern(3000, 6));
    EXPECT_EQ(tempFilesIn(t.path()), 0u);
}

TEST(SafeFile, KillInMidWriteLeavesOriginal) {
    q3test::TempDir t;
    fs::path dest = t / "map.bsp";
    q3test::writeFile(dest, pattern(4096, 8));
    pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        WriteFaults slow;
        slow.delayPerChunkMs = 50;  // 64 chunks: about 3 s in all
        try {
            writeFileAtomic(dest, pattern(64 << 16, 9), slow);
        } catch (...) {
        }
        _exit(0);
    }
    // Wait until the temporary exists and is growing, then kill.
    bool sawTemp = false;
    for (int i = 0; i < 200 && !sawTemp; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        sawTemp = tempFilesIn(t.path()) > 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(sawTemp);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(q3test::readFile(dest), pattern(4096, 8));
}

TEST(SafeFile, FileSetChangesNothingUnlessEveryWriteSucceeds) {
    q3test::TempDir t;
    q3test::writeFile(t / "a.bsp", pattern(10, 1));
    q3test::writeFile(t / "b.exr", pattern(10, 2));
    {
        WriteFaults faults;
        faults.failAfterBytes = 1500;
        AtomicFileSet set(faults);
        set.add(t / "a.bsp", pattern(1000, 3));  // fits under the limit
        EXPECT_THROW(set.add(t / "b.exr", pattern(2000, 4)), WriteError);
    }
    EXPECT_EQ(q3test::readFile(t / "a.bsp"), pattern(10, 1));
    EXPECT_EQ(q3test::readFile(t / "b.exr"), pattern(10, 2));
    EXPECT_EQ(tempFilesIn(t.path()), 0u);
    AtomicFileSet ok;
    ok.add(t / "a.bsp", pattern(20, 5));
    ok.add(t / "b.exr", pattern(30, 6));
    ok.commit();
    EXPECT_EQ(q3test::readFile(t / "a.bsp"), pattern(20, 5));
    EXPECT_EQ(q3test::readFile(t / "b.exr"), pattern(30, 6));
}

TEST(SafeFile, AFolderStillToBeMadeBelowTheWorkingFolderIsWritable) {
    // "q3map2 -light -hdr map.bsp" run in the maps folder writes map/... sidecars.
    q3test::TempDir t;
    const fs::path before = fs::current_path();
    fs::current_path(t.path());
    EXPECT_NO_THROW(checkWritable("sidecars/lightmaps.rgbe"));
    EXPECT_NO_THROW(checkWritable("a/b/c.bin"));
    AtomicFileSet files;
    files.add("sidecars/lightmaps.rgbe", pattern(100, 3));
    files.commit();
    fs::current_path(before);
    EXPECT_EQ(q3test::readFile(t / "sidecars" / "lightmaps.rgbe"), pattern(100, 3));
}
