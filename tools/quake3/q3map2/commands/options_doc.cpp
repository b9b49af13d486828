#include "options_doc.h"

#include "bsp_options.h"
#include "command_line.h"
#include "light_options.h"
#include "map_keys.h"
#include "preview_options.h"
#include "shaders/shader_directives.h"

namespace q3 {

namespace {

std::string keysMarkdown(KeyScope scope) {
    std::string s = "| key | value | default | what |\n| --- | --- | --- | --- |\n";
    for (const MapKey* k : mapKeys()) {
        if (k->scope != scope) continue;
        std::string names;
        for (const char* n : k->names) names += std::string(names.empty() ? "" : ", ") + "`" + n + "`";
        s += "| " + names + " | " + (*k->value ? k->value : "-") + " | " + (*k->defaultText ? k->defaultText : "-") +
             " | " + k->help + " |\n";
    }
    return s;
}

std::string directivesMarkdown() {
    std::string s = "| directive | takes | what |\n| --- | --- | --- |\n";
    for (const ShaderDirective& d : shaderDirectives()) {
        std::string names;
        for (const char* n : d.names) names += std::string(names.empty() ? "" : ", ") + "`" + n + "`";
        std::string args = *d.args ? d.args : "-";
        for (size_t p = 0; (p = args.find('|', p)) != std::string::npos; p += 2) args.replace(p, 1, "\\|");
        s += "| " + names + " | " + args + " | " + d.help + " |\n";
    }
    return s;
}

}  // namespace

std::string optionsMarkdown() {
    std::string s =
        "# Settings\n\n"
        "Every setting of this q3map2: the command-line options of each stage, then every key a map or a "
        "shader sets that a stage reads. A command-line setting names the keys that set the same thing; where "
        "several apply, the most specific wins (a shader over an entity, an entity over worldspawn, worldspawn "
        "over the command line) unless its text says how they combine. Settings marked \"not supported yet\" are "
        "accepted with a warning and have no effect; \"accepted, no effect\" ones are q3map2 options that do not "
        "apply to this build. `q3map2 -help light` (and `-help bsp`, `-help preview`, `-help`) print the "
        "command-line ones.\n\n"
        "This file is generated from the declarations (`tools/quake3/q3map2/settings/`: `light_options.cpp`, "
        "`bsp_options.cpp`, `command_line.cpp`, `map_keys.cpp`; `preview/preview_options.cpp`) by "
        "`q3map2 -help markdown`; a test keeps it equal to that output, and another that every declared setting "
        "and key changes what the stage reads.\n";
    s += "\n## Light stage (`-light`)\n" + settingsMarkdown(lightSettings());
    s += "\n## BSP stage (`-bsp`)\n" + settingsMarkdown(bspSettings());
    s += "\n## Preview (`-preview`)\n" + settingsMarkdown(previewSettings());
    s += "\n## Common options (before or after the stage)\n" + settingsMarkdown(commonSettingsTable());
    s += "\n## Map keys\n\n### Worldspawn\n\n" + keysMarkdown(KeyScope::World);
    s += "\n### Brush entities, misc_models and worldspawn\n\n" + keysMarkdown(KeyScope::Entity);
    s += "\n### Light entities\n\nHow each key lights: docs/lights.md.\n\n" + keysMarkdown(KeyScope::Light);
    s += "\n### Shader directives\n\nEvery directive the shader parser reads outside a stage "
         "(`libs/shaders/shader_directives.cpp`); the light settings above name the ones that override them.\n\n" +
         directivesMarkdown();
    return s;
}

}  // namespace q3
