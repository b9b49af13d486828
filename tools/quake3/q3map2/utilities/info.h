// q3map2 -info: a readable summary of BSP files.
#pragma once

#include "command_line.h"
#include "common/log.h"

namespace q3 {

int infoMain(const CommandLine& cl, Log& log);

}  // namespace q3
