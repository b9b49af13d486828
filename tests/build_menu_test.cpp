// The build menus mappers run from their editors, unchanged, through this
// binary: NetRadiant's and GtkRadiant's Quake 3 menus and the OpenArena
// game pack's. Each menu line is expanded the way the editor expands it
// ([q3map2] becomes the binary with -v -connect <monitor> -game quake3
// -fs_basepath <engine> -fs_game <mod>; [MapFile] the .map) and run through
// /bin/sh, one stage after another. Q3MAP2_UPSTREAM names a stub standing in
// for an upstream q3map2: it records its arguments, answers -vis, -convert
// and -pk3 itself and hands the BSP stage back to this binary. Every stage
// must exit 0, stream a well-formed monitor document with no error in it,
// and the last light stage must leave a lit BSP.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "bsp/bsp_file.h"
#include "common/strings.h"
#include "support/feedback_listener.h"
#include "support/sample_maps.h"
#include "support/test_support.h"

using namespace q3test;
namespace fs = std::filesystem;

namespace {

struct Menu {
    const char* name;
    std::vector<std::string> commands;  // with [q3map2], [MapFile], [BspFile]
};

// The Quake 3 menus' q3map2 lines (NetRadiant's q3 pack, GtkRadiant's
// Q3Pack) and the OpenArena pack's; mbspc lines are left out (another tool).
const std::vector<Menu>& menus() {
    static const std::vector<Menu> m = {
        {"bsp", {"[q3map2] -meta \"[MapFile]\""}},
        {"vis", {"[q3map2] -vis -saveprt \"[MapFile]\""}},
        {"light", {"[q3map2] -light -fast \"[MapFile]\""}},
        {"(test) -light -fast -super 2 -filter",
         {"[q3map2] -meta \"[MapFile]\"", "[q3map2] -vis -fast \"[MapFile]\"",
          "[q3map2] -light -fast -super 2 -filter \"[MapFile]\""}},
        {"(final) -light -fast -filter -super 2",
         {"[q3map2] -meta \"[MapFile]\"", "[q3map2] -vis \"[MapFile]\"",
          "[q3map2] -light -fast -filter -super 2 \"[MapFile]\""}},
        {"(final) -bounce 8",
         {"[q3map2] -meta \"[MapFile]\"", "[q3map2] -vis \"[MapFile]\"",
          "[q3map2] -light -fast -filter -super 2 -bounce 8 \"[MapFile]\""}},
        {"(final) -deluxe",
         {"[q3map2] -meta \"[MapFile]\"", "[q3map2] -vis \"[MapFile]\"",
          "[q3map2] -light -fast -filter -super 2 -deluxe \"[MapFile]\""}},
        {"(simulate old style -light -extra)",
         {"[q3map2] -meta \"[MapFile]\"", "[q3map2] -vis \"[MapFile]\"", "[q3map2] -light -fast -super 2 \"[MapFile]\""}},
        {"OA [test] quick and very crude",
         {"[q3map2] -meta -samplesize 64 \"[MapFile]\"", "[q3map2] -vis -fast -saveprt \"[MapFile]\"",
          "[q3map2] -light -fast -nogrid \"[MapFile]\""}},
        {"OA (Final) +flares +noOb",
         {"[q3map2] -flares -meta -noob \"[MapFile]\"", "[q3map2] -vis \"[MapFile]\"",
          "[q3map2] -light -fast -patchshadows -samples 2 -filter -bounce 8 \"[MapFile]\""}},
        {"OA convert to .ASE",
         {"[q3map2] -meta -patchmeta \"[MapFile]\"", "[q3map2] -convert -format ase -shadersasbitmap \"[BspFile]\""}},
        {"OA make .pk3", {"[q3map2] -pk3 \"[BspFile]\""}},
    };
    return m;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
    return s;
}

}  // namespace

TEST(BuildMenus, EveryMenuLineRunsUnchanged) {
    TempDir t;
    fs::path maps = makeSampleGame(t / "engine");  // <engine>/baseq3/maps/*.map
    fs::path map = maps / "patch_arch.map", bsp = maps / "patch_arch.bsp";
    fs::path log = t / "upstream.log", stub = t / "q3map2-upstream";
    writeFile(stub, "#!/bin/sh\n"
                    "echo \"$*\" >> '" + log.string() + "'\n"
                    "case \" $* \" in *\" -vis \"*|*\" -convert \"*|*\" -pk3 \"*) exit 0 ;; esac\n"
                    "Q3MAP2_UPSTREAM= exec '" + q3map2Binary().string() + "' \"$@\"\n");
    ::chmod(stub.c_str(), 0755);
    for (const Menu& menu : menus()) {
        SCOPED_TRACE(menu.name);
        for (const std::string& line : menu.commands) {
            FeedbackListener monitor;
            std::string q3map2 = "\"" + q3map2Binary().string() + "\" -v -connect " + monitor.address() +
                                 " -game quake3 -fs_basepath \"" + (t / "engine").string() + "\" -fs_game baseq3";
            std::string cmd = replaceAll(replaceAll(replaceAll(line, "[q3map2]", q3map2), "[MapFile]", map.string()),
                                         "[BspFile]", bsp.string());
            RunResult r = runCommand({"/bin/sh", "-c", cmd}, {{"Q3MAP2_UPSTREAM", stub.string()}});
            EXPECT_EQ(r.exitCode, 0) << cmd << "\n" << r.output;
            bool handedOn = line.find(" -vis") != std::string::npos || line.find(" -convert") != std::string::npos ||
                            line.find(" -pk3") != std::string::npos;
            const auto& streams = monitor.streams();
            if (handedOn) {
                // The stub stands in for upstream here and speaks no monitor protocol.
                EXPECT_TRUE(streams.empty());
                continue;
            }
            ASSERT_EQ(streams.size(), 1u) << cmd << "\n" << r.output;
            FeedbackDocument doc = parseFeedback(streams[0]);
            EXPECT_TRUE(doc.wellFormed) << cmd;
            std::string text;
            for (const FeedbackElement& e : doc.elements) {
                EXPECT_LT(e.level, 3) << cmd << ": " << e.text;
                text += e.text;
            }
            EXPECT_NE(text.find("Disconnecting"), std::string::npos) << cmd;
            if (line.find(" -light ") != std::string::npos) {
                EXPECT_NE(text.find("Summary:"), std::string::npos) << cmd;
                q3::Bsp lit = q3::readBspFile(bsp);
                EXPECT_FALSE(lit.lightmaps.empty()) << cmd;
                size_t lightmapped = 0;
                for (const q3::BspSurface& s : lit.surfaces) lightmapped += s.lightmapNum >= 0;
                EXPECT_GT(lightmapped, 0u) << cmd;
            }
        }
    }
    // The stages this binary lacks went to the stub with the editor's arguments.
    std::vector<uint8_t> bytes = readFile(log);
    std::string handed(bytes.begin(), bytes.end());
    EXPECT_NE(handed.find("-vis -saveprt " + map.string()), std::string::npos) << handed;
    EXPECT_NE(handed.find("-pk3 " + bsp.string()), std::string::npos) << handed;
    EXPECT_NE(handed.find("-meta " + map.string()), std::string::npos) << handed;
}
