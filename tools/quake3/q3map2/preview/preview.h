// q3map2 -preview: renders a lit BSP to a PNG from a camera, as ioquake3's
// first renderer draws it (docs/preview.md).
//   q3map2 [common options] -preview [-camera x y z yaw pitch | -camera intermission]
//          [-size WxH] [-fov F] [-samples N] [-lightmaponly] [-source ldr|hdr]
//          [-exposure E] [-lightpages] map.bsp [out.png]
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "command_line.h"
#include "common/log.h"
#include "preview_options.h"
#include "trace/trace_scene.h"

namespace q3 {

int previewMain(const CommandLine& cl, Log& log);

}  // namespace q3
