// Semantic checks of a parsed BSP: every index the light stage or an engine
// follows must land inside its lump, and every coordinate must be finite.
#include <cmath>
#include <cstring>

#include "bsp/bsp_file.h"
#include "common/strings.h"

namespace q3 {

namespace {

class Checker {
public:
    Checker(const Bsp& bsp, const std::string& name, size_t maxErrors)
        : bsp_(bsp), name_(name), max_(maxErrors) {}

    // Stop scanning once enough errors are known; warnings never stop it.
    bool full() const { return result.errorCount >= max_; }

    void fail(int lump, size_t record, const std::string& what) {
        ++result.errorCount;
        if (result.errors.size() < max_)
            result.errors.push_back(format("%s: lump %s record %zu: %s", name_.c_str(), lumpName(lump),
                                           record, what.c_str()));
    }

    void warn(int lump, size_t record, const std::string& what) {
        ++result.warningCount;
        if (result.warnings.size() < max_)
            result.warnings.push_back(format("%s: lump %s record %zu: %s", name_.c_str(), lumpName(lump),
                                             record, what.c_str()));
    }

    // [first, first + count) must lie inside [0, size).
    void range(int lump, size_t rec, const char* what, int64_t first, int64_t count, size_t size,
               const char* target) {
        if (first < 0 || count < 0 || first + count > int64_t(size))
            fail(lump, rec, format("%s %lld + %lld exceeds the %zu %s", what, (long long)first,
                                   (long long)count, size, target));
    }

    void index(int lump, size_t rec, const char* what, int64_t value, size_t size, const char* target,
               bool allowMinusOne = false) {
        if (allowMinusOne && value == -1) return;
        if (value < 0 || value >= int64_t(size))
            fail(lump, rec, format("%s %lld is out of range (%zu %s)", what, (long long)value, size,
                                   target));
    }

    bool coord(float v) const { return std::isfinite(v) && std::fabs(v) <= kMaxWorldCoord; }

    void vec(int lump, size_t rec, const char* what, const Vec3f& v) {
        if (!coord(v.x) || !coord(v.y) || !coord(v.z))
            fail(lump, rec, format("%s (%g %g %g) is not finite or beyond +/-%g", what, double(v.x),
                                   double(v.y), double(v.z), double(kMaxWorldCoord)));
    }

    void run();
    BspCheck result;

private:
    const Bsp& bsp_;
    const std::string& name_;
    size_t max_;
};

void Checker::run() {
    const Bsp& b = bsp_;
    for (size_t i = 0; i < b.planes.size() && !full(); ++i) {
        const BspPlane& p = b.planes[i];
        vec(LumpPlanes, i, "normal", p.normal);
        if (!coord(p.dist)) fail(LumpPlanes, i, format("distance %g is not finite or too large", double(p.dist)));
    }
    for (size_t i = 0; i < b.nodes.size() && !full(); ++i) {
        const BspNode& n = b.nodes[i];
        index(LumpNodes, i, "plane", n.planeNum, b.planes.size(), "planes");
        for (int c : n.children) {
            if (c >= 0) index(LumpNodes, i, "child node", c, b.nodes.size(), "nodes");
            else index(LumpNodes, i, "child leaf", -int64_t(c) - 1, b.leafs.size(), "leafs");
        }
    }
    int64_t numClusters = -1;
    if (b.visibility.size() >= 8) {
        int32_t nc, bpc;
        std::memcpy(&nc, b.visibility.data(), 4);
        std::memcpy(&bpc, b.visibility.data() + 4, 4);
        if (nc < 0 || bpc < 0 || bpc < (int64_t(nc) + 7) / 8 ||
            8 + int64_t(nc) * int64_t(bpc) > int64_t(b.visibility.size()))
            fail(LumpVisibility, 0,
                 format("%d clusters of %d bytes do not fit the %zu-byte lump", nc, bpc,
                        b.visibility.size()));
        else
            numClusters = nc;
    }
    for (size_t i = 0; i < b.leafs.size() && !full(); ++i) {
        const BspLeaf& l = b.leafs[i];
        range(LumpLeafs, i, "leaf surfaces", l.firstLeafSurface, l.numLeafSurfaces,
              b.leafSurfaces.size(), "leafsurfaces");
        range(LumpLeafs, i, "leaf brushes", l.firstLeafBrush, l.numLeafBrushes, b.leafBrushes.size(),
              "leafbrushes");
        if (l.cluster < -1 || (numClusters >= 0 && l.cluster >= numClusters))
            fail(LumpLeafs, i, format("cluster %d is out of range (%lld clusters)", l.cluster,
                                      (long long)numClusters));
    }
    for (size_t i = 0; i < b.leafSurfaces.size() && !full(); ++i)
        index(LumpLeafSurfaces, i, "surface", b.leafSurfaces[i], b.surfaces.size(), "surfaces");
    for (size_t i = 0; i < b.leafBrushes.size() && !full(); ++i)
        index(LumpLeafBrushes, i, "brush", b.leafBrushes[i], b.brushes.size(), "brushes");
    if (b.models.empty()) fail(LumpModels, 0, "no models: a BSP needs at least the world model");
    for (size_t i = 0; i < b.models.size() && !full(); ++i) {
        const BspModel& m = b.models[i];
        range(LumpModels, i, "surfaces", m.firstSurface, m.numSurfaces, b.surfaces.size(), "surfaces");
        range(LumpModels, i, "brushes", m.firstBrush, m.numBrushes, b.brushes.size(), "brushes");
        vec(LumpModels, i, "mins", m.mins);
        vec(LumpModels, i, "maxs", m.maxs);
    }
    for (size_t i = 0; i < b.brushes.size() && !full(); ++i) {
        const BspBrush& br = b.brushes[i];
        range(LumpBrushes, i, "sides", br.firstSide, br.numSides, b.brushSides.size(), "brushsides");
        index(LumpBrushes, i, "shader", br.shaderNum, b.shaders.size(), "shaders");
    }
    for (size_t i = 0; i < b.brushSides.size() && !full(); ++i) {
        index(LumpBrushSides, i, "plane", b.brushSides[i].planeNum, b.planes.size(), "planes");
        index(LumpBrushSides, i, "shader", b.brushSides[i].shaderNum, b.shaders.size(), "shaders", true);
    }
    for (size_t i = 0; i < b.drawVerts.size() && !full(); ++i) {
        const BspDrawVert& v = b.drawVerts[i];
        vec(LumpDrawVerts, i, "position", v.xyz);
        vec(LumpDrawVerts, i, "normal", v.normal);
        if (!std::isfinite(v.st[0]) || !std::isfinite(v.st[1]) || !std::isfinite(v.lightmap[0]) ||
            !std::isfinite(v.lightmap[1]))
            warn(LumpDrawVerts, i, "texture or lightmap coordinate is not finite (treated as 0)");
    }
    for (size_t i = 0; i < b.fogs.size() && !full(); ++i) {
        const BspFog& f = b.fogs[i];
        index(LumpFogs, i, "brush", f.brushNum, b.brushes.size(), "brushes");
        if (f.brushNum >= 0 && size_t(f.brushNum) < b.brushes.size() && f.visibleSide != -1 &&
            (f.visibleSide < 0 || f.visibleSide >= b.brushes[size_t(f.brushNum)].numSides))
            fail(LumpFogs, i, format("visible side %d is not a side of brush %d", f.visibleSide,
                                     f.brushNum));
    }
    for (size_t i = 0; i < b.surfaces.size() && !full(); ++i) {
        const BspSurface& s = b.surfaces[i];
        index(LumpSurfaces, i, "shader", s.shaderNum, b.shaders.size(), "shaders");
        if (s.fogNum < -1 || s.fogNum >= int64_t(b.fogs.size()))
            warn(LumpSurfaces, i, format("fog %d is out of range (%zu fogs); engines ignore it", s.fogNum,
                                         b.fogs.size()));
        // Foliage (5) is Enemy Territory's, in version 47 files.
        const int maxType = b.format == BspFormat::Ibsp && b.version == 47 ? SurfaceFoliage : SurfaceFlare;
        if (s.surfaceType < SurfaceBad || s.surfaceType > maxType)
            fail(LumpSurfaces, i, format("surface type %d is unknown", s.surfaceType));
        size_t before = result.errorCount;
        range(LumpSurfaces, i, "vertices", s.firstVert, s.numVerts, b.drawVerts.size(), "drawverts");
        range(LumpSurfaces, i, "indexes", s.firstIndex, s.numIndexes, b.drawIndexes.size(),
              "drawindexes");
        if (s.lightmapNum < -3)
            fail(LumpSurfaces, i, format("lightmap number %d is invalid", s.lightmapNum));
        vec(LumpSurfaces, i, "lightmap origin", s.lightmapOrigin);
        for (const Vec3f& lv : s.lightmapVecs) vec(LumpSurfaces, i, "lightmap vector", lv);
        if (result.errorCount != before) continue;
        if (s.surfaceType == SurfacePlanar || s.surfaceType == SurfaceTriangles || s.surfaceType == SurfaceFoliage) {
            if (s.numIndexes % 3 != 0)
                fail(LumpSurfaces, i, format("%d indexes do not make whole triangles", s.numIndexes));
            for (int k = 0; k < s.numIndexes; ++k) {
                int32_t idx = b.drawIndexes[size_t(s.firstIndex + k)];
                if (idx < 0 || idx >= s.numVerts) {
                    fail(LumpSurfaces, i, format("index %d (drawindex %d) points past the surface's "
                                                 "%d vertices",
                                                 idx, s.firstIndex + k, s.numVerts));
                    break;
                }
            }
        } else if (s.surfaceType == SurfacePatch) {
            if (s.patchWidth < 3 || s.patchHeight < 3 || s.patchWidth % 2 == 0 ||
                s.patchHeight % 2 == 0 || int64_t(s.patchWidth) * s.patchHeight != s.numVerts)
                fail(LumpSurfaces, i, format("patch of %d x %d control points with %d vertices",
                                             s.patchWidth, s.patchHeight, s.numVerts));
        }
    }
}

}  // namespace

BspCheck checkBsp(const Bsp& bsp, const std::string& name, size_t maxMessages) {
    Checker c(bsp, name, maxMessages == 0 ? 1 : maxMessages);
    c.run();
    if (bsp.layout.ravenBadGridIndices > 0) {
        ++c.result.warningCount;
        c.result.warnings.push_back(format("%s: lump lightarray: %zu grid cells index past the %zu shared points "
                                           "(they read as dark)",
                                           name.c_str(), bsp.layout.ravenBadGridIndices,
                                           bsp.layout.ravenGridLump.size() / 30));
    }
    return std::move(c.result);
}

std::vector<std::string> validateBsp(const Bsp& bsp, const std::string& name, size_t maxErrors) {
    return checkBsp(bsp, name, maxErrors).errors;
}

}  // namespace q3
