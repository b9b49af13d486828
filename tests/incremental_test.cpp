// -incremental: a relight that takes unchanged pieces from the last run's
// cache is byte-identical to a full relight of the same inputs, for every
// kind of change a mapper makes between two relights; a cache that is
// truncated, corrupt or made for another map is refused with a note and
// everything is lit.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <regex>

#include "support/box_map.h"
#include "support/test_support.h"
#include "bsp/bsp_file.h"
#include "bsp/entities.h"
#include "common/log.h"

using namespace q3;
using namespace q3test;

namespace {

constexpr const char* kShaders =
    "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n"
    "textures/test/lamp\n{\n\tq3map_surfacelight 400\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

std::string light(const char* origin, int value, const char* colour = "1 1 1") {
    return std::string("{\n\"classname\" \"light\"\n\"origin\" \"") + origin + "\"\n\"light\" \"" +
           std::to_string(value) + "\"\n\"_color\" \"" + colour + "\"\n}\n";
}

// A room 2048 units across with a pillar, a lamp panel, two lights in
// opposite corners and a small panel beside each (out of the other light's
// reach); `pillarX` moves the pillar.
BoxMap room(float pillarX = 0) {
    BoxMap m;
    m.mins = {-1024, -1024, 0};
    m.maxs = {1024, 1024, 256};
    m.entities = light("-900 -900 64", 150) + light("900 900 64", 150, "1 0.8 0.6");
    m.solids.push_back({{pillarX - 32, -32, 0}, {pillarX + 32, 32, 192}, "textures/test/wall", false});
    m.quads.push_back({{{-200, 200, 240}, {-100, 200, 240}, {-100, 100, 240}, {-200, 100, 240}}, "textures/test/lamp"});
    m.quads.push_back({{{-1000, -960, 16}, {-1000, -960, 80}, {-1000, -900, 80}, {-1000, -900, 16}}, "textures/test/wall"});
    m.quads.push_back({{{1000, 900, 16}, {1000, 900, 80}, {1000, 960, 80}, {1000, 960, 16}}, "textures/test/wall"});
    return m;
}

struct Relight {
    int exitCode = -1;
    std::string log;
    std::vector<uint8_t> bsp;
};

Relight relight(const std::filesystem::path& base, const std::filesystem::path& bsp,
                const std::vector<std::string>& options = {"-fast"}) {
    std::vector<std::string> argv = {Q3MAP2_BINARY, "-fs_basepath", base.string(), "-threads", "2", "-light"};
    argv.insert(argv.end(), options.begin(), options.end());
    argv.push_back("-incremental");
    argv.push_back(bsp.string());
    RunResult r = runCommand(argv, {{"Q3MAP2_UPSTREAM", ""}});
    return {r.exitCode, r.output, readFile(bsp)};
}

// The raw lightmaps the run took from its cache and lit, from its log.
std::pair<int, int> reuse(const std::string& log) {
    std::smatch m;
    static const std::regex re("(\\d+) raw lightmaps' direct light reused, (\\d+) lit");
    if (!std::regex_search(log, m, re)) return {-1, -1};
    return {std::stoi(m[1]), std::stoi(m[2])};
}

// The light grid's blocks the run took from its cache and lit.
std::pair<int, int> gridReuse(const std::string& log) {
    std::smatch m;
    static const std::regex re("(\\d+) light grid blocks reused, (\\d+) lit");
    if (!std::regex_search(log, m, re)) return {-1, -1};
    return {std::stoi(m[1]), std::stoi(m[2])};
}

// Rewrites the BSP's entities through `edit`.
void editEntities(const std::filesystem::path& bsp, const std::function<void(std::vector<Entity>&)>& edit) {
    Bsp b = readBspFile(bsp);
    Log log;
    std::vector<Entity> e = parseEntities(b.entityText(), "test", log);
    edit(e);
    b.setEntityText(unparseEntities(e));
    const std::vector<uint8_t> bytes = serializeBsp(b);
    std::ofstream(bsp, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

Entity* nthLight(std::vector<Entity>& e, int n) {
    for (Entity& x : e)
        if (x.classname() == "light" && n-- == 0) return &x;
    return nullptr;
}

// Lights the room once (priming the cache), applies `change` to the lit
// BSP (or the game folder), relights incrementally and in a fresh copy with
// no cache, and checks both give the same bytes. Returns the incremental
// run.
Relight changedAgainstFull(const std::function<void(const std::filesystem::path& base, const std::filesystem::path& bsp)>& change,
                           const std::vector<std::string>& before = {"-fast"},
                           const std::vector<std::string>& after = {"-fast"}) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const std::filesystem::path bsp = room().write(t.path(), "inc");
    Relight first = relight(t.path(), bsp, before);
    EXPECT_EQ(first.exitCode, 0) << first.log;
    change(t.path(), bsp);
    // The same inputs in a folder of their own, with no cache.
    TempDir fresh;
    std::filesystem::copy(t.path() / "baseq3", fresh.path() / "baseq3", std::filesystem::copy_options::recursive);
    std::filesystem::remove_all(fresh.path() / "baseq3" / "maps" / "inc" / "lightcache");
    const std::filesystem::path freshBsp = fresh.path() / "baseq3" / "maps" / "inc.bsp";
    Relight inc = relight(t.path(), bsp, after);
    Relight full = relight(fresh.path(), freshBsp, after);
    EXPECT_EQ(inc.exitCode, 0) << inc.log;
    EXPECT_EQ(full.exitCode, 0) << full.log;
    EXPECT_NE(full.log.find("no cache yet"), std::string::npos) << full.log;
    EXPECT_TRUE(inc.bsp == full.bsp) << "incremental and full relights differ\n" << inc.log;
    return inc;
}

}  // namespace

TEST(Incremental, ASecondRunOfTheSameInputsTakesEveryRawLightmap) {
    Relight inc = changedAgainstFull([](const auto&, const auto&) {});
    auto [reused, lit] = reuse(inc.log);
    EXPECT_GT(reused, 5) << inc.log;
    EXPECT_EQ(lit, 0);
    EXPECT_GT(gridReuse(inc.log).first, 10);
    EXPECT_EQ(gridReuse(inc.log).second, 0);
}

TEST(Incremental, MovingALightRelightsOnlyWhatItReachesAndMatchesAFullRelight) {
    Relight inc = changedAgainstFull([](const auto&, const std::filesystem::path& bsp) {
        editEntities(bsp, [](std::vector<Entity>& e) { nthLight(e, 0)->set("origin", "-836 -900 64"); });
    });
    auto [reused, lit] = reuse(inc.log);
    EXPECT_GT(reused, 0) << "lightmaps the light never reaches are taken from the cache";
    EXPECT_GT(lit, 0);
    auto [gridReused, gridLit] = gridReuse(inc.log);
    EXPECT_GT(gridReused, 0) << "grid blocks out of the light's reach are taken from the cache";
    EXPECT_GT(gridLit, 0);
}

TEST(Incremental, ChangingALightsColourMatchesAFullRelight) {
    Relight inc = changedAgainstFull([](const auto&, const std::filesystem::path& bsp) {
        editEntities(bsp, [](std::vector<Entity>& e) { nthLight(e, 1)->set("_color", "0.2 0.4 1"); });
    });
    EXPECT_GT(reuse(inc.log).second, 0);
}

TEST(Incremental, DeletingALightMatchesAFullRelight) {
    Relight inc = changedAgainstFull([](const auto&, const std::filesystem::path& bsp) {
        editEntities(bsp, [](std::vector<Entity>& e) {
            Entity* l = nthLight(e, 0);
            e.erase(e.begin() + (l - e.data()));
        });
    });
    EXPECT_GT(reuse(inc.log).second, 0);
}

TEST(Incremental, AddingALightMatchesAFullRelight) {
    changedAgainstFull([](const auto&, const std::filesystem::path& bsp) {
        editEntities(bsp, [](std::vector<Entity>& e) {
            Entity l;
            l.pairs = {{"classname", "light"}, {"origin", "0 -600 64"}, {"light", "200"}};
            e.push_back(l);
        });
    });
}

TEST(Incremental, MovingABrushMatchesAFullRelight) {
    Relight inc = changedAgainstFull([](const std::filesystem::path& base, const std::filesystem::path&) {
        room(48).write(base, "inc");
    });
    EXPECT_NE(inc.log.find("made for other geometry"), std::string::npos) << inc.log;
}

TEST(Incremental, ChangingAShadersSurfaceLightMatchesAFullRelight) {
    changedAgainstFull([](const std::filesystem::path& base, const std::filesystem::path&) {
        std::string s = kShaders;
        s.replace(s.find("surfacelight 400"), 16, "surfacelight 1200");
        writeShaders(base, s);
    });
}

TEST(Incremental, ChangingAnOptionMatchesAFullRelight) {
    Relight inc = changedAgainstFull([](const auto&, const auto&) {}, {"-fast"}, {"-fast", "-samples", "2"});
    EXPECT_NE(inc.log.find("made for other geometry, shaders, game files or options"), std::string::npos) << inc.log;
}

// A damaged or foreign cache is never taken: each is refused with a note
// naming it, and the run lights everything (the same bytes as a full relight).
TEST(Incremental, ATruncatedCorruptOrForeignCacheIsRefusedWithANote) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const std::filesystem::path bsp = room().write(t.path(), "inc");
    const std::filesystem::path other = room(64).write(t.path(), "other");
    ASSERT_EQ(relight(t.path(), bsp).exitCode, 0);
    ASSERT_EQ(relight(t.path(), other).exitCode, 0);
    const std::filesystem::path cache = t.path() / "baseq3" / "maps" / "inc" / "lightcache" / "inc.q3lc";
    const std::filesystem::path otherCache = t.path() / "baseq3" / "maps" / "other" / "lightcache" / "other.q3lc";
    // Every run below lights the same input: the map as first lit.
    const std::vector<uint8_t> input = readFile(bsp);
    auto writeBytes = [](const std::filesystem::path& p, const std::vector<uint8_t>& bytes) {
        std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    };
    std::filesystem::remove(cache);
    const Relight reference = relight(t.path(), bsp);
    ASSERT_EQ(reuse(reference.log).first, 0);
    ASSERT_TRUE(std::filesystem::exists(cache));
    const std::vector<uint8_t> good = readFile(cache);
    writeBytes(bsp, input);
    ASSERT_GT(reuse(relight(t.path(), bsp).log).first, 0) << "the cache as written is taken";
    struct Damage {
        const char* what;
        std::vector<uint8_t> bytes;
        const char* note;
    };
    std::vector<uint8_t> truncated(good.begin(), good.begin() + std::ptrdiff_t(good.size() / 2));
    std::vector<uint8_t> flipped = good;
    flipped[flipped.size() / 3] ^= 0x40;
    std::vector<Damage> cases = {{"truncated", truncated, "truncated or corrupt"},
                                 {"flipped byte", flipped, "truncated or corrupt"},
                                 {"foreign", readFile(otherCache), "made for other geometry"},
                                 {"not a cache", {'h', 'e', 'l', 'l', 'o', '\n'}, "not a light cache"}};
    for (const Damage& d : cases) {
        writeBytes(bsp, input);
        writeBytes(cache, d.bytes);
        Relight r = relight(t.path(), bsp);
        EXPECT_EQ(r.exitCode, 0) << d.what << "\n" << r.log;
        EXPECT_NE(r.log.find(d.note), std::string::npos) << d.what << "\n" << r.log;
        EXPECT_NE(r.log.find(cache.string()), std::string::npos) << d.what << ": the note names the cache";
        EXPECT_EQ(reuse(r.log).first, 0) << d.what;
        EXPECT_TRUE(r.bsp == reference.bsp) << d.what;
    }
}

// Bounced light is solved again from the updated direct light, the deluxe
// maps and the RNM basis come from the cache with the colour, and dirt and
// floodlight (which no light changes) from the cache too.
TEST(Incremental, MovingALightWithBounceDeluxeRnmDirtAndFloodlightMatchesAFullRelight) {
    const std::vector<std::string> opts = {"-fast", "-bounce", "2", "-deluxe", "-rnm", "-dirty", "-floodlight"};
    Relight inc = changedAgainstFull(
        [](const auto&, const std::filesystem::path& bsp) {
            editEntities(bsp, [](std::vector<Entity>& e) { nthLight(e, 1)->set("origin", "836 900 64"); });
        },
        opts, opts);
    auto [reused, lit] = reuse(inc.log);
    EXPECT_GT(reused, 0);
    EXPECT_GT(lit, 0);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(inc.log, m, std::regex("(\\d+) raw lightmaps' dirt and floodlight reused"))) << inc.log;
    EXPECT_GT(std::stoi(m[1]), 5);
}

// With -radiosity the patch solution is solved again from the updated direct
// light (the grid, which gathers it, is lit again in full).
TEST(Incremental, MovingALightWithRadiosityMatchesAFullRelight) {
    const std::vector<std::string> opts = {"-fast", "-radiosity", "-bounce", "2"};
    Relight inc = changedAgainstFull(
        [](const auto&, const std::filesystem::path& bsp) {
            editEntities(bsp, [](std::vector<Entity>& e) { nthLight(e, 0)->set("origin", "-836 -900 64"); });
        },
        opts, opts);
    EXPECT_GT(reuse(inc.log).first, 0);
    EXPECT_EQ(gridReuse(inc.log).first, 0);
}

// A cache that cannot be written (here a file stands where its folder goes)
// costs only the next run's reuse: a warning naming it, the BSP written, exit 0.
TEST(Incremental, ACacheThatCannotBeWrittenIsAWarningNotAFailure) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const std::filesystem::path bsp = room().write(t.path(), "inc");
    std::filesystem::create_directories(t.path() / "baseq3" / "maps" / "inc");
    std::ofstream(t.path() / "baseq3" / "maps" / "inc" / "lightcache") << "in the way\n";
    const std::vector<uint8_t> before = readFile(bsp);
    Relight r = relight(t.path(), bsp);
    EXPECT_EQ(r.exitCode, 0) << r.log;
    EXPECT_NE(r.log.find("WARNING: incremental: the cache"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("was not written"), std::string::npos) << r.log;
    EXPECT_FALSE(r.bsp == before) << "the map is lit all the same";
}
