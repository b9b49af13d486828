#include "command_line.h"

#include "bsp_options.h"
#include "common/strings.h"

namespace q3 {

namespace {

const char* const kUpstreamStages[] = {
    "-bsp",    "-vis",    "-analyze", "-scale",   "-shift",    "-convert",
    "-exportents", "-minimap", "-pk3", "-repack", "-json", "-mergebsp", "-navmesh",
    "-onlyents", "-fakemap", "-bspinfo"};

// The common options (before or after the stage switch), declared once:
// the parser and -help come from this table.
using C = Setting<CommonState>;
using CArgs = C::Args;
using K = SettingKind;
const char* const kCommonGroup = "Common options";

C common(std::vector<const char*> names, SettingKind kind, const char* unit, const char* help,
         std::function<std::string(CommonState&, const CArgs&)> apply,
         std::function<std::string(const CommonState&)> show, OptionStatus status = OptionStatus::Implemented) {
    C c;
    c.group = kCommonGroup;
    c.options = std::move(names);
    c.kind = kind;
    c.unit = unit;
    c.help = help;
    c.apply = std::move(apply);
    c.show = std::move(show);
    c.status = status;
    return c;
}

// A repeatable path or name, appended to a list of the game settings.
template <class T>
C appended(const char* name, const char* help, std::vector<T> GameSettings::*list) {
    C c = common({name}, SettingKind::Word, "", help,
                 [list](CommonState& s, const CArgs& a) {
                     (s.common.game.*list).emplace_back(a[0]);
                     return std::string();
                 },
                 [list](const CommonState& s) {
                     std::string out;
                     for (const T& v : s.common.game.*list) {
                         if (!out.empty()) out += ' ';
                         out += std::string(v);
                     }
                     return out;
                 });
    c.example = "x";
    return c;
}

C ignoredCommon(const char* name, SettingKind kind, const char* help) {
    C c = common({name}, kind, "", help, nullptr, nullptr, OptionStatus::Ignored);
    c.defaultNote = kind == SettingKind::Flag ? "off" : "-";
    return c;
}

// Verbosity and worker threads.
void runtime(std::vector<C>& t) {
    t.push_back(common({"-v"}, K::Flag, "", "verbose output",
                       [](CommonState& s, const CArgs&) {
                           s.common.verbose = true;
                           return std::string();
                       },
                       [](const CommonState& s) { return std::string(s.common.verbose ? "on" : "off"); }));
    C threads = common({"-threads"}, K::Number, "threads", "worker threads (0: every core)",
                       [](CommonState& s, const CArgs& a) {
                           auto n = parseInteger(a[0]);
                           if (!n || *n < 0 || *n > 1024) return format("-threads: \"%s\" is not a thread count", a[0].c_str());
                           s.common.threads = int(*n);
                           return std::string();
                       },
                       [](const CommonState& s) { return numberText(s.common.threads); });
    threads.example = "2";
    t.push_back(threads);
}

// The game and the directories its files are read from.
void gameFiles(std::vector<C>& t) {
    C game = common({"-game"}, K::Word, "name",
                    "the game: its folders, BSP format and light defaults (docs/games.md; q3map2 -help games)",
                    [](CommonState& s, const CArgs& a) {
                        const GameProfile* g = findGameProfile(a[0]);
                        if (!g) return format("-game %s: not a game this q3map2 knows (%s)", a[0].c_str(), gameNames().c_str());
                        s.common.profile = g;
                        s.common.game.game = g->name;
                        s.common.game.gameDir = g->gameDir;
                        return std::string();
                    },
                    [](const CommonState& s) { return s.common.game.game; });
    game.example = "oa";
    t.push_back(game);
    t.push_back(appended("-fs_basepath", "game base directory (repeatable; later ones win)", &GameSettings::basePaths));
    t.push_back(appended("-fs_game", "mod directory over the base game (repeatable)", &GameSettings::fsGames));
    C baseGame = common({"-fs_basegame"}, K::Word, "folder", "base game directory (default from -game)",
                        [](CommonState& s, const CArgs& a) {
                            s.common.game.baseGame = a[0];
                            return std::string();
                        },
                        [](const CommonState& s) { return s.common.game.baseGame; });
    baseGame.defaultNote = "from -game";
    baseGame.example = "baseoa";
    t.push_back(baseGame);
    t.push_back(appended("-fs_homepath", "home directory, searched before base paths", &GameSettings::homePaths));
    C home = common({"-fs_home"}, K::Word, "folder", "home directory, with -fs_homebase below it",
                    [](CommonState& s, const CArgs& a) {
                        s.home = a[0];
                        return std::string();
                    },
                    [](const CommonState& s) { return s.home; });
    home.example = "/home/me";
    t.push_back(home);
    C homeBase = common({"-fs_homebase"}, K::Word, "folder", "folder under -fs_home (default: the game's home folder)",
                        [](CommonState& s, const CArgs& a) {
                            s.homeBase = a[0];
                            return std::string();
                        },
                        [](const CommonState& s) { return s.homeBase; });
    homeBase.example = ".openarena";
    t.push_back(homeBase);
    t.push_back(appended("-fs_pakpath", "extra directory of pk3 files (lowest priority)", &GameSettings::pakPaths));
    t.push_back(appended("-fs_forbiddenpath", "paths never read", &GameSettings::forbidden));
    t.push_back(ignoredCommon("-fs_nobasepath", K::Flag, "no base paths"));
    t.push_back(settings::flag(kCommonGroup, {"-fs_nohomepath"}, &CommonState::noHome, true, "no home path"));
    t.push_back(ignoredCommon("-fs_nomagicpath", K::Flag, "no guessed paths"));
}

// The editor's compile monitor, and rules of the compile itself.
void compileRules(std::vector<C>& t) {
    C connect = common({"-connect"}, K::Word, "host:port", "also stream the output to an editor's compile monitor",
                       [](CommonState& s, const CArgs& a) {
                           s.common.connect = a[0];
                           return std::string();
                       },
                       [](const CommonState& s) { return s.common.connect; });
    connect.example = "127.0.0.1:39000";
    t.push_back(connect);
    t.push_back(common({"-force"}, K::Flag, "",
                       "light even when the game's files seem missing; replace a read-only BSP",
                       [](CommonState& s, const CArgs&) {
                           s.common.force = true;
                           return std::string();
                       },
                       [](const CommonState& s) { return std::string(s.common.force ? "on" : "off"); }));
    t.push_back(common({"-subdivisions"}, K::Number, "factor", "patch tessellation quality multiplier",
                       [](CommonState& s, const CArgs& a) {
                           auto v = parseNumber(a[0]);
                           if (!v || *v <= 0) return format("-subdivisions: \"%s\" is not a positive number", a[0].c_str());
                           s.common.subdivisions = float(*v);
                           return std::string();
                       },
                       [](const CommonState& s) { return numberText(s.common.subdivisions); }));
    t.push_back(ignoredCommon("-maxmapdrawsurfs", K::Number, "drawsurface limit"));
    t.push_back(ignoredCommon("-nocmdline", K::Flag, "do not record the command line"));
    C order = common({"-shaderorder"}, K::Word, "list|alphabetical|engine",
                     "which definition of a shader defined twice wins: shaderlist.txt's files first, every file "
                     "alphabetically first-wins (q3map2 reading all), or the last file alphabetically (the engine's)",
                     [](CommonState& s, const CArgs& a) {
                         std::string o = toLower(a[0]);
                         if (o == "list" || o == "shaderlist") s.common.shaderOrder = ShaderOrder::ShaderList;
                         else if (o == "alphabetical") s.common.shaderOrder = ShaderOrder::Alphabetical;
                         else if (o == "engine") s.common.shaderOrder = ShaderOrder::Engine;
                         else return format("-shaderorder %s: list, alphabetical or engine", a[0].c_str());
                         return std::string();
                     },
                     [](const CommonState& s) {
                         return std::string(s.common.shaderOrder == ShaderOrder::ShaderList     ? "list"
                                            : s.common.shaderOrder == ShaderOrder::Alphabetical ? "alphabetical"
                                                                                                : "engine");
                     });
    order.example = "engine";
    t.push_back(order);
}

std::vector<C> buildCommonTable() {
    std::vector<C> t;
    for (auto part : {runtime, gameFiles, compileRules}) part(t);
    return t;
}

}  // namespace

const std::vector<Setting<CommonState>>& commonSettingsTable() {
    static const std::vector<C> table = buildCommonTable();
    return table;
}

namespace {

const C* commonSpec(const std::string& a) { return findSetting(commonSettingsTable(), a); }

}  // namespace

std::string nearestCommonOption(const std::string& arg) {
    std::string best;
    size_t bestD = 3;
    auto consider = [&](const char* name) {
        size_t d = editDistance(toLower(arg), name);
        if (d < bestD) {
            bestD = d;
            best = name;
        }
    };
    for (const C& c : commonSettingsTable()) consider(c.options.front());
    for (const char* s : kUpstreamStages) consider(s);
    for (const char* s : {"-light", "-info", "-help", "-fixaas", "-preview", "-ssbump", "-version"}) consider(s);
    return best;
}

bool isUpstreamStage(const std::string& arg) {
    for (const char* s : kUpstreamStages)
        if (iequals(arg, s)) return true;
    return false;
}

namespace {

struct StageSwitch {
    std::vector<const char*> names;
    Stage stage;
    const char* name;
};

const StageSwitch kStages[] = {
    {{"-light"}, Stage::Light, "-light"},       {{"-info"}, Stage::Info, "-info"},
    {{"-help", "--help", "-h"}, Stage::Help, "-help"}, {{"-fixaas"}, Stage::FixAas, "-fixaas"},
    {{"-preview"}, Stage::Preview, "-preview"}, {{"-ssbump"}, Stage::Ssbump, "-ssbump"},
    {{"-export"}, Stage::Export, "-export"},    {{"-import"}, Stage::Import, "-import"},
    {{"-version", "--version"}, Stage::Version, ""},
};

// Before any stage: a stage switch, a -bsp option (q3map2 with no switch
// compiles, its options first) or an upstream stage. False when `a` is none.
bool takeStageSwitch(const std::string& a, CommandLine& cl) {
    for (const StageSwitch& s : kStages)
        for (const char* n : s.names)
            if (iequals(a, n)) {
                cl.stage = s.stage;
                cl.stageName = s.name;
                return true;
            }
    if (isBspOption(a)) {
        cl.stage = Stage::Upstream;
        cl.stageName = "-bsp";
        cl.stageArgs.push_back(a);
        return true;
    }
    if (isUpstreamStage(a)) {
        cl.stage = Stage::Upstream;
        cl.stageName = toLower(a);
        return true;
    }
    return false;
}

// A common option at args[i] (its values consumed); false when it is none.
// "-fast", "-v -v" and friends belong to stages: a common name is taken only
// when it is not a stage option with the same name.
bool takeCommonOption(const std::vector<std::string>& args, size_t& i, CommandLine& cl, CommonState& state) {
    const std::string& a = args[i];
    const C* cs = commonSpec(a);
    if (!cs || (cl.stage == Stage::Upstream && iequals(a, "-v"))) return false;
    const size_t count = size_t(cs->argumentCount());
    if (i + count >= args.size() && count > 0) {
        cl.errors.push_back(format("option %s needs an argument", a.c_str()));
        i = args.size();
        return true;
    }
    const std::vector<std::string> values(args.begin() + long(i) + 1, args.begin() + long(i + count) + 1);
    i += count;
    if (cs->status == OptionStatus::Ignored)
        cl.notes.push_back(a + (values.empty() ? "" : " " + values[0]) + ": accepted, no effect on the light stage");
    else if (std::string e = cs->apply(state, values); !e.empty())
        cl.errors.push_back(e);
    return true;
}

// A word that is neither a stage switch nor a common option.
void takeStageWord(const std::string& a, CommandLine& cl) {
    if (cl.stage == Stage::None && !a.empty() && a[0] == '-') {
        std::string near = nearestCommonOption(a);
        cl.errors.push_back(format("unknown option \"%s\" before the stage switch%s (try -help)", a.c_str(),
                                   near.empty() ? "" : format("; did you mean %s?", near.c_str()).c_str()));
        return;
    }
    if (cl.stage == Stage::None) {
        // A bare file with no stage: q3map2 compiles it (-bsp).
        cl.stage = Stage::Upstream;
        cl.stageName = "-bsp";
        cl.files.push_back(a);
        return;
    }
    // The light, help, bsp, preview and ssbump stages split their own words
    // (options with values, then the files); the others take files only.
    const bool ownWords = cl.stage == Stage::Light || cl.stage == Stage::Help || cl.stage == Stage::Upstream ||
                          cl.stage == Stage::Preview || cl.stage == Stage::Ssbump;
    if (ownWords || (!a.empty() && a[0] == '-')) cl.stageArgs.push_back(a);
    else cl.files.push_back(a);
}

}  // namespace

CommandLine parseCommandLine(const std::vector<std::string>& args) {
    CommandLine cl;
    CommonState state;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (cl.stage == Stage::None && takeStageSwitch(a, cl)) continue;
        if (takeCommonOption(args, i, cl, state)) continue;
        takeStageWord(a, cl);
    }
    // The light stage's last argument is the map; the rest are its options
    // (some of which take values, so only the stage can split them).
    if ((cl.stage == Stage::Light || cl.stage == Stage::Upstream) && !cl.stageArgs.empty() &&
        cl.stageArgs.back()[0] != '-') {
        cl.files.push_back(cl.stageArgs.back());
        cl.stageArgs.pop_back();
    }
    cl.common = state.common;
    const std::string homeBase = state.homeBase.empty() ? cl.common.profile->homeDir : state.homeBase;
    if (!state.home.empty() && !state.noHome)
        cl.common.game.homePaths.emplace_back(std::filesystem::path(state.home) / homeBase);
    return cl;
}

std::string mainHelp() {
    return "Usage: q3map2 [common options] -light [light options] <map.bsp|map.map>\n"
           "       q3map2 [common options] -bsp [bsp options] <map.map>\n"
           "       q3map2 [common options] -info <map.bsp> [more.bsp ...]\n"
           "       q3map2 -fixaas <map.bsp>   (bot .aas files beside it take its new checksum)\n"
           "       q3map2 [common options] -export <map.bsp>   (lightmap pages to maps/<map>/lightmap_NNNN.tga)\n"
           "       q3map2 [common options] -import <map.bsp>   (the edited pages back into the BSP)\n"
           "       q3map2 [common options] -preview [preview options] <map.bsp> <out.png>\n"
           "       q3map2 [-threads N] -ssbump [options] <height.tga> <out.tga>   (self-shadowed bump map)\n"
           "       q3map2 -help [light|bsp|preview|ssbump|games]\n"
           "\n"
           "This q3map2 implements the light stage, -info, and a simple -bsp for small\n"
           "maps (no vis, fog, meta surfaces; see -help bsp). Other stages (-vis,\n"
           "-convert, ...), and -bsp too when Q3MAP2_UPSTREAM is set, are handed to the\n"
           "upstream q3map2 that environment variable names, with the same arguments.\n"
           "\n"
           "Games (-game; q3map2 -help games shows their defaults): " + gameNames() + "\n"
           "\n" + settingsHelp(commonSettingsTable()).substr(1);
}

std::vector<std::string> recordedStageOptions(const std::string& cmdline, const std::string& stage,
                                              const std::vector<std::string>& drop) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= cmdline.size()) {
        size_t end = cmdline.find(';', start);
        if (end == std::string::npos) end = cmdline.size();
        std::vector<std::string> words = splitWhitespace(cmdline.substr(start, end - start));
        if (!words.empty() && iequals(words[0], stage)) {
            for (size_t i = 1; i < words.size(); ++i) {
                bool dropped = false;
                for (const std::string& d : drop) dropped |= iequals(words[i], d);
                if (dropped) {
                    while (i + 1 < words.size() && parseNumber(words[i + 1])) ++i;
                    continue;
                }
                out.push_back(words[i]);
            }
            return out;
        }
        start = end + 1;
    }
    return out;
}

void recordCommandLine(Entity& world, const std::string& stage, const std::vector<std::string>& args) {
    std::string record = world.value("_q3map2_cmdline");
    if (!record.empty()) record += "; ";
    record += stage;
    for (const std::string& a : args) {
        record += ' ';
        for (char c : a)
            if (c != '\\' && c != '"' && c != ';' && static_cast<unsigned char>(c) >= ' ') record += c;
    }
    world.set("_q3map2_cmdline", record);
    world.set("_q3map2_version", kToolVersion);
}

}  // namespace q3
