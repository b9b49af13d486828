// q3map2's command grammar: q3map2 [common options] -stage [stage options] file
#pragma once

#include <string>
#include <vector>

#include "vfs/vfs.h"

namespace q3 {

enum class Stage { None, Light, Info, Help, Version, Upstream };

struct CommonOptions {
    bool verbose = false;
    int threads = 0;  // 0: every core
    GameSettings game;
    bool force = false;
    std::string connect;
    float subdivisions = 1;
};

struct CommandLine {
    CommonOptions common;
    Stage stage = Stage::None;
    std::string stageName;               // "-light", "-bsp", ...
    std::vector<std::string> stageArgs;  // options between the stage and the file(s)
    std::vector<std::string> files;
    std::vector<std::string> errors;
    std::vector<std::string> notes;      // accepted-but-ignored common options
};

// The stages of upstream q3map2 this binary hands to Q3MAP2_UPSTREAM.
bool isUpstreamStage(const std::string& arg);

CommandLine parseCommandLine(const std::vector<std::string>& args);

std::string mainHelp();

}  // namespace q3
