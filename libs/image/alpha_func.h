// The engine's alpha tests (a stage's `alphaFunc GT0 | LT128 | GE128`):
// which texels of an alpha-tested stage are drawn. The preview draws by it
// and the light stage cuts alpha-tested model shadows by it.
#pragma once

#include <cstdint>
#include <string_view>

namespace q3 {

enum class AlphaFunc : uint8_t { None, Gt0, Lt128, Ge128 };

// From the lower-case name a script gives; None for anything else.
inline AlphaFunc alphaFuncFromName(std::string_view name) {
    return name == "gt0" ? AlphaFunc::Gt0 : name == "lt128" ? AlphaFunc::Lt128 : name == "ge128" ? AlphaFunc::Ge128
                                                                                                  : AlphaFunc::None;
}

// True where a texel of alpha `a` (0..1; a byte over 255) is drawn.
inline bool alphaPasses(AlphaFunc f, float a) {
    switch (f) {
    case AlphaFunc::Gt0: return a > 0;
    case AlphaFunc::Lt128: return a < 0.5f;
    case AlphaFunc::Ge128: return a >= 0.5f;
    case AlphaFunc::None: break;
    }
    return true;
}

}  // namespace q3
