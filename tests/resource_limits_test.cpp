// Absurd values and small machines: every option whose cost grows without
// bound is refused with a message naming it, and a job larger than the
// memory the process may use ends with a message and a non-zero exit, the
// BSP untouched, never an out-of-memory kill. Some memory checks run the
// binary under `ulimit -v` (not in sanitizer builds, whose shadow memory
// needs terabytes of address space).
#include <gtest/gtest.h>

#include <regex>

#include "support/sample_maps.h"
#include "support/test_support.h"
#include "common/memory_limit.h"
#include "surfaces/luxel_memory.h"

namespace fs = std::filesystem;

namespace {

struct Compiled {
    q3test::TempDir dir;
    fs::path bsp;
    std::vector<uint8_t> bytes;
};

std::string readText(const fs::path& p) {
    const std::vector<uint8_t> b = q3test::readFile(p);
    return std::string(b.begin(), b.end());
}

// point_room compiled, with `worldspawnKeys` added to its worldspawn and
// `entities` after its own.
void compile(Compiled& c, const std::string& worldspawnKeys = "", const std::string& entities = "") {
    const fs::path maps = q3test::makeSampleGame(c.dir.path());
    std::string map = readText(maps / "point_room.map");
    map = std::regex_replace(map, std::regex("\"classname\" \"worldspawn\""),
                             "\"classname\" \"worldspawn\"\n" + worldspawnKeys);
    map += entities;
    q3test::writeFile(maps / "limits.map", map);
    auto r = q3test::runCommand({Q3MAP2_BINARY, "-bsp", (maps / "limits.map").string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    c.bsp = maps / "limits.bsp";
    c.bytes = q3test::readFile(c.bsp);
}

// The light stage, under `ulimit -v kib` when kib > 0.
q3test::RunResult light(const Compiled& c, const std::string& options, long kib = 0) {
    std::string cmd = std::string("exec '") + Q3MAP2_BINARY + "' -light -threads 2 " + options + " '" + c.bsp.string() + "'";
    if (kib > 0) cmd = "ulimit -v " + std::to_string(kib) + " && " + cmd;
    return q3test::runCommand({"/bin/sh", "-c", cmd});
}

bool sanitized() {
#ifdef Q3L_SANITIZED
    return true;
#else
    return false;
#endif
}

}  // namespace

TEST(ResourceLimits, UnboundedOptionValuesAreRefusedByName) {
    Compiled c;
    compile(c);
    const std::pair<const char*, const char*> cases[] = {
        {"-samples 100000", "-samples: 100000 is more than 16 levels"},
        {"-super 64", "-super: 64 is outside 1..16"},
        {"-lightmapsize 65536", "-lightmapsize: 65536 is not a power of two from 2 to 8192"},
        {"-lightmapsize 100", "-lightmapsize: 100 is not a power of two"},
        {"-extlmhacksize 3", "-extlmhacksize: 3 is not a power of two"},
        {"-threads 100000", "-threads"},
        {"-radiosity -bouncerays 100000000", "-bouncerays: 100000000 is outside 16..65536"},
    };
    for (const auto& [options, message] : cases) {
        const q3test::RunResult r = light(c, options);
        EXPECT_EQ(r.exitCode, 2) << options << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << options << "\n" << r.output;
        EXPECT_EQ(q3test::readFile(c.bsp), c.bytes) << options;
    }
    // The largest accepted values still run.
    const q3test::RunResult r = light(c, "-fast -super 16 -samples 16");
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(ResourceLimits, RefusedAllocationIsAMessageAndTheBspIsKept) {
    if (sanitized()) GTEST_SKIP() << "ulimit -v and sanitizer shadow memory do not mix";
    Compiled c;
    compile(c);
    // An 8192 page's buffers are about 600 MiB; the process may use 400.
    const q3test::RunResult r = light(c, "-fast -lightmapsize 8192", 400 * 1024);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("out of memory: an allocation was refused"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ulimit -v"), std::string::npos) << r.output;
    EXPECT_EQ(q3test::readFile(c.bsp), c.bytes);
}

TEST(ResourceLimits, LayoutTooLargeForTheMemoryLimitIsRefusedBeforeLighting) {
    Compiled c;
    compile(c);
    // One luxel a unit on 2048 pages: 1.05 M luxels, about 120 MiB to light,
    // more than four fifths of what a 100 MiB limit leaves.
    const std::string options = "-fast -samplescale 0.0625 -lightmapsize 2048";
    const q3test::RunResult r = light(c, options + " -maxmemory 100");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("1053702 luxels in 6 raw lightmaps need about 1[0-9][0-9] MiB "
                                                       "to light, more than this process has left \\([0-9]+ MiB of "
                                                       "100 MiB, the -maxmemory;")))
        << r.output;
    EXPECT_NE(r.output.find("-samplesize"), std::string::npos);
    EXPECT_EQ(q3test::readFile(c.bsp), c.bytes);
    // The same job where the memory is there lights.
    const q3test::RunResult ok = light(c, options + " -maxmemory 1000");
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
}

// Peak resident memory of a light run, from GNU time (KiB).
long peakKib(const Compiled& c, const std::string& options) {
    const std::string cmd = "/usr/bin/time -f 'peak %M' '" + std::string(Q3MAP2_BINARY) + "' -light -threads 2 " +
                            options + " '" + c.bsp.string() + "'";
    const q3test::RunResult r = q3test::runCommand({"/bin/sh", "-c", cmd});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::smatch m;
    if (!std::regex_search(r.output, m, std::regex("peak ([0-9]+)"))) return -1;
    return std::stol(m[1]);
}

TEST(ResourceLimits, SupersamplingHoldsABatchOfSubSamplesNotAllOfThem) {
    if (sanitized()) GTEST_SKIP() << "sanitizer builds' resident memory is not the product's";
    if (!fs::exists("/usr/bin/time")) GTEST_SKIP() << "needs GNU time (Debian package time)";
    Compiled c;
    compile(c);
    // -super 16 -samples 16 is 256 sub-samples a luxel: all of this room's
    // held at once would be about 110 MiB more than the run without
    // supersampling; in batches of 65,536 a thread it is under 48 MiB more.
    const long flat = peakKib(c, "-fast"), super = peakKib(c, "-fast -super 16 -samples 16");
    ASSERT_GT(flat, 0);
    ASSERT_GT(super, 0);
    EXPECT_LT(super - flat, 48 * 1024) << "flat " << flat << " KiB, -super 16 " << super << " KiB";
}

TEST(ResourceLimits, GridSizeOfOneUnitGrowsToTheGridLimit) {
    Compiled c;
    compile(c, "\"gridsize\" \"1 1 1\"");
    const q3test::RunResult r = light(c, "-fast");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("grid points +([0-9]+)"))) << r.output;
    const long points = std::stol(m[1]);
    EXPECT_LE(points, 1048576);
    EXPECT_GT(points, 1048576 / 8);  // grown only as far as needed
    EXPECT_NE(r.output.find("grid size grown to"), std::string::npos) << r.output;
}

TEST(ResourceLimits, TwentyThousandLightsRunInBoundedMemory) {
    if (sanitized()) GTEST_SKIP() << "ulimit -v and sanitizer shadow memory do not mix";
    std::string lights;
    for (int i = 0; i < 20000; ++i)
        lights += "{\n\"classname\" \"light\"\n\"light\" \"20\"\n\"origin\" \"" + std::to_string(-200 + (i * 37) % 400) +
                  " " + std::to_string(-200 + (i * 91) % 400) + " " + std::to_string(20 + (i * 13) % 200) + "\"\n}\n";
    Compiled c;
    compile(c, "", lights);
    // About 3.3 KiB a light (a million lights: 3.3 GiB); 20 000 in 1 GiB.
    const q3test::RunResult r = light(c, "-fast", 1024 * 1024);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("lights: 20001 point"), std::string::npos) << r.output;
}

TEST(ResourceLimits, LuxelMemoryEstimateGrowsWithWhatEachLuxelCarries) {
    q3::LightmapLayout layout;
    layout.raws.resize(2);
    layout.raws[0].width = layout.raws[0].height = 100;
    layout.raws[1].width = 10, layout.raws[1].height = 1000;
    layout.raws[1].flags.bumped = true;
    const uint64_t flat = q3::layoutBytes(layout, {false, false});
    EXPECT_EQ(flat, 20000u * 120u + 10000u * 170u);
    EXPECT_EQ(q3::layoutBytes(layout, {true, true}), flat + 20000u * 160u);
    q3::MemoryLimit limit{flat * 2, "test limit", 0};
    EXPECT_TRUE(q3::luxelMemoryProblem(layout, {}, limit).empty());
    limit.used = flat;  // what is left is the layout's size: not enough with a fifth kept back
    const std::string refused = q3::luxelMemoryProblem(layout, {}, limit);
    EXPECT_NE(refused.find("20000 luxels in 2 raw lightmaps"), std::string::npos) << refused;
    EXPECT_NE(refused.find("the test limit"), std::string::npos) << refused;
}

TEST(ResourceLimits, MemoryLimitIsTheSourceThatLeavesTheLeast) {
    const q3::MemoryLimit machine = q3::memoryLimit();
    ASSERT_NE(machine.bytes, UINT64_MAX);  // physical memory at least
    EXPECT_GT(machine.used, 0u);
    EXPECT_LE(machine.available(), machine.bytes);
    const q3::MemoryLimit own = q3::memoryLimit(machine.used + (64ull << 20), "-maxmemory");
    EXPECT_EQ(own.source, "-maxmemory");
    EXPECT_EQ(own.bytes, machine.used + (64ull << 20));
    EXPECT_LE(own.available(), 64ull << 20);  // what is used counts against it
    EXPECT_EQ(q3::memoryLimit(0, "-maxmemory").source, machine.source);
}
