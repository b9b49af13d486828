// -preview's settings, declared in one table (setting_table.h); the
// defaults are PreviewOptions' initialisers (and PreviewSettings').
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "preview_lighting.h"
#include "preview_render.h"
#include "setting_table.h"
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

const std::vector<Setting<PreviewOptions>>& previewSettings();

// Parses the stage's words (its options, then the map and the PNG); errors
// name the option.
PreviewOptions parsePreviewOptions(const std::vector<std::string>& args, std::vector<std::string>& errors);

std::string previewHelp();

}  // namespace q3
