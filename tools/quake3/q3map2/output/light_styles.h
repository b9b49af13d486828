// Light styles on the output side (docs/styles.md): which styled lightmaps
// each raw lightmap keeps, and the shader stages that draw them, as q3map2
// writes them for the formats whose surfaces have one lightmap (IBSP).
//
// A raw lightmap has four slots: static light, then up to three styles, the
// lowest-numbered styles whose light reaches one of its luxels; a fifth
// style is left out of that lightmap with a warning, as q3map2 does. A
// surface whose lightmap has styles is drawn by a custom shader
// (custom_shaders.h): its shader's text with "q3map_styleMarker" (or
// "q3map_styleMarker2") replaced by one stage per styled lightmap, adding
// that lightmap, times its style's rgbGen (worldspawn _style<N>rgbGen, else
// q3map2's flicker "wave noise 0.5 1 0 5.37") and alphaGen
// (_style<N>alphaGen), over the static one.
#pragma once

#include <string>
#include <vector>

#include "bsp/entities.h"
#include "common/log.h"
#include "light_store.h"
#include "raw_lightmap.h"

namespace q3 {

// q3map2's most lightmaps (styles) a surface has.
inline constexpr int kMaxLightmapStyles = 4;

struct StyleSlot {
    int style = 0;
    size_t layer = 0;  // index into the run's style layers
};

// Per raw lightmap its styled slots (at most three, by ascending style).
// A style reaches a raw lightmap when its finished light is not zero at one
// of the raw's luxels.
std::vector<std::vector<StyleSlot>> assignStyleSlots(const LightmapLayout& layout,
                                                     const std::vector<StyleLight>& layers, Log& log);

// What one styled stage draws.
struct StyleStage {
    std::string map;            // "$lightmap" (the static lightmap's page) or maps/<map>/lm_NNNN.tga
    int style = 0;
    std::string rgbGen;         // empty: none written
    std::string alphaGen;
    bool depthEqual = false;    // q3map_styleMarker2
    float ds = 0, dt = 0;       // the styled lightmap's offset from the static one, in page coordinates
};

// The text that replaces the style marker: a comment line, then each stage.
std::string styleStagesText(const std::vector<StyleStage>& stages);

// worldspawn's _style<N>rgbGen (q3map2's flicker when it is not set) and
// _style<N>alphaGen (none when not set).
std::string styleRgbGen(const Entity& world, int style);
std::string styleAlphaGen(const Entity& world, int style);

}  // namespace q3
