// Hands stages this binary does not implement to an upstream q3map2.
#pragma once

#include <string>
#include <vector>

#include "common/log.h"

namespace q3 {

// Runs $Q3MAP2_UPSTREAM with `args` (argv without the program name) and
// returns its exit status; without the variable, explains and returns 2.
int runUpstream(const std::string& stage, const std::vector<std::string>& args, Log& log);

}  // namespace q3
