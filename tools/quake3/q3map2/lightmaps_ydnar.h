// Lightmap layout and storage (q3map2's lightmaps_ydnar roles): surfaces
// into raw lightmaps at the start of a run, and at the end the finished
// light into pages, with uniform and identical lightmaps collapsed.
#pragma once

#include <set>
#include <vector>

#include "color_convert.h"
#include "custom_shaders.h"
#include "light_styles.h"
#include "common/log.h"
#include "light_options.h"
#include "raw_lightmap.h"
#include "stored_lightmaps.h"
#include "surface_settings.h"
#include "threads/thread_pool.h"

namespace q3 {

// What the layout reads of the options.
struct LayoutSettings {
    int lightmapSize = 128;        // -lightmapsize: the page a raw lightmap must fit
    bool debugSampleSize = false;  // -debugsamplesize: name every surface whose sample size grew
    bool dark = false;             // -dark: luxels in solid stay there
    int rawSizeLimit = 0;          // -rawlightmapsizelimit: a projected lightmap's largest side (0: the page)
    bool extraVisNudge = false;    // -extravisnudge
    static LayoutSettings from(const LightOptions& o) {
        return {o.lightmapSize, o.debugSampleSize, o.dark, o.rawLightmapSizeLimit, o.extraVisNudge};
    }
};

// What storage reads of the options.
struct StoreSettings {
    int lightmapSize = 128;   // page size
    float brightness = 1;     // -brightness
    bool deluxe = false;      // deluxe pages after each page
    bool hdr = false;         // float pages too
    bool rnm = false;         // basis pages too
    bool noCollapse = false;  // -nocollapse
    bool tangentDeluxe = false;  // -deluxemode 1: directions in each luxel's tangent frame
    bool fill = false, fillPink = false;  // -fill, -fillpink: the unused texels
    bool debugDeluxe = false;  // -debugdeluxe: surfaces drawn with their deluxe page
    bool debugUniform = false; // -debug: one-colour lightmaps red
    static StoreSettings from(const LightOptions& o) {
        return {o.lightmapSize, o.brightness, o.deluxe, o.hdr,         o.rnm,        o.noCollapse,
                o.deluxeMode == 1, o.fill, o.fillPink, o.debugDeluxe, o.debugLuxels};
    }
};

// Builds raw lightmaps for every lightmapped surface: planar surfaces with
// the same shader, plane, sample size and entity share one while it fits
// the page; other surfaces and patches get their own.
// `normals` (one per drawvert) are the shading normals, phong-smoothed or not.
LightmapLayout layoutLightmaps(const Bsp& bsp, const std::vector<SurfaceSettings>& settings, const LayoutSettings& opt,
                               Log& log, const std::vector<Vec3f>* normals = nullptr);

// Encodes the float store to bytes, collapses uniform lightmaps to one
// texel and shares identical ones (unless -nocollapse or -deluxe), packs
// them into pages and writes drawvert lightmap st and surface lightmapNum.
// Raw lightmaps flagged in `byVertex` (-approx) get no page: their surfaces
// stay vertex lit.
// -extlmhacksize: every lightmapped surface is drawn by a custom shader whose
// lightmap stage draws its external page (maps/<map>/lm_NNNN.tga with tcgen
// lightmap; custom_shaders.h), and its lightmap number becomes -3 as q3map2
// writes it. A surface whose shader has no lightmap stage keeps its shader.
// Returns the script text of the shaders made (empty when none were) and
// adds the pages they draw to `pages`.
// Surfaces flagged in `skip` (styled ones) keep their shaders, as in q3map2.
void referencePagesByShaders(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const std::string& mapName,
                             CustomShaders& custom, std::set<int>& pages, const std::vector<uint8_t>& skip);

// What the styled surfaces' shaders read.
struct StyleShaderSettings {
    std::string mapName;
    const Entity& world;       // _style<N>rgbGen, _style<N>alphaGen
    bool allExternal = false;  // every page is an external image (-external, a page size but 128)
    bool deluxe = false;       // each page's deluxe page takes the next image number
};

// The image number of `page` among the external lightmap images
// (maps/<map>/lm_NNNN.tga): every page's when all are external, else only
// the pages holding styled lightmaps are, numbered in page order.
int externalPageNumber(const StoredLightmaps& stored, int page, bool allExternal, bool deluxe);

// q3map2's styled surfaces (light_styles.h): every lightmapped surface whose
// raw lightmap has styled lightmaps gets the custom shader with one stage
// per style (a shader without the style marker keeps its own, as in
// q3map2). Returns, per surface, whether it is styled.
std::vector<uint8_t> addStyleShaders(Bsp& bsp, const std::vector<SurfaceSettings>& settings,
                                     const LightmapLayout& layout, const StoredLightmaps& stored,
                                     const StyleShaderSettings& opt, CustomShaders& custom);
// q3map2's companions of those pages: shaders maps/<map>/nomipmapsN that load
// them without mipmaps (8 stages of animMap over 8 pages each), drawn by flare
// surfaces put first in the surface list (every surface index moves up) so
// the engine loads them before the pages' other users. Returns their script
// text. Last of all the BSP edits: the surfaces' indices change.
std::string addNomipmapSurfaces(Bsp& bsp, const std::string& mapName, const std::set<int>& pages);

// One styled lightmap of a raw lightmap: its style and finished light.
struct StyledStore {
    int style = 0;
    const LuxelStore* store = nullptr;
};

// `styled`: per raw lightmap its styled lightmaps (at most three, in slot
// order), placed after every static one, each on its static lightmap's page
// when it fits (StoredLightmaps::styled says where).
StoredLightmaps storeLightmaps(Bsp& bsp, const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                               const StoreSettings& opt, const ColorConversion& cc, ThreadPool* pool = nullptr,
                               const std::vector<uint8_t>* byVertex = nullptr,
                               const std::vector<std::vector<StyledStore>>* styled = nullptr);

}  // namespace q3
