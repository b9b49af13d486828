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
#include "preview_lighting.h"
#include "preview_render.h"
#include "trace/trace_scene.h"

namespace q3 {

struct PreviewOptions {
    std::optional<PreviewCamera> camera;  // none: the intermission point, or a spawn point
    bool intermission = false;            // -camera intermission (an error when the map has none)
    PreviewSettings settings;
    float fov = 90;
    bool lightmapOnly = false;
    PreviewSource source = PreviewSource::Ldr;
    bool lightPages = false;  // -lightpages: the pages as PNGs (then the picture is optional)
    int picmip = 0;  // OpenArena's default (ioquake3's own is 1)
    TraceBackendKind backend = TraceBackendKind::Embree;
    std::string map, output;
};

// Parses the stage's words (its options, then the map and the PNG); errors
// name the option.
PreviewOptions parsePreviewOptions(const std::vector<std::string>& args, std::vector<std::string>& errors);

std::string previewHelp();

int previewMain(const CommandLine& cl, Log& log);

}  // namespace q3
