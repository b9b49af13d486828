#include "command_line.h"

#include "bsp_options.h"
#include "common/strings.h"

namespace q3 {

namespace {

const char* const kUpstreamStages[] = {
    "-bsp",    "-vis",    "-analyze", "-scale",   "-shift",    "-convert", "-export", "-import",
    "-exportents", "-minimap", "-pk3", "-repack", "-json", "-mergebsp", "-navmesh",
    "-onlyents", "-fakemap", "-bspinfo"};

// Options that may precede or follow the stage switch: name and argument count.
struct CommonSpec {
    const char* name;
    int args;
};
const CommonSpec kCommon[] = {
    {"-v", 0},          {"-threads", 1},      {"-game", 1},         {"-fs_basepath", 1},
    {"-fs_game", 1},    {"-fs_basegame", 1},  {"-fs_homepath", 1},  {"-fs_home", 1},
    {"-fs_homebase", 1}, {"-fs_pakpath", 1},  {"-fs_forbiddenpath", 1}, {"-fs_nobasepath", 0},
    {"-fs_nohomepath", 0}, {"-fs_nomagicpath", 0}, {"-connect", 1}, {"-force", 0},
    {"-subdivisions", 1}, {"-maxmapdrawsurfs", 1}, {"-nocmdline", 0}, {"-shaderorder", 1},
};

const CommonSpec* commonSpec(const std::string& a) {
    for (const CommonSpec& c : kCommon)
        if (iequals(a, c.name)) return &c;
    return nullptr;
}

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
    for (const CommonSpec& c : kCommon) consider(c.name);
    for (const char* s : kUpstreamStages) consider(s);
    for (const char* s : {"-light", "-info", "-help", "-fixaas", "-preview", "-ssbump", "-version"}) consider(s);
    return best;
}

bool isUpstreamStage(const std::string& arg) {
    for (const char* s : kUpstreamStages)
        if (iequals(arg, s)) return true;
    return false;
}

CommandLine parseCommandLine(const std::vector<std::string>& args) {
    CommandLine cl;
    std::string home, homeBase = ".q3a";
    bool noHome = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (cl.stage == Stage::None) {
            if (iequals(a, "-light")) {
                cl.stage = Stage::Light;
                cl.stageName = "-light";
                continue;
            }
            if (iequals(a, "-info")) {
                cl.stage = Stage::Info;
                cl.stageName = "-info";
                continue;
            }
            if (iequals(a, "-help") || iequals(a, "--help") || iequals(a, "-h")) {
                cl.stage = Stage::Help;
                cl.stageName = "-help";
                continue;
            }
            if (iequals(a, "-fixaas")) {
                cl.stage = Stage::FixAas;
                cl.stageName = "-fixaas";
                continue;
            }
            if (iequals(a, "-preview")) {
                cl.stage = Stage::Preview;
                cl.stageName = "-preview";
                continue;
            }
            if (iequals(a, "-ssbump")) {
                cl.stage = Stage::Ssbump;
                cl.stageName = "-ssbump";
                continue;
            }
            if (iequals(a, "-version") || iequals(a, "--version")) {
                cl.stage = Stage::Version;
                continue;
            }
            if (isBspOption(a)) {
                // q3map2 with no stage switch compiles: its options may come first.
                cl.stage = Stage::Upstream;
                cl.stageName = "-bsp";
                cl.stageArgs.push_back(a);
                continue;
            }
            if (isUpstreamStage(a)) {
                cl.stage = Stage::Upstream;
                cl.stageName = toLower(a);
                continue;
            }
        }
        const CommonSpec* cs = commonSpec(a);
        // "-fast", "-v -v" and friends belong to stages; common names are
        // taken only when they are not a stage option with the same name.
        if (cs && !(cl.stage == Stage::Upstream && iequals(a, "-v"))) {
            if (i + size_t(cs->args) >= args.size() && cs->args > 0) {
                cl.errors.push_back(format("option %s needs an argument", a.c_str()));
                break;
            }
            std::string v = cs->args > 0 ? args[i + 1] : "";
            i += size_t(cs->args);
            std::string n = toLower(a);
            if (n == "-v") cl.common.verbose = true;
            else if (n == "-threads") {
                auto t = parseInteger(v);
                if (!t || *t < 0 || *t > 1024) cl.errors.push_back(format("-threads: \"%s\" is not a thread count", v.c_str()));
                else cl.common.threads = int(*t);
            } else if (n == "-game") {
                cl.common.game.game = v;
                if (!baseGameFor(v))
                    cl.errors.push_back(format("-game %s: not a game this q3map2 knows (quake3, oa, quakelive, "
                                               "tremulous, wolf, et, xonotic, nexuiz, unvanquished, reaction)",
                                               v.c_str()));
            }
            else if (n == "-fs_basepath") cl.common.game.basePaths.emplace_back(v);
            else if (n == "-fs_game") cl.common.game.fsGames.push_back(v);
            else if (n == "-fs_basegame") cl.common.game.baseGame = v;
            else if (n == "-fs_homepath") cl.common.game.homePaths.emplace_back(v);
            else if (n == "-fs_home") home = v;
            else if (n == "-fs_homebase") homeBase = v;
            else if (n == "-fs_pakpath") cl.common.game.pakPaths.emplace_back(v);
            else if (n == "-fs_forbiddenpath") cl.common.game.forbidden.push_back(v);
            else if (n == "-fs_nohomepath") noHome = true;
            else if (n == "-connect") cl.common.connect = v;
            else if (n == "-shaderorder") {
                std::string o = toLower(v);
                if (o == "list" || o == "shaderlist") cl.common.shaderOrder = ShaderOrder::ShaderList;
                else if (o == "alphabetical") cl.common.shaderOrder = ShaderOrder::Alphabetical;
                else if (o == "engine") cl.common.shaderOrder = ShaderOrder::Engine;
                else cl.errors.push_back(format("-shaderorder %s: list, alphabetical or engine", v.c_str()));
            }
            else if (n == "-force") cl.common.force = true;
            else if (n == "-subdivisions") {
                auto s = parseNumber(v);
                if (!s || *s <= 0) cl.errors.push_back(format("-subdivisions: \"%s\" is not a positive number", v.c_str()));
                else cl.common.subdivisions = float(*s);
            } else {
                cl.notes.push_back(a + (v.empty() ? "" : " " + v) + ": accepted, no effect on the light stage");
            }
            continue;
        }
        if (cl.stage == Stage::None && !a.empty() && a[0] == '-') {
            std::string near = nearestCommonOption(a);
            cl.errors.push_back(format("unknown option \"%s\" before the stage switch%s (try -help)", a.c_str(),
                                       near.empty() ? "" : format("; did you mean %s?", near.c_str()).c_str()));
            continue;
        }
        if (cl.stage == Stage::None) {
            // A bare file with no stage: q3map2 compiles it (-bsp).
            cl.stage = Stage::Upstream;
            cl.stageName = "-bsp";
            cl.files.push_back(a);
            continue;
        }
        if (cl.stage == Stage::Light || cl.stage == Stage::Help || cl.stage == Stage::Upstream ||
            cl.stage == Stage::Preview || cl.stage == Stage::Ssbump) {
            // (-preview splits its own words: options with values, the map, the picture)
            cl.stageArgs.push_back(a);
            continue;
        }
        if (!a.empty() && a[0] == '-') {
            cl.stageArgs.push_back(a);
            continue;
        }
        cl.files.push_back(a);
    }
    // The light stage's last argument is the map; the rest are its options
    // (some of which take values, so only the stage can split them).
    if ((cl.stage == Stage::Light || cl.stage == Stage::Upstream) && !cl.stageArgs.empty() &&
        cl.stageArgs.back()[0] != '-') {
        cl.files.push_back(cl.stageArgs.back());
        cl.stageArgs.pop_back();
    }
    if (!home.empty() && !noHome) cl.common.game.homePaths.emplace_back(std::filesystem::path(home) / homeBase);
    return cl;
}

std::string mainHelp() {
    return "Usage: q3map2 [common options] -light [light options] <map.bsp|map.map>\n"
           "       q3map2 [common options] -bsp [bsp options] <map.map>\n"
           "       q3map2 [common options] -info <map.bsp> [more.bsp ...]\n"
           "       q3map2 -fixaas <map.bsp>   (bot .aas files beside it take its new checksum)\n"
           "       q3map2 [common options] -preview [preview options] <map.bsp> <out.png>\n"
           "       q3map2 [-threads N] -ssbump [options] <height.tga> <out.tga>   (self-shadowed bump map)\n"
           "       q3map2 -help [light|bsp|preview|ssbump]\n"
           "\n"
           "This q3map2 implements the light stage, -info, and a simple -bsp for small\n"
           "maps (no vis, fog, meta surfaces; see -help bsp). Other stages (-vis,\n"
           "-convert, ...), and -bsp too when Q3MAP2_UPSTREAM is set, are handed to the\n"
           "upstream q3map2 that environment variable names, with the same arguments.\n"
           "\n"
           "Common options:\n"
           "  -v                        verbose output\n"
           "  -threads <N>              worker threads (default: every core)\n"
           "  -game <name>              quake3 (baseq3, default) or oa (baseoa)\n"
           "  -fs_basepath <path>       game base directory (repeatable; later ones win)\n"
           "  -fs_game <dir>            mod directory over the base game (repeatable)\n"
           "  -fs_basegame <dir>        base game directory (default from -game)\n"
           "  -fs_homepath <path>       home directory, searched before base paths\n"
           "  -fs_pakpath <path>        extra directory of pk3 files (lowest priority)\n"
           "  -connect <host:port>      also stream the output to an editor's compile monitor\n"
           "  -force                    light even when the game's files seem missing; replace a read-only BSP\n"
           "  -shaderorder list|alphabetical|engine\n"
           "                            which definition of a shader defined twice wins: shaderlist.txt's files\n"
           "                            first (default), every file alphabetically first-wins (q3map2 reading all),\n"
           "                            or the last file alphabetically (the engine's)\n"
           "  -subdivisions <F>         patch tessellation quality multiplier\n";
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

}  // namespace q3
