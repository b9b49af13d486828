// Shader script parsing and the library's file order rules.
#include <gtest/gtest.h>

#include "shaders/shader_library.h"
#include "shaders/shader_directives.h"
#include "shaders/shader_parser.h"
#include "support/test_support.h"

using namespace q3;

namespace {

const char* kScript = R"(// test shaders
textures/test/sky
{
	qer_editorimage textures/test/sky_ed.tga
	surfaceparm sky
	surfaceparm noimpact
	surfaceparm nolightmap
	q3map_sun 1 0.9 0.8 120 45 60
	q3map_sunExt 0.5 0.5 1 80 200 30 2.5 16
	q3map_skyLight 90 3
	skyparms env/test - -
}

textures/test/lamp
{
	q3map_surfacelight 2500
	q3map_lightRGB 1 0.5 0.25
	q3map_lightSubdivide 64
	q3map_backsplash 7 12
	q3map_lightImage textures/test/lamp_glow.tga
	surfaceparm nomarks
	{
		map $lightmap
	}
	{
		map textures/test/lamp.tga
		blendFunc GL_DST_COLOR GL_ZERO
	}
}

textures/test/grate
{
	surfaceparm alphashadow
	surfaceparm trans
	surfaceparm LightFilter
	q3map_lightmapAxis z
	q3map_lightmapSampleSize 4
	q3map_lightmapSampleOffset 2.5
	q3map_lightmapBrightness 1.5
	q3map_lightmapFilterRadius 2 8
	q3map_vertexScale 0.5
	q3map_noVertexLight
	q3map_forceSunlight
	q3map_bounceScale 1.75
	q3map_nodirty
	q3map_shadeAngle 120
	q3map_patchShadows
	q3map_normalImage textures/test/grate_n.tga
	q3map_tcGen ivector ( 256 0 0 ) ( 0 256 0 )
	{
		animMap 10 textures/test/grate1.tga textures/test/grate2.tga
	}
}

textures/test/bumped
{
	{
		map textures/test/bumped_d.tga
	}
	{
		stage normalmap
		map textures/test/bumped_local.png
	}
}
)";

}  // namespace

TEST(ShaderParser, ReadsEveryLightingKey) {
    CaptureLog log;
    auto shaders = parseShaderScript(kScript, "scripts/test.shader", log);
    EXPECT_EQ(log.count(LogLevel::Warning), 0u) << (log.entries.empty() ? "" : log.entries[0].text);
    ASSERT_EQ(shaders.size(), 4u);

    const ShaderInfo& sky = shaders[0];
    EXPECT_EQ(sky.name, "textures/test/sky");
    EXPECT_EQ(sky.line, 3);
    EXPECT_TRUE(sky.has(ParmSky) && sky.has(ParmNoImpact) && sky.has(ParmNoLightmap));
    ASSERT_EQ(sky.suns.size(), 2u);
    EXPECT_FLOAT_EQ(sky.suns[0].intensity, 120);
    EXPECT_FLOAT_EQ(sky.suns[0].yawDegrees, 45);
    EXPECT_FLOAT_EQ(sky.suns[0].elevationDegrees, 60);
    EXPECT_FLOAT_EQ(sky.suns[0].color[2], 0.8f);
    EXPECT_FLOAT_EQ(sky.suns[1].devianceDegrees, 2.5f);
    EXPECT_EQ(sky.suns[1].samples, 16);
    ASSERT_EQ(sky.skyLights.size(), 1u);
    EXPECT_FLOAT_EQ(sky.skyLights[0].value, 90);
    EXPECT_EQ(sky.skyLights[0].iterations, 3);
    EXPECT_EQ(sky.skyParms.front(), "env/test");
    EXPECT_EQ(sky.colorImageCandidates().front(), "textures/test/sky_ed.tga");

    const ShaderInfo& lamp = shaders[1];
    EXPECT_FLOAT_EQ(lamp.surfaceLight, 2500);
    ASSERT_TRUE(lamp.lightRGB.has_value());
    EXPECT_FLOAT_EQ((*lamp.lightRGB)[1], 0.5f);
    EXPECT_FLOAT_EQ(lamp.lightSubdivide, 64);
    EXPECT_FLOAT_EQ(lamp.backsplashPercent.value_or(0), 7);
    EXPECT_FLOAT_EQ(lamp.backsplashDistance.value_or(0), 12);
    ASSERT_EQ(lamp.stages.size(), 2u);
    EXPECT_TRUE(lamp.stages[0].lightmapStage);
    EXPECT_EQ(lamp.stages[1].map, "textures/test/lamp.tga");
    std::vector<std::string> want = {"textures/test/lamp_glow.tga", "textures/test/lamp.tga", "textures/test/lamp"};
    EXPECT_EQ(lamp.colorImageCandidates(), want);

    const ShaderInfo& g = shaders[2];
    EXPECT_TRUE(g.has(ParmAlphaShadow) && g.has(ParmTrans) && g.has(ParmLightFilter));
    ASSERT_TRUE(g.lightmapAxis.has_value());
    EXPECT_EQ((*g.lightmapAxis)[2], 1);
    EXPECT_EQ(g.lightmapSampleSize, 4);
    EXPECT_FLOAT_EQ(g.lightmapSampleOffset, 2.5f);
    EXPECT_FLOAT_EQ(g.lightmapBrightness, 1.5f);
    EXPECT_FLOAT_EQ(g.lightmapFilterRadius.value_or(0), 2);
    EXPECT_FLOAT_EQ(g.lightFilterRadius.value_or(0), 8);
    EXPECT_FLOAT_EQ(g.vertexScale, 0.5f);
    EXPECT_TRUE(g.noVertexLight && g.forceSunlight && g.noDirty && g.patchShadows);
    EXPECT_FLOAT_EQ(g.bounceScale.value_or(0), 1.75f);
    EXPECT_FLOAT_EQ(g.shadeAngleDegrees.value_or(0), 120);
    EXPECT_EQ(g.normalMapPath(), "textures/test/grate_n.tga");
    EXPECT_EQ(g.stages[0].map, "textures/test/grate1.tga");
    EXPECT_EQ(g.keys.count("q3map_tcgen"), 1u);

    EXPECT_EQ(shaders[3].normalMapPath(), "textures/test/bumped_local.png");
    EXPECT_EQ(shaders[3].colorImageCandidates().front(), "textures/test/bumped_d.tga");
}

// What the engine draws a stage with: its colour source, alpha test, texture
// coordinate source, wrapping and blend, as the preview renderer reads them.
// The parser dispatches through the directive table: each spelling of each
// directive, given its example, changes what the shader reads as.
TEST(ShaderParser, EveryDeclaredDirectiveSetsSomething) {
    CaptureLog log;
    auto parse = [&](const std::string& body) {
        std::vector<ShaderInfo> s = parseShaderScript("textures/test/x\n{\n" + body + "}\n", "t.shader", log);
        EXPECT_EQ(s.size(), 1u);
        ShaderInfo si = s.empty() ? ShaderInfo{} : s.front();
        si.keys.clear();  // every q3map_ key is kept there as written
        return si;
    };
    const ShaderInfo plain = parse("");
    ASSERT_GT(shaderDirectives().size(), 30u);
    for (const ShaderDirective& d : shaderDirectives())
        for (const char* name : d.names) {
            EXPECT_EQ(findShaderDirective(name), &d) << name;
            EXPECT_FALSE(parse(std::string(name) + " " + d.example + "\n") == plain) << name << " " << d.example;
        }
    EXPECT_EQ(log.count(LogLevel::Warning), 0u);
    EXPECT_EQ(findShaderDirective("q3map_nosuchthing"), nullptr);
}

TEST(ShaderParser, ReadsHowEachStageIsDrawn) {
    const char* script = R"(textures/test/window
{
	nopicmip
	{
		clampMap textures/test/window.tga
		alphaFunc GE128
		rgbGen Vertex
	}
	{
		map $lightmap
		rgbGen identity
		blendFunc GL_DST_COLOR GL_ZERO
	}
	{
		map textures/test/env.tga
		tcGen environment
		blendFunc add
		rgbGen const ( 0.5 0.25 1 )
	}
}
)";
    CaptureLog log;
    auto shaders = parseShaderScript(script, "scripts/window.shader", log);
    ASSERT_EQ(shaders.size(), 1u);
    const ShaderInfo& si = shaders[0];
    EXPECT_TRUE(si.noPicmip);
    EXPECT_FALSE(si.noMipmaps);
    ASSERT_EQ(si.stages.size(), 3u);
    EXPECT_EQ(si.stages[0].map, "textures/test/window.tga");
    EXPECT_TRUE(si.stages[0].clampMap);
    EXPECT_EQ(si.stages[0].alphaFunc, "ge128");
    EXPECT_EQ(si.stages[0].rgbGen, std::vector<std::string>{"vertex"});
    EXPECT_TRUE(si.stages[1].lightmapStage);
    EXPECT_FALSE(si.stages[1].clampMap);
    EXPECT_EQ(si.stages[1].blendFunc, "gl_dst_color gl_zero");
    EXPECT_EQ(si.stages[1].rgbGen, std::vector<std::string>{"identity"});
    EXPECT_EQ(si.stages[2].tcGen, "environment");
    EXPECT_EQ(si.stages[2].blendFunc, "add");
    EXPECT_EQ(si.stages[2].rgbGen, (std::vector<std::string>{"const", "(", "0.5", "0.25", "1", ")"}));
}

// A lone CR is white space, not a line end, to q3map2 and to the engine.
// q3map2 ignores what follows a directive's arguments or a stage's closing
// brace on the same line; the engine reads on. OpenArena's
// textures/cosmo_sfx/dm17_jpad is written this way: its surface light is
// never read, and q3map2 sees one stage where the engine draws three.
TEST(ShaderParser, ALoneCarriageReturnDoesNotEndALineAndQ3map2IgnoresTheRestOfALine) {
    const char* script =
        "textures/test/jpad\r\n{\n"
        "\tsurfaceparm nomarks\n"
        "\tsurfaceparm metalsteps\r    q3map_surfacelight 15000\n"
        "\t{\r\t\tclampmap textures/sfx/jc2.jpg\r\t\trgbGen wave square .5 .5 .25 1.5\n"
        "\t}\r    {\n"
        "\t\tmap textures/test/pad.tga\n"
        "\t\tblendfunc blend\n"
        "\t\trgbGen identity\r\t}\r\t{\r\t\tmap $lightmap \r\t\tblendfunc gl_dst_color gl_zero\r\t}\n"
        "}\n"
        "textures/test/lamp\r{\r\tq3map_surfacelight 500\n\tq3map_lightRGB 1 0.5 0.25\n}\n";
    CaptureLog log;
    auto shaders = parseShaderScript(script, "scripts/cr.shader", log);
    ASSERT_EQ(shaders.size(), 2u);
    const ShaderInfo& pad = shaders[0];
    EXPECT_EQ(pad.name, "textures/test/jpad");
    EXPECT_TRUE(pad.has(ParmMetalSteps));
    EXPECT_TRUE(pad.has(ParmNoMarks));
    EXPECT_EQ(pad.surfaceLight, 0.0f) << "q3map_surfacelight shares a line with surfaceparm";
    // The stages the engine draws: the CRs separate the stage keywords.
    ASSERT_EQ(pad.stages.size(), 3u);
    EXPECT_EQ(pad.stages[0].map, "textures/sfx/jc2.jpg");
    EXPECT_TRUE(pad.stages[0].clampMap);
    EXPECT_EQ(pad.stages[0].rgbGen, (std::vector<std::string>{"wave", "square", ".5", ".5", ".25", "1.5"}));
    EXPECT_EQ(pad.stages[1].map, "textures/test/pad.tga");
    EXPECT_EQ(pad.stages[1].blendFunc, "blend");
    EXPECT_TRUE(pad.stages[2].lightmapStage);
    EXPECT_EQ(pad.stages[2].blendFunc, "gl_dst_color gl_zero");
    // A shader whose name line ends in a lone CR still parses.
    EXPECT_EQ(shaders[1].name, "textures/test/lamp");
    EXPECT_EQ(shaders[1].surfaceLight, 500.0f);
    ASSERT_TRUE(shaders[1].lightRGB.has_value());
    EXPECT_EQ((*shaders[1].lightRGB)[1], 0.5f);
    EXPECT_EQ(log.count(LogLevel::Warning), 0u);
}

TEST(ShaderParser, MalformedScriptsWarnWithFileAndLineAndContinue) {
    CaptureLog log;
    auto shaders = parseShaderScript("textures/a/one\n{\n q3map_surfacelight lots\n}\n"
                                     "textures/a/two\n q3map_sun 1 1 1\n"
                                     "textures/a/three\n{\n surfaceparm\n}\n"
                                     "}\n"
                                     "textures/a/four\n{\n {\n map x.tga\n",
                                     "scripts/bad.shader", log);
    EXPECT_TRUE(log.contains("scripts/bad.shader:3: q3map_surfacelight: \"lots\" is not a number"));
    EXPECT_TRUE(log.contains("scripts/bad.shader:6: expected '{' after shader name \"textures/a/two\""));
    EXPECT_TRUE(log.contains("scripts/bad.shader:9: surfaceparm without a name"));
    EXPECT_TRUE(log.contains("scripts/bad.shader:11: unexpected '}' outside a shader"));
    EXPECT_TRUE(log.contains("shader \"textures/a/four\" is not closed"));
    ASSERT_GE(shaders.size(), 3u);
    EXPECT_EQ(shaders[0].name, "textures/a/one");
    EXPECT_EQ(shaders[1].name, "textures/a/three");
    EXPECT_EQ(shaders.back().name, "textures/a/four");
}

TEST(ShaderLibrary, ShaderlistOrderDecidesDuplicatesAndUnlistedFilesAreRead) {
    q3test::TempDir t;
    q3test::writeFile(t / "b/baseq3/scripts/aaa.shader", std::string("textures/x/dup\n{\nq3map_surfacelight 1\n}\n"));
    q3test::writeFile(t / "b/baseq3/scripts/zzz.shader", std::string("textures/x/dup\n{\nq3map_surfacelight 2\n}\n"));
    q3test::writeFile(t / "b/baseq3/scripts/unlisted.shader", std::string("textures/x/extra\n{\n}\n"));
    q3test::writeFile(t / "b/baseq3/scripts/shaderlist.txt", std::string("zzz\naaa\n"));
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "b"}, {"baseq3"}, {}}, log);
    ShaderLibrary lib = ShaderLibrary::load(vfs, log);
    EXPECT_EQ(lib.fileCount(), 3u);
    ASSERT_NE(lib.find("textures/x/dup"), nullptr);
    EXPECT_FLOAT_EQ(lib.find("textures/x/dup")->surfaceLight, 2);  // zzz is listed first
    EXPECT_EQ(lib.duplicateCount(), 1u);
    EXPECT_NE(lib.find("TEXTURES/X/EXTRA"), nullptr);
    ShaderInfo implicit = lib.resolve("textures/x/plain.tga");
    EXPECT_FALSE(implicit.fromScript);
    EXPECT_EQ(implicit.colorImageCandidates().front(), "textures/x/plain");
}

TEST(ShaderLibraryCorpus, LoadsOpenArenaScripts) {
    SKIP_WITHOUT_CORPUS();
    CaptureLog log;
    Vfs vfs = Vfs::mount({{q3test::openArenaBasePath()}, {"baseoa"}, {}}, log);
    ShaderLibrary lib = ShaderLibrary::load(vfs, log);
    EXPECT_GE(lib.fileCount(), 100u);
    EXPECT_GE(lib.size(), 1900u);
    // The one real malformed line in the shipped scripts is reported, not fatal.
    EXPECT_TRUE(log.contains("clown2.shader:168"));
    EXPECT_LE(log.count(LogLevel::Warning), 3u);
}

TEST(ShaderLibrary, TheShaderOrderDecidesWhichDuplicateWinsAndConflictingLightIsListed) {
    q3test::TempDir t;
    q3test::writeFile(t / "b/baseq3/scripts/base_light.shader",
                      std::string("textures/x/lamp\n{\nq3map_surfacelight 10000\n}\ntextures/x/same\n{\n}\n"));
    q3test::writeFile(t / "b/baseq3/scripts/oalite.shader",
                      std::string("textures/x/lamp\n{\nq3map_surfacelight 1000\n}\ntextures/x/same\n{\n}\n"));
    q3test::writeFile(t / "b/baseq3/scripts/shaderlist.txt", std::string("oalite\n"));
    CaptureLog log;
    Vfs vfs = Vfs::mount({{t / "b"}, {"baseq3"}, {}}, log);
    // The list names oalite only: its definition is read first.
    ShaderLibrary list = ShaderLibrary::load(vfs, log, ShaderOrder::ShaderList);
    EXPECT_FLOAT_EQ(list.find("textures/x/lamp")->surfaceLight, 1000);
    // Every file alphabetically, first wins: base_light.
    ShaderLibrary alpha = ShaderLibrary::load(vfs, log, ShaderOrder::Alphabetical);
    EXPECT_FLOAT_EQ(alpha.find("textures/x/lamp")->surfaceLight, 10000);
    // The engine: the file last in alphabetical order wins: oalite.
    ShaderLibrary engine = ShaderLibrary::load(vfs, log, ShaderOrder::Engine);
    EXPECT_FLOAT_EQ(engine.find("textures/x/lamp")->surfaceLight, 1000);
    // The lamp's definitions disagree on light and are listed, the one used first; the
    // other duplicate agrees and is not.
    const auto* c = alpha.lightConflict("textures/x/lamp");
    ASSERT_NE(c, nullptr);
    ASSERT_EQ(c->size(), 2u);
    EXPECT_NE((*c)[0].find("base_light.shader:"), std::string::npos) << (*c)[0];
    EXPECT_NE((*c)[1].find("oalite.shader:"), std::string::npos) << (*c)[1];
    EXPECT_NE((*c)[0].find(" surfacelight 10000"), std::string::npos) << (*c)[0];
    EXPECT_NE((*c)[1].find(" surfacelight 1000"), std::string::npos) << (*c)[1];
    EXPECT_EQ(alpha.lightConflict("textures/x/same"), nullptr);
    EXPECT_EQ(alpha.duplicateCount(), 2u);
}
