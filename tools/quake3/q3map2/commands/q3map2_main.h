// The q3map2 command: the command line into a stage, with the editor's
// compile monitor (-connect) fed every line the console gets.
#pragma once

#include <string>
#include <vector>

namespace q3 {

// argv without the program name; returns the exit status.
int q3map2Main(const std::vector<std::string>& args);

}  // namespace q3
