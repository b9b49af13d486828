// Every game q3map2 serves as a profile: -game applies its folders and light
// defaults, an option given overrides them in q3map2's precedence, and the
// sRGB, half-Lambert and grid-scale rules follow q3map2's formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "command_line.h"
#include "game_profiles.h"
#include "image/srgb.h"
#include "light_model.h"
#include "light_options.h"
#include "sources/light_sources.h"
#include "support/test_support.h"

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

// The light options a command line gives: its -game's defaults, then the
// light options after -light.
LightOptions lightFor(const std::string& line) {
    CommandLine cl = parseCommandLine(split(line + " m.bsp"));
    EXPECT_TRUE(cl.errors.empty()) << line;
    CaptureLog log;
    LightParseResult r = parseLightOptions(cl.stageArgs, lightDefaults(*cl.common.profile), log);
    EXPECT_TRUE(r.errors.empty()) << line;
    return r.options;
}

}  // namespace

TEST(GameProfiles, EveryQ3map2GameIsAProfile) {
    const char* q3map2Games[] = {"quake3", "quakelive", "nexuiz", "xonotic", "tremulous", "unvanquished", "tenebrae",
                                 "wolf",   "et",        "etut",   "ef",      "qfusion",   "reaction",     "darkplaces",
                                 "dq",     "prophecy",  "sof2",   "jk2",     "ja"};
    for (const char* g : q3map2Games) {
        const GameProfile* p = findGameProfile(g);
        ASSERT_NE(p, nullptr) << g;
        EXPECT_STREQ(p->name, g);
    }
    EXPECT_EQ(findGameProfile("JA"), findGameProfile("ja"));
    EXPECT_STREQ(findGameProfile("openarena")->gameDir, "baseoa");
    EXPECT_EQ(findGameProfile("quake1"), nullptr);
    CommandLine cl = parseCommandLine(split("-game quake1 -light m.bsp"));
    ASSERT_FALSE(cl.errors.empty());
    EXPECT_NE(cl.errors[0].find("-game quake1: not a game this q3map2 knows (quake3, quakelive"), std::string::npos)
        << cl.errors[0];
}

TEST(GameProfiles, FormatsFoldersAndHomesAreTheGames) {
    EXPECT_EQ(findGameProfile("ja")->format, BspFormat::Rbsp);
    EXPECT_STREQ(findGameProfile("sof2")->shaderDir, "shaders");
    EXPECT_EQ(findGameProfile("qfusion")->format, BspFormat::Fbsp);
    EXPECT_EQ(findGameProfile("et")->bspVersion, 47);
    EXPECT_EQ(findGameProfile("quakelive")->bspVersion, 47);
    EXPECT_EQ(findGameProfile("quake3")->bspVersion, 46);
    CommandLine cl = parseCommandLine(split("-game xonotic -fs_home /h -light m.bsp"));
    EXPECT_EQ(cl.common.game.gameDir, "data");
    ASSERT_EQ(cl.common.game.homePaths.size(), 1u);
    EXPECT_EQ(cl.common.game.homePaths[0], std::filesystem::path("/h/.xonotic"));
    cl = parseCommandLine(split("-game xonotic -fs_home /h -fs_homebase mine -light m.bsp"));
    EXPECT_EQ(cl.common.game.homePaths[0], std::filesystem::path("/h/mine"));
}

TEST(GameProfiles, LightDefaultsComeFromTheGame) {
    const LightOptions q3 = lightFor("-light");
    EXPECT_FALSE(q3.srgbLight || q3.srgbTextures || q3.srgbColors || q3.deluxe || q3.wolfLinear || q3.lightAngleHL);
    EXPECT_EQ(q3.nativeLightmapSize, 128);
    const LightOptions xon = lightFor("-game xonotic -light");
    EXPECT_TRUE(xon.srgbLight && xon.srgbTextures && xon.srgbColors);
    EXPECT_TRUE(xon.deluxe && xon.patchShadows && xon.noStyles);
    const LightOptions ten = lightFor("-game tenebrae -light");
    EXPECT_EQ(ten.lightmapSize, 512);
    EXPECT_EQ(ten.nativeLightmapSize, 512);
    EXPECT_FLOAT_EQ(ten.gamma, 2.0f);
    EXPECT_TRUE(lightFor("-game et -light").wolfLinear);
    EXPECT_FALSE(lightFor("-game etut -light").wolfLinear);
    const LightOptions etut = lightFor("-game etut -light");
    EXPECT_TRUE(etut.srgbLight);
    EXPECT_FALSE(etut.srgbTextures || etut.srgbColors);
    EXPECT_FLOAT_EQ(etut.gamma, 2.2f);
    const LightOptions qf = lightFor("-game qfusion -light");
    EXPECT_TRUE(qf.lightAngleHL);
    EXPECT_EQ(qf.nativeLightmapSize, 512);
    const LightOptions dp = lightFor("-game darkplaces -light");
    EXPECT_FLOAT_EQ(dp.exposure, 200.0f);
    EXPECT_FLOAT_EQ(dp.gridScale, 0.3f);
    EXPECT_FLOAT_EQ(dp.gridAmbientScale, 0.6f);
    EXPECT_EQ(lightFor("-game dq -light").deluxeMode, 1);
}

TEST(GameProfiles, AnOptionGivenOverridesTheGame) {
    EXPECT_FLOAT_EQ(lightFor("-game tenebrae -light -gamma 1.5").gamma, 1.5f);
    EXPECT_FALSE(lightFor("-game xonotic -light -nodeluxe").deluxe);
    EXPECT_FALSE(lightFor("-game qfusion -light -lightanglehl 0").lightAngleHL);
    EXPECT_TRUE(lightFor("-light -lightanglehl 1").lightAngleHL);
    EXPECT_EQ(lightFor("-game tenebrae -light -lightmapsize 128").lightmapSize, 128);
    // The -game may come after the stage's options too.
    EXPECT_FLOAT_EQ(lightFor("-light -gamma 1.5 -game tenebrae").gamma, 1.5f);
    // The grid scales multiply the game's.
    EXPECT_FLOAT_EQ(lightFor("-game darkplaces -light -gridscale 2").gridScale, 0.6f);
    EXPECT_FLOAT_EQ(lightFor("-game darkplaces -light -gridambientscale 0.5").gridAmbientScale, 0.3f);
    EXPECT_FLOAT_EQ(lightFor("-light -gridscale 2").gridScale, 2.0f);
}

TEST(GameProfiles, SrgbSwitchesFollowQ3map2sPrecedence) {
    auto flags = [](const std::string& line) {
        const LightOptions o = lightFor(line);
        return std::string(o.srgbLight ? "L" : "-") + (o.srgbTextures ? "T" : "-") + (o.srgbColors ? "C" : "-");
    };
    EXPECT_EQ(flags("-light"), "---");
    EXPECT_EQ(flags("-light -sRGB"), "LTC");
    EXPECT_EQ(flags("-light -sRGBtex"), "-T-");
    EXPECT_EQ(flags("-light -sRGBcolor"), "--C");
    EXPECT_EQ(flags("-light -sRGBlight"), "L--");
    EXPECT_EQ(flags("-game xonotic -light -nosRGBtex"), "L-C");
    EXPECT_EQ(flags("-game xonotic -light -nosRGBcolor -nosRGBlight"), "-T-");
    // -sRGB beats the single -no switches and -nosRGB beats everything,
    // whatever the order on the line.
    EXPECT_EQ(flags("-light -sRGB -nosRGBlight"), "LTC");
    EXPECT_EQ(flags("-light -nosRGBlight -sRGB"), "LTC");
    EXPECT_EQ(flags("-light -nosRGB -sRGB"), "---");
    EXPECT_EQ(flags("-light -sRGB -nosRGB"), "---");
    EXPECT_EQ(flags("-light -nosRGBtex -sRGBtex"), "---");
    EXPECT_EQ(flags("-light -sRGBtex -nosRGBtex"), "---");
}

TEST(GameProfiles, SrgbFormulasAreQ3map2s) {
    EXPECT_FLOAT_EQ(srgbToLinear(0.04045f), 0.04045f / 12.92f);
    EXPECT_NEAR(srgbToLinear(0.5f), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-6);
    EXPECT_NEAR(linearToSrgb(0.5f), 1.055 * std::pow(0.5, 1 / 2.4) - 0.055, 1e-6);
    EXPECT_FLOAT_EQ(linearToSrgb(0.003f), 0.003f * 12.92f);
    for (float v : {0.0f, 0.01f, 0.2f, 0.7f, 1.0f}) EXPECT_NEAR(linearToSrgb(srgbToLinear(v)), v, 1e-5) << v;
    // With sRGB lightmaps the -fast cut-off is one byte step of the encoded
    // output in linear light.
    LightOptions o = lightFor("-light -sRGBlight");
    EXPECT_NEAR(SourceSettings::from(o).falloffTolerance, srgbToLinear(1.0f / 255.0f) * 255.0f, 1e-6);
    EXPECT_NEAR(SourceSettings::from(o).falloffTolerance, 0.0774, 1e-3);
    EXPECT_FLOAT_EQ(SourceSettings::from(lightFor("-light")).falloffTolerance, 1.0f);
    EXPECT_TRUE(SourceSettings::from(lightFor("-light -sRGBcolor")).srgbColors);
    EXPECT_EQ(decodedColor(glm::vec3(0.5f), true), glm::vec3(srgbToLinear(0.5f)));
    EXPECT_EQ(decodedColor(glm::vec3(0.5f), false), glm::vec3(0.5f));
}

TEST(GameProfiles, HalfLambertIsValvesSquaredWrap) {
    EXPECT_FLOAT_EQ(halfLambert(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(halfLambert(0.5f), 0.5625f);  // (0.75)^2
    EXPECT_FLOAT_EQ(halfLambert(0.002f), (0.001f + 0.5f) * (0.001f + 0.5f));
    EXPECT_FLOAT_EQ(halfLambert(0.0005f), 0.0f);  // grazing: unlit, not wrapped
    EXPECT_FLOAT_EQ(halfLambert(-0.5f), 0.0f);
    EXPECT_FLOAT_EQ(halfLambert(1.0001f), 1.0f);
}

TEST(GameProfiles, DocsShowTheProfiles) {
    std::vector<uint8_t> doc = q3test::readFile(std::filesystem::path(Q3L_SOURCE_DIR) / "docs" / "games.md");
    EXPECT_EQ(std::string(doc.begin(), doc.end()), gameProfilesMarkdown())
        << "regenerate: build/bin/q3map2 -help games > docs/games.md";
}
