// q3map2's command grammar: q3map2 [common options] -stage [stage options] file
#pragma once

#include <string>
#include <vector>

#include "bsp/entities.h"
#include "game_profiles.h"
#include "setting_table.h"
#include "shaders/shader_library.h"
#include "vfs/vfs.h"

namespace q3 {

enum class Stage { None, Light, Info, Help, Version, FixAas, Preview, Ssbump, Export, Import, Upstream };

struct CommonOptions {
    bool verbose = false;
    int threads = 0;  // 0: every core
    GameSettings game;
    const GameProfile* profile = &gameProfiles().front();  // -game (quake3 by default)
    bool force = false;
    std::string connect;
    float subdivisions = 1;
    ShaderOrder shaderOrder = ShaderOrder::ShaderList;  // -shaderorder
};

// What the common options set, with the home-path pieces that are joined
// once the whole line is read.
struct CommonState {
    CommonOptions common;
    std::string home, homeBase;  // homeBase empty: the game's home folder
    bool noHome = false;
};

// The common options' table (setting_table.h): parser, -help and docs.
const std::vector<Setting<CommonState>>& commonSettingsTable();

struct CommandLine {
    CommonOptions common;
    Stage stage = Stage::None;
    std::string stageName;               // "-light", "-bsp", ...
    std::vector<std::string> stageArgs;  // options between the stage and the file(s)
    std::vector<std::string> files;
    std::vector<std::string> errors;
    std::vector<std::string> notes;      // accepted-but-ignored common options
};

// This build's name as the compile record gives it (_q3map2_version).
inline constexpr char kToolVersion[] = "q3light 1.0 (q3map2 2.5.17n-compatible)";

// The compile record q3map2 keeps in worldspawn: `_q3map2_cmdline` gets
// "; " (when not empty), the stage and its options, each option with
// backslashes, quotes, semicolons and control characters left out;
// `_q3map2_version` the tool's version. A relight reproduces a map's
// options from it.
void recordCommandLine(Entity& world, const std::string& stage, const std::vector<std::string>& args);

// The stages of upstream q3map2 this binary hands to Q3MAP2_UPSTREAM.
bool isUpstreamStage(const std::string& arg);

CommandLine parseCommandLine(const std::vector<std::string>& args);

std::string mainHelp();

// The common option or stage name nearest to a mistyped one ("" when none is close).
std::string nearestCommonOption(const std::string& arg);

// The options a map was built with, from the "_q3map2_cmdline" worldspawn
// key q3map2 records ("-meta; -vis; -light -fast -bounce 8 ..."): the words
// after `stage` (e.g. "-light") in its ';'-separated part, without the
// options in `drop` (each with its numeric value). Empty when the stage is
// not recorded.
std::vector<std::string> recordedStageOptions(const std::string& cmdline, const std::string& stage,
                                              const std::vector<std::string>& drop = {});

}  // namespace q3
