// q3map2's command grammar, its full light option list, and the binary's
// behaviour on bad input and on stages it hands upstream.
#include <gtest/gtest.h>

#include "command_line.h"
#include "light_options.h"
#include "options_doc.h"
#include "support/test_support.h"
#include "bsp/bsp_file.h"

using namespace q3;

namespace {

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i < s.size()) {
        size_t j = s.find(' ', i);
        if (j == std::string::npos) j = s.size();
        if (j > i) out.push_back(s.substr(i, j - i));
        i = j + 1;
    }
    return out;
}

}  // namespace

TEST(CommandLine, CommonOptionsStageAndFile) {
    CommandLine cl = parseCommandLine(split("-v -threads 2 -game quake3 -fs_basepath /a -fs_basepath /b "
                                            "-fs_game baseoa -light -fast -samples 3 -patchshadows maps/x.bsp"));
    EXPECT_TRUE(cl.errors.empty());
    EXPECT_EQ(cl.stage, Stage::Light);
    EXPECT_TRUE(cl.common.verbose);
    EXPECT_EQ(cl.common.threads, 2);
    EXPECT_EQ(cl.common.game.basePaths.size(), 2u);
    EXPECT_EQ(cl.common.game.fsGames, std::vector<std::string>{"baseoa"});
    EXPECT_EQ(cl.stageArgs, (std::vector<std::string>{"-fast", "-samples", "3", "-patchshadows"}));
    EXPECT_EQ(cl.files, std::vector<std::string>{"maps/x.bsp"});
}

TEST(CommandLine, CommonOptionsAfterTheStageAndInfoFiles) {
    CommandLine cl = parseCommandLine(split("-light -threads 4 -connect 127.0.0.1:39000 -super 2 m.map"));
    EXPECT_EQ(cl.common.threads, 4);
    EXPECT_EQ(cl.stageArgs, (std::vector<std::string>{"-super", "2"}));
    EXPECT_TRUE(cl.notes.empty());
    EXPECT_EQ(cl.common.connect, "127.0.0.1:39000");
    cl = parseCommandLine(split("-info a.bsp b.bsp"));
    EXPECT_EQ(cl.stage, Stage::Info);
    EXPECT_EQ(cl.files.size(), 2u);
    cl = parseCommandLine(split("-threads x -light m.bsp"));
    EXPECT_FALSE(cl.errors.empty());
    cl = parseCommandLine(split("-vis -fast m.bsp"));
    EXPECT_EQ(cl.stage, Stage::Upstream);
    EXPECT_EQ(cl.stageName, "-vis");
}

TEST(LightOptions, AcceptsEveryOptionOfQ3map2LightHelp) {
    // The list of q3map2's "-help light", each with a valid argument.
    const char* all =
        "-approx 4 -areascale 1 -area 1 -backsplash 1 23 -border -bouncecolorratio 1 -bouncegrid -bounceonly "
        "-bouncescale 1 -bounce 2 -brightness 1 -cheapgrid -cheap -compensate 1 -contrast 0 -cpma -custinfoparms "
        "-dark -debugaxis -debugcluster -debugdeluxe -debugnormals -debugorigin -debugsamplesize -debugsurfaces "
        "-debugsurface -debug -deluxemode 0 -deluxemode 1 -deluxe -deluxemap -dirtdebug -debugdirt -dirtdepth 128 "
        "-dirtgain 1 -dirtmode 0 -dirtmode 1 -dirtscale 1 -dirty -dump -export -exposure 0 -external "
        "-extlmhacksize 256 -extradist 0 -extravisnudge -fastbounce -faster -fastgrid -fast -fill -fillpink "
        "-filter -floodlight -gamma 1 -gridambientdirectionality 0 -gridambientscale 1 -griddirectionality 1 "
        "-gridscale 1 -lightanglehl 0 -lightanglehl 1 -lightmapdir lm -lightmapsearchblocksize 4 "
        "-lightmapsearchpower 1 -lightmapsize 256 -lomem -lowquality -minsamplesize 1 -nobouncestore -nocollapse "
        "-nodeluxe -nodeluxemap -nofastpoint -nogrid -nolightmapsearch -nolm -normalmap -nosRGB -nosRGBcolor "
        "-nosRGBlight -nosRGBtex -nostyle -nostyles -nosurf -notrace -novertex -novertex 0.5 -onesky "
        "-patchshadows -pointscale 1 -point 1 -q3 -randomsamples -rawlightmapsizelimit 128 -samplescale 1 "
        "-samplesize 16 -samplessearchboxsize 2 -samples 3 -saturation 1 -scale 1 -shadeangle 60 -shade "
        "-skyscale 1 -sky 1 -slowallocate -sphericalscale 1 -spherical 1 -spotscale 1 -spot 1 -sRGB -sRGBcolor "
        "-sRGBlight -sRGBtex -style -styles -sunonly -super 2 -supersample 2 -thresh 1 -trianglecheck -trisoup "
        "-vertexscale 1 -wolf -hdr -rnm -radiosity -sunonly -trace native";
    CaptureLog log;
    LightParseResult r = parseLightOptions(split(all), log);
    EXPECT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_EQ(r.options.samples, 3);
    EXPECT_EQ(r.options.superSample, 2);
    EXPECT_EQ(r.options.lightmapSize, 256);
    EXPECT_TRUE(r.options.hdr);
    EXPECT_EQ(r.options.trace, TraceBackendKind::Native);
    EXPECT_TRUE(r.options.unknown.empty()) << r.options.unknown.front();
    EXPECT_FLOAT_EQ(r.options.constantVertexLight.value_or(0), 0.5f);
    EXPECT_EQ(r.options.lightmapDir, "lm");
    EXPECT_EQ(r.options.bounce, 2);
    EXPECT_TRUE(r.options.radiosity);
    EXPECT_TRUE(r.options.rnm);
    EXPECT_TRUE(r.options.extLightmapHack);
    // Every one of them is implemented: none is named as not supported.
    EXPECT_FALSE(r.options.noStyles);  // -nostyle, then -style
    EXPECT_FALSE(log.contains("not supported yet"));
}

TEST(LightOptions, UnknownOptionsWarnAndBadValuesAreErrors) {
    CaptureLog log;
    LightParseResult r = parseLightOptions(split("-supr 4 -dirt -fast -samples x -gamma"), log);
    // As in q3map2, an unknown option (and its numeric value) is skipped with a
    // warning, so a replayed command line (am_underworks2 records -dirt) runs.
    EXPECT_TRUE(log.contains("unknown light option \"-supr\" ignored (did you mean -super?)"));
    EXPECT_TRUE(log.contains("unknown light option \"-dirt\" ignored (did you mean -dirty?)"));
    EXPECT_EQ(r.options.unknown, (std::vector<std::string>{"-supr", "-dirt"}));
    EXPECT_EQ(r.options.superSample, 1);
    EXPECT_TRUE(r.options.fast);
    ASSERT_EQ(r.errors.size(), 2u);
    EXPECT_EQ(r.errors[0], "option -samples: \"x\" is not a number");
    EXPECT_EQ(r.errors[1], "option -gamma needs 1 argument");
}

TEST(LightOptions, AStrayWordIsASecondMapNotAnOption) {
    CaptureLog log;
    LightParseResult r = parseLightOptions(split("-fast x.bsp"), log);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "\"x.bsp\" is not a light option: -light takes one map, the last argument");
}

TEST(Binary, UpstreamStagesRunQ3map2Upstream) {
    auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-bsp", "-meta", "x.map"},
                                {{"Q3MAP2_UPSTREAM", "/bin/echo"}});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.output, "-bsp -meta x.map\n");
    r = q3test::runCommand({q3test::q3map2Binary().string(), "-vis", "x.bsp"}, {{"Q3MAP2_UPSTREAM", ""}});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("Set Q3MAP2_UPSTREAM"), std::string::npos) << r.output;
}

TEST(Binary, BadInputGivesAClearMessageAndLeavesTheFileAlone) {
    q3test::TempDir t;
    auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-light", (t / "none.bsp").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("none.bsp: no such BSP file"), std::string::npos) << r.output;

    std::vector<uint8_t> bytes = serializeBsp(q3test::makeSyntheticBsp());
    bytes.resize(bytes.size() / 2);
    q3test::writeFile(t / "cut.bsp", bytes);
    r = q3test::runCommand({q3test::q3map2Binary().string(), "-light", "-fast", (t / "cut.bsp").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("cut.bsp: lump"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
    EXPECT_EQ(q3test::readFile(t / "cut.bsp"), bytes);

    r = q3test::runCommand({q3test::q3map2Binary().string(), "-light", "-nosuchoption", (t / "cut.bsp").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("WARNING: unknown light option \"-nosuchoption\" ignored"), std::string::npos) << r.output;
    EXPECT_EQ(q3test::readFile(t / "cut.bsp"), bytes);
}

TEST(Binary, HelpListsLightOptions) {
    auto r = q3test::runCommand({q3test::q3map2Binary().string(), "-help", "light"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.output.find("-samples <N>"), std::string::npos);
    EXPECT_NE(r.output.find("-trace <word>"), std::string::npos);
    EXPECT_NE(r.output.find("-samplesize <N>                    lightmap sample size of every surface (default 16 "
                            "units per luxel)"),
              std::string::npos)
        << r.output;
}

TEST(CommandLine, RecordedStageOptionsComeFromTheLightPartOfTheCmdline) {
    const std::string cmd =
        "-flares -meta -patchmeta -verboseentities; -vis; -light -dark -fast -filter -patchshadows -dirty -bounce 8 "
        "-samples 3 -gamma 1";
    std::vector<std::string> got = recordedStageOptions(cmd, "-light", {"-bounce"});
    std::vector<std::string> want = {"-dark", "-fast", "-filter", "-patchshadows", "-dirty", "-samples", "3", "-gamma",
                                     "1"};
    EXPECT_EQ(got, want);
    EXPECT_EQ(recordedStageOptions(cmd, "-vis").size(), 0u);
    EXPECT_TRUE(recordedStageOptions("-meta", "-light").empty());
    EXPECT_EQ(recordedStageOptions("-light -super 2", "-LIGHT"), (std::vector<std::string>{"-super", "2"}));
}

// docs/options.md is the declarations' own output, so the docs cannot drift
// from what the parsers accept.
TEST(Settings, DocsListEverySettingAsTheTablesDeclareIt) {
    std::vector<uint8_t> doc = q3test::readFile(std::filesystem::path(Q3L_SOURCE_DIR) / "docs" / "options.md");
    EXPECT_EQ(std::string(doc.begin(), doc.end()), optionsMarkdown())
        << "regenerate: build/bin/q3map2 -help markdown > docs/options.md";
}
