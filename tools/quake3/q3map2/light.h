// The light stage: q3map2 -light.
#pragma once

#include "command_line.h"
#include "common/log.h"

namespace q3 {

int lightMain(const CommandLine& cl, Log& log);

}  // namespace q3
