// Every declared setting and key does something: each command-line setting
// of each stage changes the options it parses into (and each one declared
// as accepted without effect changes nothing), and each map key changes
// what its stage reads: the world settings, the lights made from a light
// entity, both stages' surface settings, or the parsed shader.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "bsp.h"
#include "bsp/bsp_file.h"
#include "bsp_options.h"
#include "command_line.h"
#include "light_inputs.h"
#include "light_options.h"
#include "light_sources.h"
#include "map_keys.h"
#include "preview_options.h"
#include "shaders/shader_parser.h"
#include "support/test_support.h"
#include "surface_settings.h"
#include "world_settings.h"

using namespace q3;

namespace {

std::vector<std::string> words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// What every setting of the table reads back from `o`.
template <class O>
std::vector<std::string> shown(const std::vector<Setting<O>>& table, const O& o) {
    std::vector<std::string> out;
    for (const Setting<O>& s : table) out.push_back(s.show ? s.show(o) : "");
    return out;
}

// Values to give a setting: its example, else for a number one more than
// its default.
template <class O>
std::vector<std::string> exampleArgs(const Setting<O>& s) {
    if (s.example) return words(s.example);
    switch (s.kind) {
    case SettingKind::Flag:
    case SettingKind::OptionalNumber: return {};
    case SettingKind::TwoNumbers: return {"1", "2"};
    case SettingKind::Number: {
        const double v = parseNumber(s.defaultText()).value_or(0);
        return {numberText(v + 1)};
    }
    default: ADD_FAILURE() << s.options.front() << " takes words and declares no example"; return {"x"};
    }
}

// Applies `s` to `start` and says whether any setting reads back otherwise.
template <class O>
bool changes(const std::vector<Setting<O>>& table, const Setting<O>& s, O start) {
    const std::vector<std::string> before = shown(table, start);
    if (s.apply) {
        EXPECT_EQ(s.apply(start, exampleArgs(s)), "") << s.options.front();
    }
    return shown(table, start) != before;
}

// A switch back to a default (-q3, -nodeluxe) changes nothing from the
// defaults: it must change the options every other setting has changed.
template <class O>
void expectEverySettingActs(const std::vector<Setting<O>>& table) {
    ASSERT_FALSE(table.empty());
    for (const Setting<O>& s : table) {
        ASSERT_FALSE(s.options.empty());
        EXPECT_TRUE(*s.help && *s.group) << s.options.front();
        // Every other setting applied, in table order and in reverse (so a
        // pair of opposite switches ends each way once).
        O forward{}, backward{};
        for (const Setting<O>& t : table)
            if (&t != &s && t.apply && t.status == OptionStatus::Implemented) t.apply(forward, exampleArgs(t));
        for (auto t = table.rbegin(); t != table.rend(); ++t)
            if (&*t != &s && t->apply && t->status == OptionStatus::Implemented) t->apply(backward, exampleArgs(*t));
        const bool acts = changes(table, s, O{}) || changes(table, s, forward) || changes(table, s, backward);
        if (s.status == OptionStatus::Implemented) EXPECT_TRUE(acts) << s.options.front() << " changes nothing";
        else EXPECT_FALSE(acts) << s.options.front() << " is declared without effect but has one";
    }
}

}  // namespace

TEST(Settings, EveryLightSettingChangesTheParsedOptions) { expectEverySettingActs(lightSettings()); }
TEST(Settings, EveryBspSettingChangesTheParsedOptions) { expectEverySettingActs(bspSettings()); }
TEST(Settings, EveryPreviewSettingChangesTheParsedOptions) { expectEverySettingActs(previewSettings()); }
TEST(Settings, EveryCommonOptionChangesTheParsedOptions) { expectEverySettingActs(commonSettingsTable()); }

TEST(Settings, TheParserAppliesWhatTheTableDeclares) {
    // One table drives parsing: a setting's every spelling parses to what
    // applying it directly gives.
    CaptureLog log;
    for (const Setting<LightOptions>& s : lightSettings())
        for (const char* name : s.options) {
            std::vector<std::string> args = {name};
            for (const std::string& v : exampleArgs(s)) args.push_back(v);
            LightParseResult r = parseLightOptions(args, log);
            ASSERT_TRUE(r.errors.empty()) << name << ": " << r.errors.front();
            LightOptions direct;
            if (s.apply) s.apply(direct, exampleArgs(s));
            EXPECT_EQ(shown(lightSettings(), r.options), shown(lightSettings(), direct)) << name;
        }
}

namespace {

std::vector<const MapKey*> keysOf(KeyScope scope) {
    std::vector<const MapKey*> out;
    for (const MapKey* k : mapKeys())
        if (k->scope == scope) out.push_back(k);
    return out;
}

Entity entity(std::vector<std::pair<std::string, std::string>> pairs) {
    Entity e;
    e.pairs = std::move(pairs);
    return e;
}

}  // namespace

TEST(MapKeys, EveryWorldspawnKeyChangesTheWorldSettings) {
    std::vector<const MapKey*> keys = keysOf(KeyScope::World);
    keys.push_back(&kSampleSize);  // worldspawn's sample size and scale are world settings too
    keys.push_back(&kLightmapScale);
    for (const MapKey* k : keys)
        for (const char* name : k->names) {
            // _color colours the ambient and minimum light: it needs one.
            Entity world = entity({{"classname", "worldspawn"}});
            if (k == &kWorldColor) world.set("_ambient", "20");
            const WorldSettings plain = readWorldSettings({world});
            world.set(name, k->example);
            EXPECT_FALSE(readWorldSettings({world}) == plain) << name;
        }
}

TEST(MapKeys, EveryLightKeyChangesTheLightsMade) {
    // Keys that act only with others: the light's class and keys it needs.
    struct Context {
        std::string classname = "light";
        std::vector<std::pair<std::string, std::string>> keys;
    };
    const std::map<const MapKey*, Context> contexts = {
        {&kLightFade, {"light", {{"spawnflags", "1"}}}},
        {&kLightDeviance, {"light", {{"_samples", "4"}}}},
        {&kSpotRadius, {"light", {{"target", "t"}}}},
        {&kSpotSun, {"light", {{"target", "t"}}}},
        {&kZeroPercentDistance, {"light", {{"_fifty_percent_distance", "128"}}}},
        {&kHardFalloff, {"light", {{"_fifty_percent_distance", "128"}, {"_zero_percent_distance", "4096"}}}},
        {&kFalloffStart, {"light", {{"_falloff_end", "300"}}}},
        {&kConeExponent, {"light", {{"_cone", "45"}}}},
        {&kPitch, {"light_spot", {}}},
        {&kAngles, {"light_spot", {}}},
        {&kAngle, {"light_spot", {}}},
        {&kSunSpreadAngle, {"light_environment", {}}},
        {&kSourceAmbient, {"light_environment", {}}},
    };
    CaptureLog log;
    const SourceSettings opt;
    for (const MapKey* k : keysOf(KeyScope::Light))
        for (const char* name : k->names) {
            const auto found = contexts.find(k);
            const Context c = found == contexts.end() ? Context{} : found->second;
            std::vector<Entity> ents = {entity({{"classname", "worldspawn"}}),
                                        entity({{"classname", "info_null"}, {"targetname", "t"}, {"origin", "64 0 0"}})};
            Entity light = entity({{"classname", c.classname}, {"origin", "0 0 64"}});
            for (const auto& kv : c.keys) light.set(kv.first, kv.second);
            ents.push_back(light);
            const std::vector<Light> plain = createEntityLights(ents, opt, log);
            ents.back().set(name, k->example);
            const std::vector<Light> keyed = createEntityLights(ents, opt, log);
            EXPECT_TRUE(keyed != plain) << name << " on a " << c.classname;
        }
}

TEST(MapKeys, EveryShaderKeyChangesTheParsedShader) {
    CaptureLog log;
    auto parse = [&](const std::string& body) {
        std::vector<ShaderInfo> s = parseShaderScript("textures/test/x\n{\n" + body + "}\n", "test.shader", log);
        EXPECT_EQ(s.size(), 1u);
        ShaderInfo si = s.empty() ? ShaderInfo{} : s.front();
        si.keys.clear();  // every q3map_ key lands there; what matters is what is read
        si.line = 0;
        return si;
    };
    const ShaderInfo plain = parse("");
    for (const MapKey* k : keysOf(KeyScope::Shader))
        for (const char* name : k->names)
            EXPECT_FALSE(parse(std::string(name) + " " + k->example + "\n") == plain) << name;
    EXPECT_EQ(log.count(LogLevel::Warning), 0u);
}

namespace {

// A sealed room with a 32-unit func_door in it, compiled by the BSP stage;
// `worldKeys` and `doorKeys` are extra key lines.
std::string roomWithDoor(const std::string& worldKeys, const std::string& doorKeys) {
    auto box = [](int x0, int y0, int z0, int x1, int y1, int z1) {
        return format(
            "{\n( %d 0 0 ) ( %d 1 0 ) ( %d 0 1 ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
            "( %d 0 0 ) ( %d 0 1 ) ( %d 1 0 ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
            "( 0 %d 0 ) ( 0 %d 1 ) ( 1 %d 0 ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
            "( 0 %d 0 ) ( 1 %d 0 ) ( 0 %d 1 ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
            "( 0 0 %d ) ( 1 0 %d ) ( 0 1 %d ) test/wall 0 0 0 0.5 0.5 0 0 0\n"
            "( 0 0 %d ) ( 0 1 %d ) ( 1 0 %d ) test/wall 0 0 0 0.5 0.5 0 0 0\n}\n",
            x0, x0, x0, x1, x1, x1, y0, y0, y0, y1, y1, y1, z0, z0, z0, z1, z1, z1);
    };
    std::string s = "{\n\"classname\" \"worldspawn\"\n" + worldKeys;
    s += box(-272, -272, -16, -256, 272, 272) + box(256, -272, -16, 272, 272, 272) +
         box(-256, -272, -16, 256, -256, 272) + box(-256, 256, -16, 256, 272, 272) +
         box(-256, -256, -16, 256, 256, 0) + box(-256, -256, 256, 256, 256, 272) + "}\n";
    s += "{\n\"classname\" \"info_player_deathmatch\"\n\"origin\" \"0 0 32\"\n}\n";
    s += "{\n\"classname\" \"func_door\"\n" + doorKeys + box(0, 0, 0, 32, 32, 32) + "}\n";
    return s;
}

struct BothStages {
    std::string srf;                        // what the BSP stage wrote for the light stage
    std::vector<SurfaceSettings> settings;  // what the light stage reads without a .srf
};

BothStages compileAndRead(const std::string& mapText) {
    q3test::TempDir dir;
    const std::filesystem::path maps = dir.path() / "baseq3" / "maps";
    std::filesystem::create_directories(maps);
    q3test::writeFile(maps / "t.map", mapText);
    CaptureLog log;
    CommonOptions common;
    common.game.basePaths = {dir.path()};
    common.force = true;
    // The BSP stage writes sample sizes it knows: given one, every key that
    // bears on them must show in its .srf.
    BspOptions bspOptions;
    bspOptions.sampleSize = 16;
    BspStageResult r = compileMap(maps / "t.map", bspOptions, common, log);
    q3test::writeFile(maps / "t.bsp", serializeBsp(r.bsp));
    LightInputs in = loadLightInputs(maps / "t.bsp", common, log);
    return {r.srfText, resolveSurfaceSettings(in, LightOptions{}, log)};
}

}  // namespace

TEST(MapKeys, EveryEntityKeyChangesBothStagesSurfaceSettings) {
    const BothStages plain = compileAndRead(roomWithDoor("", ""));
    ASSERT_FALSE(plain.settings.empty());
    for (const MapKey* k : keysOf(KeyScope::Entity))
        for (const char* name : k->names) {
            const std::string line = format("\"%s\" \"%s\"\n", name, k->example);
            const BothStages keyed = compileAndRead(roomWithDoor("", line));
            EXPECT_TRUE(keyed.srf != plain.srf) << name << " on a brush entity, BSP stage";
            EXPECT_TRUE(keyed.settings != plain.settings) << name << " on a brush entity, light stage";
        }
    // Worldspawn's sample size and scale set the world's surfaces in both.
    for (const MapKey* k : {&kSampleSize, &kLightmapScale}) {
        const BothStages keyed = compileAndRead(roomWithDoor(format("\"%s\" \"%s\"\n", k->names[0], k->example), ""));
        EXPECT_TRUE(keyed.srf != plain.srf) << k->names[0] << " on worldspawn, BSP stage";
        EXPECT_TRUE(keyed.settings != plain.settings) << k->names[0] << " on worldspawn, light stage";
    }
}
