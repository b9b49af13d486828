// The BSP stage's command-line settings (q3map2 -bsp names), declared in one
// table (setting_table.h); the defaults are BspOptions' initialisers.
#pragma once

#include <string>
#include <vector>

#include "game_profiles.h"
#include "setting_table.h"

namespace q3 {

struct BspOptions {
    int sampleSize = 0;      // -samplesize N: lightmap sample size written to the .srf (0: not given)
    bool noCurves = false;   // -nocurves: patches left out
    bool noDetail = false;   // -nodetail: detail brushes left out
    bool leakTest = false;   // -leaktest: a leak is an error
    bool keepLights = false; // -keeplights (the game's default): light entities stay in the BSP
    std::vector<std::string> recordedArgs;  // the stage's options as given, for the compile record
};

// The options -game `g` starts from.
BspOptions bspDefaults(const GameProfile& g);

const std::vector<Setting<BspOptions>>& bspSettings();

struct BspParseResult {
    BspOptions options;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
    std::vector<std::string> notes;  // options accepted with no effect here
};

// Recognises q3map2's -bsp options; unknown ones are warnings with a
// suggestion, bad values errors.
BspParseResult parseBspOptions(const std::vector<std::string>& args, const BspOptions& start = BspOptions{});

bool isBspOption(const std::string& arg);

std::string bspOptionsHelp();

}  // namespace q3
