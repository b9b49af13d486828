#include "bsp_options.h"

#include "common/strings.h"

namespace q3 {

namespace {

struct Spec {
    const char* name;
    int args;
    bool implemented;
    const char* help;
};

const Spec kSpecs[] = {
    {"-samplesize", 1, true, "lightmap sample size in units for every surface (written to the .srf)"},
    {"-nocurves", 0, true, "leave patches out"},
    {"-nodetail", 0, true, "leave detail brushes out"},
    {"-leaktest", 0, true, "stop with an error when the map leaks"},
    {"-meta", 0, false, "merge faces into meta surfaces (faces are kept as they are)"},
    {"-patchmeta", 0, false, "turn patches into triangle soups"},
    {"-notjunc", 0, false, "no T-junction fixing (none is done)"},
    {"-nosubdivide", 0, false, "no surface subdivision (none is done)"},
    {"-nofog", 0, false, "no fog volumes (none are built)"},
    {"-nowater", 0, false, "no water, slime or lava surfaces"},
    {"-noflares", 0, false, "no flare surfaces (none are made)"},
    {"-flares", 0, false, "flare surfaces for lights (none are made)"},
    {"-skyfix", 0, false, "sky surface fix for old engines"},
    {"-fulldetail", 0, false, "detail brushes as structural"},
    {"-nohint", 0, false, "ignore hint brushes"},
    {"-np", 1, false, "force flat shading angle"},
    {"-mv", 1, false, "maximum vertices a surface"},
    {"-mi", 1, false, "maximum indexes a surface"},
    {"-maxarea", 0, false, "maximum-area face selection"},
    {"-custinfoparms", 0, false, "read scripts/custinfoparms.txt"},
    {"-celshader", 1, false, "cel shading shader"},
    {"-debugsurfaces", 0, false, "debug colours per surface"},
    {"-debugportals", 0, false, "debug portal surfaces"},
    {"-noob", 0, false, "keep faces outside the map's hull visible to the optimiser (none are merged)"},
    {"-fastmeta", 0, false, "faster meta surface merging (no meta surfaces are built)"},
    {"-bspfile", 1, false, "write the BSP under another name (the map's own name is used)"},
};

const Spec* find(const std::string& a) {
    for (const Spec& s : kSpecs)
        if (iequals(a, s.name)) return &s;
    return nullptr;
}

}  // namespace

bool isBspOption(const std::string& arg) { return find(arg) != nullptr; }

BspParseResult parseBspOptions(const std::vector<std::string>& args) {
    BspParseResult r;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const Spec* s = find(a);
        if (!s) {
            std::string best;
            size_t bestD = 4;
            for (const Spec& c : kSpecs)
                if (size_t d = editDistance(a, c.name); d < bestD) bestD = d, best = c.name;
            // As q3map2 does: named and skipped, so menu lines from other tools run.
            r.warnings.push_back(format("unknown bsp option \"%s\" ignored%s", a.c_str(),
                                        best.empty() ? "" : format(" (did you mean %s?)", best.c_str()).c_str()));
            continue;
        }
        std::string v;
        if (s->args > 0) {
            if (i + 1 >= args.size()) {
                r.errors.push_back(format("option %s needs an argument", a.c_str()));
                break;
            }
            v = args[++i];
        }
        std::string n = toLower(a);
        if (n == "-samplesize") {
            auto x = parseInteger(v);
            if (!x || *x < 1 || *x > 4096) r.errors.push_back("-samplesize: \"" + v + "\" is not a sample size");
            else r.options.sampleSize = int(*x);
        } else if (n == "-nocurves") r.options.noCurves = true;
        else if (n == "-nodetail") r.options.noDetail = true;
        else if (n == "-leaktest") r.options.leakTest = true;
        else r.options.ignored.push_back(a + (v.empty() ? "" : " " + v));
    }
    return r;
}

std::string bspOptionsHelp() {
    std::string out =
        "Usage: q3map2 [common options] -bsp [bsp options] <map.map>\n"
        "\n"
        "A simple BSP stage for small maps (used by this project's sample maps when\n"
        "Q3MAP2_UPSTREAM is not set). It builds brush faces, removes the parts other\n"
        "opaque brushes hide (CSG) and the outside of sealed maps, emits planar faces,\n"
        "patchDef2 patches and misc_model OBJ triangle soups, a BSP tree of the\n"
        "structural brushes with leaf surfaces and brushes, models for brush entities,\n"
        "the entity lump and a .srf. It does not do: vis (the vis lump is empty, so\n"
        "everything is visible), portals and areas, fog volumes, meta surfaces or\n"
        "T-junction fixing, surface subdivision, flares, brushDef (brush primitives),\n"
        "models other than .obj, edge bevels for non-axial brushes, foliage, decals.\n"
        "\n"
        "Options:\n";
    for (const Spec& s : kSpecs) {
        if (!*s.help) continue;
        out += format("  %-16s %s%s\n", (std::string(s.name) + (s.args ? " <N>" : "")).c_str(), s.help,
                      s.implemented ? "" : " [accepted, no effect]");
    }
    return out;
}

}  // namespace q3
