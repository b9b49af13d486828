#include "lightmaps_ydnar.h"

#include <cstring>
#include <set>
#include <stdexcept>

#include "custom_shaders.h"

#include "page_fill.h"
#include "tangent_frames.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>
#include <unordered_map>

#include "bsp/patch_mesh.h"
#include "bsp/surface_triangles.h"
#include "common/strings.h"

namespace q3 {

namespace {

glm::vec3 gv(const Vec3f& v) { return {v.x, v.y, v.z}; }

void projectionAxes(int axis, int& s, int& t) {
    if (axis == 0) {
        s = 1;
        t = 2;
    } else if (axis == 1) {
        s = 0;
        t = 2;
    } else {
        s = 0;
        t = 1;
    }
}

struct Extent {
    double minS = 1e30, maxS = -1e30, minT = 1e30, maxT = -1e30;
    void add(double s, double t) {
        minS = std::min(minS, s);
        maxS = std::max(maxS, s);
        minT = std::min(minT, t);
        maxT = std::max(maxT, t);
    }
    void add(const Extent& e) {
        minS = std::min(minS, e.minS);
        maxS = std::max(maxS, e.maxS);
        minT = std::min(minT, e.minT);
        maxT = std::max(maxT, e.maxT);
    }
    // Whether the two rectangles overlap or touch.
    bool touches(const Extent& e) const {
        return e.minS <= maxS && e.maxS >= minS && e.minT <= maxT && e.maxT >= minT;
    }
    // Luxels needed at sample size ss: centres from floor(min) to floor(max) + 1.
    int width(double ss) const { return int(std::floor(maxS / ss) - std::floor(minS / ss)) + 2; }
    int height(double ss) const { return int(std::floor(maxT / ss) - std::floor(minT / ss)) + 2; }
};

Extent surfaceExtent(const Bsp& b, const BspSurface& s, int sAxis, int tAxis) {
    Extent e;
    for (int i = 0; i < s.numVerts; ++i) {
        const Vec3f& p = b.drawVerts[size_t(s.firstVert + i)].xyz;
        e.add(p[sAxis], p[tAxis]);
    }
    return e;
}

}  // namespace

namespace {

bool hasPlane(const BspSurface& s) {
    return s.lightmapVecs[2].x != 0 || s.lightmapVecs[2].y != 0 || s.lightmapVecs[2].z != 0;
}

// Planar surfaces grouped by what must agree to share a projection, as
// q3map2 merges them whatever their shaders: sample size, axis, entity,
// shadow reception and plane, and the settings a raw lightmap keeps once
// for all its luxels (the shader's sample offset, brightness, filter radius,
// bounce patch size, sunlight, two-sidedness, dirt and sky flags; a bumped
// surface's shader itself, for its tangents and normal map). The rest
// (patches mapped by their rows and columns, non-planar surfaces, curved
// patches and planar surfaces without a plane, which q3map2 treats as
// non-planar) each alone. A flat patch with an axis joins the faces of its
// plane, as in q3map2.
using PlaneKey = std::tuple<int, int, int, int, int, long, long, long, long>;
using RawKind = std::tuple<int, float, float, float, int, bool, bool, bool, bool, bool>;
int rawKindOf(const SurfaceSettings& ss, int shaderNum, std::map<RawKind, int>& kinds) {
    const ShaderInfo* si = ss.shader;
    RawKind k{ss.bumped ? shaderNum : -1,
              si ? si->lightmapSampleOffset : 1.0f,
              si ? si->lightmapBrightness : 1.0f,
              si && si->lightmapFilterRadius ? *si->lightmapFilterRadius : -1.0f,
              si && si->bouncePatchSize ? *si->bouncePatchSize : -1,
              si && si->forceSunlight,
              si && si->twoSided,
              si && si->noDirty,
              si && si->has(ParmSky),
              ss.collisionOnly};
    return kinds.emplace(k, int(kinds.size())).first->second;
}

void groupSurfaces(const Bsp& b, const std::vector<SurfaceSettings>& settings,
                   std::map<PlaneKey, std::vector<uint32_t>>& groups, std::vector<uint32_t>& singles) {
    std::map<RawKind, int> kinds;
    for (uint32_t i = 0; i < b.surfaces.size(); ++i) {
        const SurfaceSettings& ss = settings[i];
        if (ss.lighting != SurfaceLighting::Lightmap) continue;
        const BspSurface& s = b.surfaces[i];
        if ((s.surfaceType == SurfacePlanar || (s.surfaceType == SurfacePatch && ss.projectedPatch)) && hasPlane(s)) {
            const Vec3f& p0 = b.drawVerts[size_t(s.firstVert)].xyz;
            float dist = glm::dot(ss.planeNormal, gv(p0));
            PlaneKey k{rawKindOf(ss, s.shaderNum, kinds), ss.sampleSize, ss.axis, ss.entity, ss.receiveShadows ? 1 : 0,
                       std::lround(ss.planeNormal.x * 1000), std::lround(ss.planeNormal.y * 1000),
                       std::lround(ss.planeNormal.z * 1000), std::lround(dist * 8)};
            groups[k].push_back(i);
        } else {
            singles.push_back(i);
        }
    }
}

// A planar raw lightmap's luxel grid starts at its surfaces' lowest corner,
// as q3map2 places it (the corner vertex on a luxel centre), and spans the
// world-aligned cells its bounds touch; a non-planar one's starts on the
// world grid.
void finishRaw(RawLightmap& raw, const Extent& e, bool planar) {
    const double ss = raw.sampleSize;
    if (planar) {
        raw.baseS = e.minS / ss;
        raw.baseT = e.minT / ss;
        raw.width = std::max(2, int(std::ceil(e.maxS / ss) - std::floor(e.minS / ss)) + 1);
        raw.height = std::max(2, int(std::ceil(e.maxT / ss) - std::floor(e.minT / ss)) + 1);
        return;
    }
    raw.baseS = std::floor(e.minS / ss);
    raw.baseT = std::floor(e.minT / ss);
    raw.width = e.width(ss);
    raw.height = e.height(ss);
}

// Grows `sampleSize` until the lightmap `size(sampleSize)` gives fits the
// page; true when it had to.
bool growToFit(int& sampleSize, int maxSize, const std::function<std::pair<int, int>(int)>& size) {
    auto [w, h] = size(sampleSize);
    if (w <= maxSize && h <= maxSize) return false;
    while (w > maxSize || h > maxSize) {
        int m = std::max(w, h);
        sampleSize = std::max(sampleSize + 1, int(std::ceil(double(sampleSize) * double(m) / double(maxSize - 2))));
        std::tie(w, h) = size(sampleSize);
    }
    return true;
}

// One plane's surfaces into raw lightmaps, as q3map2 merges them: a raw
// lightmap starts at the first surface not yet placed and takes every later
// one of the same sample size whose bounds touch its own, passing over the
// rest again until none joins, so surfaces far apart on one plane do not
// share a mostly empty rectangle. When the union is too large for a page at
// that sample size, the sample size grows a unit at a time until it fits
// (q3map2's luxel count per axis: from the cell below the lowest corner to
// the cell above the highest, plus one).
void mergeTouching(const Bsp& b, const std::vector<SurfaceSettings>& settings, const std::vector<uint32_t>& members,
                   int axis, int maxSize, const LayoutSettings& opt, Log& log, LightmapLayout& layout) {
    int sAxis, tAxis;
    projectionAxes(axis, sAxis, tAxis);
    std::vector<Extent> ext(members.size());
    for (size_t m = 0; m < members.size(); ++m) ext[m] = surfaceExtent(b, b.surfaces[members[m]], sAxis, tAxis);
    std::vector<uint8_t> placed(members.size(), 0);
    for (size_t m = 0; m < members.size(); ++m) {
        if (placed[m]) continue;
        placed[m] = 1;
        const uint32_t si = members[m];
        const int ss = settings[si].sampleSize;
        RawLightmap raw;
        raw.axis = axis;
        raw.sAxis = sAxis;
        raw.tAxis = tAxis;
        raw.sampleSize = ss;
        Extent extent = ext[m];
        raw.surfaces.push_back(si);
        for (bool added = true; added;) {
            added = false;
            for (size_t k = m + 1; k < members.size(); ++k) {
                if (placed[k] || settings[members[k]].sampleSize != ss || !extent.touches(ext[k])) continue;
                extent.add(ext[k]);
                raw.surfaces.push_back(members[k]);
                placed[k] = 1;
                added = true;
            }
        }
        auto cells = [](double lo, double hi, int s2) { return int(std::ceil(hi / s2) - std::floor(lo / s2)) + 1; };
        while (cells(extent.minS, extent.maxS, raw.sampleSize) > maxSize ||
               cells(extent.minT, extent.maxT, raw.sampleSize) > maxSize)
            ++raw.sampleSize;
        if (raw.sampleSize != ss) {
            layout.grownSurfaces += raw.surfaces.size();
            if (opt.debugSampleSize || layout.grownSurfaces <= 3)
                log.verbose(format("surface %u%s is too large for sample size %d and lightmap size %d: using %d", si,
                                   raw.surfaces.size() > 1 ? format(" with %zu more", raw.surfaces.size() - 1).c_str() : "",
                                   ss, maxSize, raw.sampleSize));
        }
        finishRaw(raw, extent, true);
        layout.raws.push_back(std::move(raw));
    }
}

// A patch (mapped by its rows and columns) or a non-planar surface
// (projected along its axis), alone in its raw lightmap.
RawLightmap singleRaw(const Bsp& b, const std::vector<SurfaceSettings>& settings, uint32_t si, int maxSize,
                      int projectedMax, LightmapLayout& layout) {
    const BspSurface& s = b.surfaces[si];
    RawLightmap raw;
    raw.sampleSize = settings[si].sampleSize;
    raw.surfaces.push_back(si);
    if (s.surfaceType == SurfacePatch && !settings[si].projectedPatch) {
        raw.patch = true;
        // q3map2 sizes it from its light mesh's extent, at least a luxel a
        // control column and row and at most a page a side (a patch's sample
        // size never grows), and maps its luxels from that mesh. The control
        // grid's (column, row) rides through the mesh in the lightmap
        // coordinates, which the lightmap is linear in.
        std::vector<BspDrawVert> control(b.drawVerts.begin() + s.firstVert, b.drawVerts.begin() + s.firstVert + s.numVerts);
        for (int k = 0; k < s.numVerts; ++k) {
            control[size_t(k)].lightmap[0] = float(k % s.patchWidth);
            control[size_t(k)].lightmap[1] = float(k / s.patchWidth);
        }
        raw.patchMesh = q3map2LightMesh(control.data(), s.patchWidth, s.patchHeight);
        const MeshSpan span = meshSpan(raw.patchMesh);
        const float ss = float(std::max(1, raw.sampleSize));
        raw.width = std::min(maxSize, std::max(s.patchWidth, int(std::ceil(span.alongRows / ss)) + 1));
        raw.height = std::min(maxSize, std::max(s.patchHeight, int(std::ceil(span.alongColumns / ss)) + 1));
        const float toX = float(raw.width - 1) / float(s.patchWidth - 1), toY = float(raw.height - 1) / float(s.patchHeight - 1);
        for (BspDrawVert& v : raw.patchMesh.verts) {
            v.lightmap[0] *= toX;
            v.lightmap[1] *= toY;
        }
    } else {
        raw.axis = settings[si].axis;
        projectionAxes(raw.axis, raw.sAxis, raw.tAxis);
        Extent e = surfaceExtent(b, s, raw.sAxis, raw.tAxis);
        if (growToFit(raw.sampleSize, projectedMax, [&](int s2) { return std::make_pair(e.width(s2), e.height(s2)); }))
            ++layout.grownSurfaces;
        raw.planeless = !hasPlane(s);
        finishRaw(raw, e, !raw.planeless);
    }
    return raw;
}

// How near a luxel's sample its shadow rays ignore what they meet (q3map2's
// radius for luxels and vertexes alike).
constexpr float kLuxelInhibitRadius = 1.5f;

// The per-lightmap settings from its first surface.
void rawSettings(const SurfaceSettings& ss, RawLightmap& raw) {
    raw.shader = ss.shader;
    raw.sampleOffset = ss.shader ? ss.shader->lightmapSampleOffset : 1.0f;
    raw.brightness = ss.shader ? ss.shader->lightmapBrightness : 1.0f;
    raw.flags.receiveShadows = ss.receiveShadows;
    raw.flags.forceSunlight = ss.shader && ss.shader->forceSunlight;
    raw.flags.twoSided = ss.shader && ss.shader->twoSided;
    // The faces a sample sits against in a corner do not shadow it.
    raw.flags.inhibitRadius = kLuxelInhibitRadius;
    raw.flags.bumped = ss.bumped;
    raw.flags.texS = ss.texS;
    raw.flags.texT = ss.texT;
    raw.collisionOnly = ss.collisionOnly;
    raw.planeNormal = ss.planeNormal;
}

// One triangle of surface `si` on the raw lightmap: corners in luxels and
// in the world, their normals (a face's shading normals, a patch mesh's
// own) and the triangle's plane from its corners in q3map2's order.
LightmapTriangle lightmapTriangle(const Bsp& b, const RawLightmap& raw, uint32_t si, const SurfaceTriangle& tri,
                                  bool fromMesh, const std::vector<Vec3f>* normals, const glm::vec3& planeNormal) {
    const BspSurface& s = b.surfaces[si];
    LightmapTriangle t;
    t.surface = si;
    for (int c = 0; c < 3; ++c) {
        const BspDrawVert& dv = *tri.v[c];
        t.w[c] = gv(dv.xyz);
        if (fromMesh) {
            t.p[c] = raw.pointLuxel(t.w[c]);
            t.n[c] = gv(dv.normal);
        } else {
            t.p[c] = raw.vertexLuxel(b, si, tri.index[c]);
            t.n[c] = gv(normals ? (*normals)[size_t(s.firstVert + tri.index[c])] : dv.normal);
        }
        if (glm::length(t.n[c]) < 0.5f) t.n[c] = planeNormal;
        else t.n[c] = glm::normalize(t.n[c]);
    }
    const glm::vec3 cr = glm::cross(t.w[2] - t.w[0], t.w[1] - t.w[0]);
    if (glm::length(cr) > 0) t.plane = glm::normalize(cr);
    return t;
}

// The settings, and the triangles that map luxels onto the lightmap's
// surfaces (not for a patch mapped by its rows and columns).
void completeRaw(const Bsp& b, const std::vector<SurfaceSettings>& settings, const std::vector<Vec3f>* normals,
                 RawLightmap& raw) {
    const SurfaceSettings& ss = settings[raw.surfaces.front()];
    rawSettings(ss, raw);
    if (raw.patch) return;
    for (uint32_t si : raw.surfaces) {
        const BspSurface& s = b.surfaces[si];
        const bool fromMesh = s.surfaceType == SurfacePatch;
        // A projected patch maps luxels from its tessellated mesh.
        auto mesh = [&] { return q3map2LightMesh(&b.drawVerts[size_t(s.firstVert)], s.patchWidth, s.patchHeight); };
        forEachTriangle(b, s, mesh, [&](const SurfaceTriangle& tri) {
            const LightmapTriangle t = lightmapTriangle(b, raw, si, tri, fromMesh, normals, ss.planeNormal);
            // q3map2 maps no luxel from a plane-less surface's triangle
            // without a plane, or whose plane contains the projection axis.
            if (raw.planeless && (t.plane == glm::vec3(0) || t.plane[raw.axis] == 0)) return;
            raw.tris.push_back(t);
        });
    }
}

}  // namespace

LightmapLayout layoutLightmaps(const Bsp& b, const std::vector<SurfaceSettings>& settings, const LayoutSettings& opt,
                               Log& log, const std::vector<Vec3f>* normals) {
    LightmapLayout layout;
    layout.surfaceRaw.assign(b.surfaces.size(), -1);
    const int maxSize = std::max(4, opt.lightmapSize);
    // -rawlightmapsizelimit: projected lightmaps (not patches mapped by
    // their rows and columns) at most that many luxels a side.
    const int projectedMax = opt.rawSizeLimit > 0 ? std::min(maxSize, std::max(2, opt.rawSizeLimit)) : maxSize;
    std::map<PlaneKey, std::vector<uint32_t>> groups;
    std::vector<uint32_t> singles;
    groupSurfaces(b, settings, groups, singles);
    for (auto& [key, members] : groups)
        mergeTouching(b, settings, members, std::get<2>(key), projectedMax, opt, log, layout);
    for (uint32_t si : singles) layout.raws.push_back(singleRaw(b, settings, si, maxSize, projectedMax, layout));
    // Deterministic order (by first surface), then the surface -> raw map.
    std::sort(layout.raws.begin(), layout.raws.end(),
              [](const RawLightmap& x, const RawLightmap& y) { return x.surfaces.front() < y.surfaces.front(); });
    for (size_t r = 0; r < layout.raws.size(); ++r) {
        RawLightmap& raw = layout.raws[r];
        for (uint32_t si : raw.surfaces) layout.surfaceRaw[si] = int32_t(r);
        completeRaw(b, settings, normals, raw);
        raw.nudgeOutOfSolid = !opt.dark;
        raw.extraVisNudge = opt.extraVisNudge;
    }
    return layout;
}

namespace {

struct Shelf {
    int y, height, x;
};
struct Page {
    std::vector<Shelf> shelves;
    int nextY = 0;
};

// The tightest shelf of one page that takes w x h, else a new shelf below.
bool placeOnPage(Page& pg, int size, int w, int h, int& px, int& py) {
    int bestShelf = -1;
    for (size_t s = 0; s < pg.shelves.size(); ++s) {
        const Shelf& sh = pg.shelves[s];
        if (sh.height >= h && sh.x + w <= size && (bestShelf < 0 || sh.height < pg.shelves[size_t(bestShelf)].height))
            bestShelf = int(s);
    }
    if (bestShelf >= 0) {
        Shelf& sh = pg.shelves[size_t(bestShelf)];
        px = sh.x;
        py = sh.y;
        sh.x += w;
        return true;
    }
    if (pg.nextY + h <= size && w <= size) {
        pg.shelves.push_back({pg.nextY, h, w});
        px = 0;
        py = pg.nextY;
        pg.nextY += h;
        return true;
    }
    return false;
}

// First fit over pages (`preferred` tried first when given); new pages open
// as needed.
bool placeRect(std::vector<Page>& pages, int size, int w, int h, int& page, int& px, int& py, int preferred = -1) {
    if (preferred >= 0 && size_t(preferred) < pages.size() && placeOnPage(pages[size_t(preferred)], size, w, h, px, py)) {
        page = preferred;
        return true;
    }
    for (size_t p = 0;; ++p) {
        if (p == pages.size()) pages.emplace_back();
        if (placeOnPage(pages[p], size, w, h, px, py)) {
            page = int(p);
            return true;
        }
        if (pages[p].shelves.empty()) return false;  // does not fit an empty page
    }
}

}  // namespace

namespace {

// One raw lightmap (or one of its styled lightmaps) as bytes, and where it went.
struct Encoded {
    size_t raw = 0;       // its raw lightmap
    const LuxelStore* store = nullptr;
    int slot = 0, style = 0;  // 0: static light
    int w = 0, h = 0;
    std::vector<uint8_t> rgb, dir;
    std::vector<float> hdrDir;  // with -deluxe and -hdr: unit directions
    int page = -1, x = 0, y = 0;
    int sameAs = -1;
    bool uniform = false;
    bool byVertex = false;  // -approx: drawn by vertex light, no page
};

// What the storage steps share: the inputs and the linear value of an
// encoded texel (1.0 = byte 255), read from the store rather than kept (a
// collapsed lightmap's one texel is luxel 0).
struct StoreContext {
    const LightmapLayout& layout;
    const std::vector<Encoded>& enc;
    const StoreSettings& opt;
    const ColorConversion& cc;
    bool collapse;
    float scale(size_t e) const { return layout.raws[enc[e].raw].brightness * opt.brightness; }
    float linear(size_t e, size_t i, int c) const { return enc[e].store->light[i][c] * scale(e) / 255.0f; }
    // Basis direction b's value, the flat one where the surface is not bumped.
    float linearBasis(size_t e, size_t b, size_t i, int c) const {
        const LuxelStore& st = *enc[e].store;
        return (st.bumped() ? st.basis[b][i][c] : st.light[i][c]) * scale(e) / 255.0f;
    }
};

// Bytes (and deluxe directions) of encoded lightmap r; a uniform lightmap,
// equal in bytes and within one byte step in floats (so a saturated one
// keeps its HDR detail; the decision does not depend on -hdr), becomes one
// texel.
void encodeRaw(const StoreContext& ctx, size_t r, Encoded& e) {
    const RawLightmap& raw = ctx.layout.raws[e.raw];
    const LuxelStore& st = *e.store;
    e.w = raw.width;
    e.h = raw.height;
    e.rgb.resize(raw.luxelCount() * 3);
    float scale = ctx.scale(r);
    for (size_t i = 0; i < raw.luxelCount(); ++i) {
        auto b = colorToBytes(st.light[i], scale, ctx.cc);
        std::memcpy(&e.rgb[i * 3], b.data(), 3);
    }
    if (ctx.opt.deluxe) {
        e.dir.resize(raw.luxelCount() * 3);
        if (ctx.opt.hdr) e.hdrDir.resize(raw.luxelCount() * 3);
        for (size_t i = 0; i < raw.luxelCount(); ++i) {
            glm::vec3 d = st.dir[i];
            float l = glm::length(d);
            d = l > 1e-8f ? d / l : raw.samples[i].normal;
            if (ctx.opt.tangentDeluxe) d = deluxeTangentSpace(raw.samples[i].normal, d);
            if (ctx.opt.hdr)
                for (int c = 0; c < 3; ++c) e.hdrDir[i * 3 + size_t(c)] = d[c];
            for (int c = 0; c < 3; ++c) e.dir[i * 3 + size_t(c)] = uint8_t(std::clamp(d[c] * 127.5f + 127.5f, 0.0f, 255.0f));
        }
    }
    // A bumped lightmap keeps every texel: its basis light varies where the flat light may not.
    if (!ctx.collapse || st.bumped()) return;
    bool uniform = true;
    for (size_t i = 1; i < raw.luxelCount() && uniform; ++i) {
        uniform = std::memcmp(&e.rgb[0], &e.rgb[i * 3], 3) == 0;
        for (int c = 0; c < 3 && uniform; ++c) uniform = std::fabs(ctx.linear(r, i, c) - ctx.linear(r, 0, c)) * 255 <= 1;
    }
    if (uniform && raw.luxelCount() > 1) {
        e.uniform = true;
        e.w = e.h = 1;
        e.rgb.resize(3);
        if (ctx.opt.debugUniform) {  // -debug: one-colour lightmaps red
            auto red = colorToBytes(glm::vec3(255, 0, 0), 1.0f, ctx.cc);
            std::memcpy(e.rgb.data(), red.data(), 3);
        }
    }
}

// Identical lightmaps (equal bytes, floats within a byte step) share the
// first one's place. Returns how many were shared.
size_t shareIdentical(const StoreContext& ctx, std::vector<Encoded>& enc) {
    size_t shared = 0;
    std::unordered_map<std::string, int> seen;
    for (size_t r = 0; r < enc.size(); ++r) {
        if (enc[r].store->bumped() || enc[r].byVertex || enc[r].slot) continue;  // its basis light is its own; no page
        std::string key = format("%dx%d:", enc[r].w, enc[r].h) + std::string(enc[r].rgb.begin(), enc[r].rgb.end());
        auto [it, fresh] = seen.emplace(std::move(key), int(r));
        if (fresh) continue;
        const size_t first = size_t(it->second), texels = size_t(enc[r].w) * size_t(enc[r].h);
        bool close = true;
        for (size_t i = 0; i < texels && close; ++i)
            for (int c = 0; c < 3 && close; ++c) close = std::fabs(ctx.linear(first, i, c) - ctx.linear(r, i, c)) * 255 <= 1;
        if (close) {
            enc[r].sameAs = it->second;
            ++shared;
        }
    }
    return shared;
}

// Places every unshared lightmap on a page, tall ones first, then the
// styled lightmaps, each on its static lightmap's page where it fits;
// returns the order they were placed in and fills the page count and used
// texels.
std::vector<size_t> packPages(std::vector<Encoded>& enc, int pageSize, size_t& pageCount, size_t& usedTexels) {
    std::vector<size_t> order;
    for (size_t r = 0; r < enc.size(); ++r)
        if (enc[r].sameAs < 0 && !enc[r].byVertex) order.push_back(r);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if ((enc[a].slot != 0) != (enc[b].slot != 0)) return enc[a].slot == 0;
        return enc[a].h != enc[b].h ? enc[a].h > enc[b].h : enc[a].w > enc[b].w;
    });
    std::vector<Page> pages;
    for (size_t r : order) {
        Encoded& e = enc[r];
        const int preferred = e.slot ? enc[e.raw].page : -1;
        if (!placeRect(pages, pageSize, e.w, e.h, e.page, e.x, e.y, preferred))
            throw std::runtime_error(format("lightmap of %dx%d does not fit a %d page", e.w, e.h, pageSize));
        usedTexels += size_t(e.w) * size_t(e.h);
    }
    pageCount = pages.size();
    return order;
}

// Copies each placed lightmap into its page (bytes, deluxe bytes, and with
// -hdr the linear values and directions).
void fillPages(const StoreContext& ctx, const std::vector<Encoded>& enc, const std::vector<size_t>& order,
               StoredLightmaps& out) {
    const int P = out.pageSize;
    const bool deluxe = ctx.opt.deluxe, hdr = ctx.opt.hdr;
    for (size_t r : order) {
        const Encoded& e = enc[r];
        for (int y = 0; y < e.h; ++y) {
            const size_t at = (size_t(e.y + y) * size_t(P) + size_t(e.x)) * 3;
            std::memcpy(&out.pages[size_t(e.page)][at], &e.rgb[size_t(y * e.w) * 3], size_t(e.w) * 3);
            if (deluxe) std::memcpy(&out.deluxePages[size_t(e.page)][at], &e.dir[size_t(y * e.w) * 3], size_t(e.w) * 3);
            if (hdr) {
                float* row = &out.hdrPages[size_t(e.page)][at];
                for (int x = 0; x < e.w; ++x)
                    for (int c = 0; c < 3; ++c) row[x * 3 + c] = ctx.linear(r, size_t(y * e.w + x), c);
                if (deluxe)
                    std::memcpy(&out.hdrDeluxePages[size_t(e.page)][at], &e.hdrDir[size_t(y * e.w) * 3],
                                size_t(e.w) * 3 * sizeof(float));
                if (ctx.opt.rnm)
                    for (size_t b = 0; b < 3; ++b) {
                        float* brow = &out.hdrBasisPages[b][size_t(e.page)][at];
                        for (int x = 0; x < e.w; ++x)
                            for (int c = 0; c < 3; ++c) brow[x * 3 + c] = ctx.linearBasis(r, b, size_t(y * e.w + x), c);
                    }
            }
        }
    }
}

// -fill and -fillpink: the texels no lightmap took, grown into from their
// neighbours (light and deluxe pages) or painted magenta (light pages), as
// q3map2 does (-fill wins when both are given).
void fillUnused(const std::vector<Encoded>& enc, const std::vector<size_t>& order, StoredLightmaps& out, bool fill) {
    const int P = out.pageSize;
    std::vector<std::vector<uint8_t>> used(out.pages.size(), std::vector<uint8_t>(size_t(P) * size_t(P), 0));
    for (size_t r : order) {
        const Encoded& e = enc[r];
        for (int y = 0; y < e.h; ++y)
            for (int x = 0; x < e.w; ++x) used[size_t(e.page)][size_t(e.y + y) * size_t(P) + size_t(e.x + x)] = 1;
    }
    static const uint8_t kPink[3] = {255, 0, 255};
    for (size_t p = 0; p < out.pages.size(); ++p) {
        if (!fill) {
            paintUnusedTexels(out.pages[p], used[p], P, kPink);
            continue;
        }
        fillUnusedTexels(out.pages[p], used[p], P);
        if (p < out.deluxePages.size()) fillUnusedTexels(out.deluxePages[p], used[p], P);
    }
}

// Drawvert lightmap coordinates and surface page numbers; every surface
// without a lightmap is marked vertex lit, as q3map2 marks it.
void writeSurfaceLightmaps(Bsp& bsp, const StoreContext& ctx, const std::vector<Encoded>& enc, int pageSize) {
    for (BspSurface& s : bsp.surfaces) s.lightmapNum = kLightmapByVertex;
    for (size_t r = 0; r < ctx.layout.raws.size(); ++r) {  // the first encoded lightmaps are the raws' static ones
        const RawLightmap& raw = ctx.layout.raws[r];
        if (enc[r].byVertex) continue;  // its surfaces stay vertex lit
        const Encoded& e = enc[enc[r].sameAs >= 0 ? size_t(enc[r].sameAs) : r];
        int pageNum = ctx.opt.deluxe ? e.page * 2 + (ctx.opt.debugDeluxe ? 1 : 0) : e.page;
        for (uint32_t si : raw.surfaces) {
            BspSurface& s = bsp.surfaces[si];
            s.lightmapNum = pageNum;
            for (int v = 0; v < s.numVerts; ++v) {
                BspDrawVert& dv = bsp.drawVerts[size_t(s.firstVert + v)];
                glm::vec2 l = e.w == 1 && e.h == 1 ? glm::vec2(0) : raw.vertexLuxel(bsp, si, v);
                dv.lightmap[0] = (float(e.x) + l.x + 0.5f) / float(pageSize);
                dv.lightmap[1] = (float(e.y) + l.y + 0.5f) / float(pageSize);
            }
        }
    }
}

}  // namespace

namespace {

// The shader lump's entry of this name and flags (any case), added when the
// lump has none, as q3map2 emits shaders.
int32_t emitShader(Bsp& bsp, const std::string& name, int32_t contents, int32_t surfaceFlags) {
    for (size_t k = 0; k < bsp.shaders.size(); ++k)
        if (bsp.shaders[k].contentFlags == contents && bsp.shaders[k].surfaceFlags == surfaceFlags &&
            toLower(bsp.shaders[k].nameString()) == toLower(name))
            return int32_t(k);
    BspShader added{};
    std::memcpy(added.name, name.data(), std::min(name.size(), sizeof(added.name) - 1));
    added.contentFlags = contents;
    added.surfaceFlags = surfaceFlags;
    bsp.shaders.push_back(added);
    return int32_t(bsp.shaders.size() - 1);
}

// Surfaces put before all others (in no model): every surface index in the
// BSP moves up by their count.
void prependSurfaces(Bsp& bsp, const std::vector<BspSurface>& first) {
    const int32_t n = int32_t(first.size());
    bsp.surfaces.insert(bsp.surfaces.begin(), first.begin(), first.end());
    for (int32_t& i : bsp.leafSurfaces) i += n;
    for (BspModel& m : bsp.models) m.firstSurface += n;
    if (!bsp.raven.surfaces.empty()) {
        RavenSurface unused{};
        std::memset(unused.lightmapStyles, 255, sizeof(unused.lightmapStyles));
        std::memset(unused.vertexStyles, 255, sizeof(unused.vertexStyles));
        for (int32_t& l : unused.lightmapNum) l = kLightmapByVertex;
        bsp.raven.surfaces.insert(bsp.raven.surfaces.begin(), size_t(n), unused);
    }
    for (int32_t& i : bsp.raven.brushSideSurfaces)
        if (i >= 0) i += n;
}

// q3map2's companions of custom-shader pages: shaders maps/<map>/nomipmapsN
// that load the pages without mipmaps (8 stages of animMap over 8 pages
// each), drawn by flare surfaces put first in the surface list so the engine
// loads them before the pages' other users. Returns their script text.
}  // namespace

std::string addNomipmapSurfaces(Bsp& bsp, const std::string& mapName, const std::set<int>& pages) {
    if (pages.empty()) return {};
    const std::string dir = "maps/" + mapName + "/";
    std::string out = "\n// Each page's image loaded without mipmaps:\n\n";
    size_t shaders = 0;
    for (auto it = pages.begin(); it != pages.end();) {
        out += format("%snomipmaps%zu\n{\n\tnomipmaps\n", dir.c_str(), shaders++);
        for (int stage = 0; stage < 8 && it != pages.end(); ++stage) {
            out += "\t{\n\t\tanimmap .0042";
            for (int k = 0; k < 8 && it != pages.end(); ++k, ++it) out += format(" %slm_%04d.tga", dir.c_str(), *it);
            out += "\n\t}\n";
        }
        out += "}\n\n";
    }
    std::vector<BspSurface> flares(shaders);
    for (size_t k = 0; k < shaders; ++k) {
        flares[k] = BspSurface{};
        flares[k].shaderNum = emitShader(bsp, format("%snomipmaps%zu", dir.c_str(), k), 1, 0);
        flares[k].fogNum = -1;
        flares[k].surfaceType = SurfaceFlare;
        flares[k].lightmapNum = kLightmapByVertex;
    }
    prependSurfaces(bsp, flares);
    return out;
}

namespace {

// The custom shader `name` for surface s, emitted with its shader's flags;
// refuses a name longer than the BSP holds.
void useCustomShader(Bsp& bsp, BspSurface& s, const std::string& name) {
    if (name.size() >= sizeof(BspShader::name))
        throw std::runtime_error(format("custom shader name %s is longer than the %zu characters a BSP holds: "
                                        "shorten the map's name", name.c_str(), sizeof(BspShader::name) - 1));
    const BspShader& own = bsp.shaders[size_t(s.shaderNum)];
    s.shaderNum = emitShader(bsp, name, own.contentFlags, own.surfaceFlags);
}

}  // namespace

int externalPageNumber(const StoredLightmaps& stored, int page, bool allExternal, bool deluxe) {
    int n = page;
    if (!allExternal) n = int(std::distance(stored.stylePages.begin(), stored.stylePages.lower_bound(page)));
    return deluxe ? 2 * n : n;
}

std::vector<uint8_t> addStyleShaders(Bsp& bsp, const std::vector<SurfaceSettings>& settings,
                                     const LightmapLayout& layout, const StoredLightmaps& stored,
                                     const StyleShaderSettings& opt, CustomShaders& custom) {
    std::vector<uint8_t> styledSurface(bsp.surfaces.size(), 0);
    std::vector<std::vector<const StyledPlacement*>> byRaw(layout.raws.size());
    for (const StyledPlacement& p : stored.styled) byRaw[p.raw].push_back(&p);
    for (size_t r = 0; r < layout.raws.size(); ++r) {
        if (byRaw[r].empty()) continue;
        const float P = float(stored.pageSize);
        for (uint32_t si : layout.raws[r].surfaces) {
            BspSurface& s = bsp.surfaces[si];
            if (s.lightmapNum < 0 || si >= settings.size() || !settings[si].shader || s.shaderNum < 0 ||
                size_t(s.shaderNum) >= bsp.shaders.size())
                continue;
            styledSurface[si] = 1;
            const ShaderInfo& shader = *settings[si].shader;
            std::vector<StyleStage> stages;
            for (const StyledPlacement* p : byRaw[r]) {
                StyleStage st;
                st.map = p->page == p->basePage
                             ? std::string("$lightmap")
                             : format("maps/%s/lm_%04d.tga", opt.mapName.c_str(),
                                      externalPageNumber(stored, p->page, opt.allExternal, opt.deluxe));
                st.style = p->style;
                st.rgbGen = styleRgbGen(opt.world, p->style);
                st.alphaGen = styleAlphaGen(opt.world, p->style);
                st.depthEqual = shader.styleMarker == 2;
                st.ds = float(p->x - p->baseX) / P;
                st.dt = float(p->y - p->baseY) / P;
                stages.push_back(st);
            }
            const std::string name = custom.make(shader, shader.styleMarker == 2 ? "q3map_styleMarker2" : "q3map_styleMarker",
                                                 styleStagesText(stages));
            if (!name.empty()) useCustomShader(bsp, s, name);
        }
    }
    return styledSurface;
}

void referencePagesByShaders(Bsp& bsp, const std::vector<SurfaceSettings>& settings, const std::string& mapName,
                             CustomShaders& custom, std::set<int>& pages, const std::vector<uint8_t>& skip) {
    for (size_t i = 0; i < bsp.surfaces.size(); ++i) {
        BspSurface& s = bsp.surfaces[i];
        if (s.lightmapNum < 0 || (i < skip.size() && skip[i])) continue;
        const int page = s.lightmapNum;
        s.lightmapNum = kLightmapByVertex;
        if (i >= settings.size() || !settings[i].shader || s.shaderNum < 0 || size_t(s.shaderNum) >= bsp.shaders.size())
            continue;
        const std::string name = custom.make(*settings[i].shader, "$lightmap",
                                             format("maps/%s/lm_%04d.tga\n\t\ttcgen lightmap", mapName.c_str(), page));
        if (name.empty()) continue;
        useCustomShader(bsp, s, name);
        pages.insert(page);
    }
}

StoredLightmaps storeLightmaps(Bsp& bsp, const LightmapLayout& layout, const std::vector<LuxelStore>& stores,
                               const StoreSettings& opt, const ColorConversion& cc, ThreadPool* pool,
                               const std::vector<uint8_t>* byVertex, const std::vector<std::vector<StyledStore>>* styled) {
    StoredLightmaps out;
    out.pageSize = opt.lightmapSize;
    const int P = out.pageSize;
    // The raws' static lightmaps first, then their styled ones.
    std::vector<Encoded> enc(layout.raws.size());
    for (size_t r = 0; r < enc.size(); ++r) {
        enc[r].raw = r;
        enc[r].store = &stores[r];
    }
    bool anyStyled = false;
    if (styled)
        for (size_t r = 0; r < styled->size() && r < layout.raws.size(); ++r)
            for (size_t k = 0; k < (*styled)[r].size(); ++k) {
                Encoded e;
                e.raw = r;
                e.store = (*styled)[r][k].store;
                e.slot = int(k) + 1;
                e.style = (*styled)[r][k].style;
                enc.push_back(e);
                anyStyled = true;
            }
    // As q3map2: a map with styled light collapses no lightmap.
    const StoreContext ctx{layout, enc, opt, cc, !opt.noCollapse && !opt.deluxe && !anyStyled};
    auto encode = [&](size_t r, unsigned) { encodeRaw(ctx, r, enc[r]); };
    if (pool) pool->forEach(enc.size(), encode, 8);
    else
        for (size_t r = 0; r < enc.size(); ++r) encode(r, 0);
    if (byVertex)
        for (size_t r = 0; r < layout.raws.size() && r < byVertex->size(); ++r) enc[r].byVertex = (*byVertex)[r] != 0;
    for (const Encoded& e : enc) out.collapsedUniform += e.uniform;
    if (ctx.collapse) out.shared = shareIdentical(ctx, enc);
    size_t pageCount = 0;
    std::vector<size_t> order = packPages(enc, P, pageCount, out.usedTexels);
    const size_t pageFloats = size_t(P) * size_t(P) * 3;
    out.pages.assign(pageCount, std::vector<uint8_t>(pageFloats, 0));
    if (opt.deluxe) out.deluxePages.assign(pageCount, std::vector<uint8_t>(pageFloats, 127));
    if (opt.hdr) {
        out.hdrPages.assign(pageCount, std::vector<float>(pageFloats, 0.0f));
        if (opt.deluxe) out.hdrDeluxePages.assign(pageCount, std::vector<float>(pageFloats, 0.0f));
        if (opt.rnm)
            for (auto& b : out.hdrBasisPages) b.assign(pageCount, std::vector<float>(pageFloats, 0.0f));
    }
    fillPages(ctx, enc, order, out);
    if (opt.fill || opt.fillPink) fillUnused(enc, order, out, opt.fill);
    writeSurfaceLightmaps(bsp, ctx, enc, P);
    for (size_t k = layout.raws.size(); k < enc.size(); ++k) {
        const Encoded& e = enc[k];
        const Encoded& base = enc[e.raw];
        out.styled.push_back({e.raw, e.slot, e.style, e.page, e.x, e.y, base.page, base.x, base.y});
        out.stylePages.insert(e.page);
    }
    return out;
}

}  // namespace q3
