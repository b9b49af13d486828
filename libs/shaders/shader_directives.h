// The directives a shader script's body may hold outside its stages, each
// declared once: its spellings, what it takes, what it sets in ShaderInfo,
// and an example. The parser dispatches through this table; the light
// settings' shader keys (docs/options.md) name these spellings.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shaders/shader_info.h"

namespace q3 {

// Spellings the light stage's settings refer to.
namespace directive {
inline constexpr char kLightmapSampleSize[] = "q3map_lightmapSampleSize";
inline constexpr char kBacksplash[] = "q3map_backsplash";
inline constexpr char kPatchShadows[] = "q3map_patchShadows";
inline constexpr char kLightmapFilterRadius[] = "q3map_lightmapFilterRadius";
inline constexpr char kShadeAngle[] = "q3map_shadeAngle";
inline constexpr char kNoDirty[] = "q3map_noDirty";
inline constexpr char kLightStyle[] = "q3map_lightStyle";
inline constexpr char kStyleMarker[] = "q3map_styleMarker";
inline constexpr char kLightmapBrightness[] = "q3map_lightmapBrightness";
inline constexpr char kVertexScale[] = "q3map_vertexScale";
inline constexpr char kNoVertexLight[] = "q3map_noVertexLight";
inline constexpr char kBounceScale[] = "q3map_bounceScale";
inline constexpr char kBouncePatchSize[] = "q3map_bouncePatchSize";
}  // namespace directive

// A directive's arguments as the parser read them, with its way to warn.
struct DirectiveArgs {
    const std::vector<std::string>& words;
    const std::string& key;  // as written, lower-cased
    const std::function<void(const std::string&)>& warn;
    // Argument i as a number; warns and gives nothing when it is missing or
    // not a number.
    std::optional<float> number(size_t i) const;
};

struct ShaderDirective {
    std::vector<const char*> names;  // spellings (case does not matter)
    const char* args = "";           // what it takes
    const char* help = "";
    const char* example = "";        // arguments that set something
    void (*apply)(ShaderInfo&, const DirectiveArgs&) = nullptr;
};

const std::vector<ShaderDirective>& shaderDirectives();

// The directive spelled `name` (any case), or null.
const ShaderDirective* findShaderDirective(std::string_view name);

}  // namespace q3
