#include "bsp_options.h"

#include "common/strings.h"

namespace q3 {

namespace {

using O = BspOptions;
using S = Setting<O>;
using settings::accepted;
using settings::flag;

const char* const kGroup = "BSP stage";

// q3map2 -bsp options this stage accepts and does not act on.
S ignored(const char* name, SettingKind kind, const char* help) {
    return accepted<O>(kGroup, {name}, kind, kind == SettingKind::Flag ? "off" : "-", help, OptionStatus::Ignored);
}

std::vector<S> buildTable() {
    constexpr SettingKind F = SettingKind::Flag, N = SettingKind::Number, W = SettingKind::Word;
    std::vector<S> t;
    S size;
    size.group = kGroup;
    size.options = {"-samplesize"};
    size.kind = N;
    size.unit = "units per luxel";
    size.help = "lightmap sample size for every surface (written to the .srf)";
    size.keys = {&kSampleSize, &kLightmapScale};
    size.defaultNote = "the light stage's";
    size.example = "8";
    size.apply = [](O& o, const S::Args& a) {
        auto x = parseInteger(a[0]);
        if (!x || *x < 1 || *x > 4096) return "-samplesize: \"" + a[0] + "\" is not a sample size";
        o.sampleSize = int(*x);
        return std::string();
    };
    size.show = [](const O& o) { return numberText(o.sampleSize); };
    t.push_back(size);
    t.push_back(flag(kGroup, {"-nocurves"}, &O::noCurves, true, "leave patches out"));
    t.push_back(flag(kGroup, {"-nodetail"}, &O::noDetail, true, "leave detail brushes out"));
    t.push_back(flag(kGroup, {"-leaktest"}, &O::leakTest, true, "stop with an error when the map leaks"));
    t.push_back(flag(kGroup, {"-keeplights"}, &O::keepLights, true,
                     "keep light entities in the BSP and mark worldspawn \"_keepLights\" \"1\" (on by default for "
                     "the games that keep them: docs/games.md)"));
    t.push_back(ignored("-meta", F, "merge faces into meta surfaces (faces are kept as they are)"));
    t.push_back(ignored("-patchmeta", F, "turn patches into triangle soups"));
    t.push_back(ignored("-notjunc", F, "no T-junction fixing (none is done)"));
    t.push_back(ignored("-nosubdivide", F, "no surface subdivision (none is done)"));
    t.push_back(ignored("-nofog", F, "no fog volumes (none are built)"));
    t.push_back(ignored("-nowater", F, "no water, slime or lava surfaces"));
    t.push_back(ignored("-noflares", F, "no flare surfaces (none are made)"));
    t.push_back(ignored("-flares", F, "flare surfaces for lights (none are made)"));
    t.push_back(ignored("-skyfix", F, "sky surface fix for old engines"));
    t.push_back(ignored("-fulldetail", F, "detail brushes as structural"));
    t.push_back(ignored("-nohint", F, "ignore hint brushes"));
    t.push_back(ignored("-np", N, "force flat shading angle"));
    t.push_back(ignored("-mv", N, "maximum vertices a surface"));
    t.push_back(ignored("-mi", N, "maximum indexes a surface"));
    t.push_back(ignored("-maxarea", F, "maximum-area face selection"));
    t.push_back(ignored("-custinfoparms", F, "read scripts/custinfoparms.txt"));
    t.push_back(ignored("-celshader", W, "cel shading shader"));
    t.push_back(ignored("-debugsurfaces", F, "debug colours per surface"));
    t.push_back(ignored("-debugportals", F, "debug portal surfaces"));
    t.push_back(ignored("-noob", F, "keep faces outside the map's hull visible to the optimiser (none are merged)"));
    t.push_back(ignored("-fastmeta", F, "faster meta surface merging (no meta surfaces are built)"));
    t.push_back(ignored("-bspfile", W, "write the BSP under another name (the map's own name is used)"));
    return t;
}

}  // namespace

const std::vector<Setting<BspOptions>>& bspSettings() {
    static const std::vector<S> table = buildTable();
    return table;
}

bool isBspOption(const std::string& arg) { return findSetting(bspSettings(), arg) != nullptr; }

BspOptions bspDefaults(const GameProfile& g) {
    BspOptions o;
    o.keepLights = g.keepLights;
    return o;
}

BspParseResult parseBspOptions(const std::vector<std::string>& args, const BspOptions& start) {
    ParseRules rules;
    rules.stage = "bsp";
    rules.keepWords = true;
    SettingsParse<BspOptions> p = parseSettings(bspSettings(), args, rules, start);
    BspParseResult r{p.options, std::move(p.errors), std::move(p.warnings), std::move(p.notes)};
    for (const std::string& w : p.words) r.warnings.push_back("unknown bsp option \"" + w + "\" ignored");
    return r;
}

std::string bspOptionsHelp() {
    return "Usage: q3map2 [common options] -bsp [bsp options] <map.map>\n"
           "\n"
           "A simple BSP stage for small maps (used by this project's sample maps when\n"
           "Q3MAP2_UPSTREAM is not set). It builds brush faces, removes the parts other\n"
           "opaque brushes hide (CSG) and the outside of sealed maps, emits planar faces,\n"
           "patchDef2 patches and misc_model OBJ triangle soups, a BSP tree of the\n"
           "structural brushes with leaf surfaces and brushes, models for brush entities,\n"
           "the entity lump and a .srf. It does not do: vis (the vis lump is empty, so\n"
           "everything is visible), portals and areas, fog volumes, meta surfaces or\n"
           "T-junction fixing, surface subdivision, flares, brushDef (brush primitives),\n"
           "models other than .obj, edge bevels for non-axial brushes, foliage, decals.\n" +
           settingsHelp(bspSettings());
}

}  // namespace q3
