// docs/options.md: every setting of every stage and every map key, made
// from the declarations themselves (q3map2 -help markdown).
#pragma once

#include <string>

namespace q3 {

std::string optionsMarkdown();

}  // namespace q3
