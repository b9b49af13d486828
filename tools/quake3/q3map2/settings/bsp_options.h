// Options of the BSP stage (q3map2 -bsp names).
#pragma once

#include <string>
#include <vector>

namespace q3 {

struct BspOptions {
    int sampleSize = 0;      // -samplesize N: lightmap sample size written to the .srf
    bool noCurves = false;   // -nocurves: patches left out
    bool noDetail = false;   // -nodetail: detail brushes left out
    bool leakTest = false;   // -leaktest: a leak is an error
    std::vector<std::string> ignored;  // accepted, no effect here
};

struct BspParseResult {
    BspOptions options;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
};

// Recognises q3map2's -bsp options; unknown ones are warnings with a
// suggestion, bad values errors.
BspParseResult parseBspOptions(const std::vector<std::string>& args);

bool isBspOption(const std::string& arg);

std::string bspOptionsHelp();

}  // namespace q3
