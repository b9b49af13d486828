#include "bsp_faces.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "common/strings.h"

namespace q3 {

namespace {

bool boundsOverlap(const BuildBrush& a, const BuildBrush& b, double eps = 0.1) {
    for (int i = 0; i < 3; ++i)
        if (a.mins[i] > b.maxs[i] + eps || b.mins[i] > a.maxs[i] + eps) return false;
    return true;
}

// Parts of `w` (on a face of brush `self`, facing `faceNormal`) outside brush
// `other`; sets `covered` when some part was inside it.
std::vector<DWinding> subtractBrush(const BuildMap& bm, const DWinding& w, const glm::dvec3& faceNormal, int self,
                                    int otherIndex, bool& covered) {
    const BuildBrush& other = bm.brushes[size_t(otherIndex)];
    std::vector<DWinding> outside;
    DWinding rest = w;
    covered = false;
    for (const BuildSide& s : other.sides) {
        glm::dvec3 n = bm.planes.normal(s.planeNum);
        double d = bm.planes.dist(s.planeNum);
        if (classifyWinding(rest, n, d) == PlaneSide::On) {
            // Coplanar faces facing the same way: the earlier brush keeps its face.
            if (glm::dot(n, faceNormal) > 0 && otherIndex > self) return {w};
            continue;  // facing each other (or a later duplicate): inside this plane
        }
        DWinding front, back;
        splitWinding(rest, n, d, kOnPlaneEpsilon, front, back);
        if (!front.empty()) outside.push_back(std::move(front));
        rest = std::move(back);
        if (rest.empty()) return {w};  // wholly outside: keep it uncut
    }
    covered = true;
    return outside;
}

const glm::dvec3* escapeDirections(size_t& count) {
    static std::vector<glm::dvec3> dirs = [] {
        std::vector<glm::dvec3> d;
        for (int x = -1; x <= 1; ++x)
            for (int y = -1; y <= 1; ++y)
                for (int z = -1; z <= 1; ++z)
                    if (x || y || z) d.push_back(glm::normalize(glm::dvec3(x, y, z) + glm::dvec3(0.013, 0.007, 0.011)));
        return d;
    }();
    count = dirs.size();
    return dirs.data();
}

}  // namespace

bool rayEscapes(const BuildMap& bm, const glm::dvec3& origin, const glm::dvec3& dir) {
    for (const BuildBrush& b : bm.brushes) {
        if (b.entity != 0 || !b.opaque) continue;
        double t0 = 0, t1 = 1e9;
        bool hit = true;
        for (const BuildSide& s : b.sides) {
            glm::dvec3 n = bm.planes.normal(s.planeNum);
            double d = bm.planes.dist(s.planeNum);
            double dn = glm::dot(n, dir), dist = glm::dot(n, origin) - d;
            if (std::fabs(dn) < 1e-12) {
                if (dist > 0) {
                    hit = false;
                    break;
                }
                continue;
            }
            double t = -dist / dn;
            if (dn < 0) t0 = std::max(t0, t);
            else t1 = std::min(t1, t);
            if (t0 > t1) {
                hit = false;
                break;
            }
        }
        if (hit) return false;
    }
    return true;
}

namespace {

// The parts of brush `bi`'s side `s` outside every other opaque brush of its
// entity; `cut` is set when some brush covered part of it.
std::vector<DWinding> uncoveredPieces(const BuildMap& bm, size_t bi, const BuildSide& s, bool& cut) {
    const BuildBrush& b = bm.brushes[bi];
    glm::dvec3 n = bm.planes.normal(s.planeNum);
    std::vector<DWinding> pieces = {s.winding};
    cut = false;
    for (size_t oi = 0; oi < bm.brushes.size() && !pieces.empty(); ++oi) {
        const BuildBrush& o = bm.brushes[oi];
        if (oi == bi || !o.opaque || o.entity != b.entity || !boundsOverlap(b, o)) continue;
        std::vector<DWinding> next;
        for (const DWinding& p : pieces) {
            bool covered = false;
            for (DWinding& q : subtractBrush(bm, p, n, int(bi), int(oi), covered)) next.push_back(std::move(q));
            cut |= covered;
        }
        pieces = std::move(next);
    }
    return pieces;
}

// Every drawable brush face cut where other opaque brushes cover it (CSG).
std::vector<FacePiece> uncoveredFaces(const BuildMap& bm, FaceStats& stats) {
    std::vector<FacePiece> out;
    for (size_t bi = 0; bi < bm.brushes.size(); ++bi) {
        const BuildBrush& b = bm.brushes[bi];
        for (size_t si = 0; si < b.sides.size(); ++si) {
            const BuildSide& s = b.sides[si];
            if (s.bevel || s.winding.empty()) continue;
            if (bm.shaders[size_t(s.shader)].flags.surface & flags::SurfNoDraw) continue;
            ++stats.sides;
            bool cut = false;
            std::vector<DWinding> pieces = uncoveredPieces(bm, bi, s, cut);
            if (pieces.empty()) ++stats.hidden;
            else if (cut) ++stats.fragmented;
            for (DWinding& p : pieces)
                if (windingArea(p) > 0.01) out.push_back({int(bi), int(si), std::move(p)});
        }
    }
    return out;
}

// Marks the map leaked by entity `ei` at `o`, which sees the void along `dir`.
void reportLeak(const BuildMap& bm, size_t ei, const glm::dvec3& o, const glm::dvec3& dir, FaceStats& stats, Log& log) {
    const MapEntity& e = bm.map.entities[ei];
    stats.leaked = true;
    stats.leakEntity = int(ei);
    // The leak path for the editor: the straight line from the
    // entity out through the gap it sees the void by.
    glm::dvec3 mins(1e30), maxs(-1e30);
    for (const BuildBrush& brush : bm.brushes) mins = glm::min(mins, brush.mins), maxs = glm::max(maxs, brush.maxs);
    glm::dvec3 outside = o + dir * (glm::length(maxs - mins) + 64.0);
    LogGeometry path;
    path.kind = LogGeometry::Kind::Path;
    path.points = {{float(o.x), float(o.y), float(o.z)}, {float(outside.x), float(outside.y), float(outside.z)}};
    log.geometry(LogLevel::Warning,
                 format("map leaks: entity %zu (%s at %s) sees the void; faces on the outside of the "
                        "map are kept",
                        ei, e.classname().c_str(), e.value("origin").c_str()),
                 path);
}

// Sets stats.leaked when a point entity sees the void along one of the
// `ndir` directions, or when there is no point entity to tell by.
void findLeak(const BuildMap& bm, const glm::dvec3* dirs, size_t ndir, FaceStats& stats, Log& log) {
    size_t pointEntities = 0;
    for (size_t ei = 1; ei < bm.map.entities.size() && !stats.leaked; ++ei) {
        const MapEntity& e = bm.map.entities[ei];
        if (!e.brushes.empty() || !e.patches.empty() || !e.has("origin")) continue;
        ++pointEntities;
        auto v = splitWhitespace(e.value("origin"));
        if (v.size() != 3) continue;
        glm::dvec3 o(parseNumber(v[0]).value_or(0), parseNumber(v[1]).value_or(0), parseNumber(v[2]).value_or(0));
        for (size_t k = 0; k < ndir; ++k)
            if (rayEscapes(bm, o, dirs[k])) {
                reportLeak(bm, ei, o, dirs[k], stats, log);
                break;
            }
    }
    if (!stats.leaked && pointEntities == 0) {
        // Nothing to tell inside from outside by: keep every face.
        stats.leaked = true;
        log.warning("no point entities (player start, lights, ...): cannot tell the inside of the map from the "
                    "outside; faces on the outside are kept");
    }
}

// A world face looks into the void when a ray straight out of it escapes and
// so do at least half of the escape directions above it (cosine 0.1 or more).
bool looksIntoVoid(const BuildMap& bm, const FacePiece& f, const glm::dvec3* dirs, size_t ndir) {
    const BuildBrush& b = bm.brushes[size_t(f.brush)];
    glm::dvec3 n = bm.planes.normal(b.sides[size_t(f.side)].planeNum);
    glm::dvec3 p = windingCenter(f.winding) + n * 0.5;
    if (!rayEscapes(bm, p, n)) return false;
    size_t up = 0, escaped = 0;
    for (size_t k = 0; k < ndir; ++k) {
        if (glm::dot(dirs[k], n) < 0.1) continue;
        ++up;
        escaped += rayEscapes(bm, p, dirs[k]);
    }
    return escaped * 2 >= up;
}

// The faces less the world faces that are the outer skin of a sealed map.
std::vector<FacePiece> withoutOuterSkin(const BuildMap& bm, std::vector<FacePiece> faces, const glm::dvec3* dirs,
                                        size_t ndir, FaceStats& stats) {
    std::vector<FacePiece> kept;
    for (FacePiece& f : faces) {
        if (bm.brushes[size_t(f.brush)].entity != 0) {
            kept.push_back(std::move(f));
            continue;
        }
        if (looksIntoVoid(bm, f, dirs, ndir)) ++stats.outside;
        else kept.push_back(std::move(f));
    }
    return kept;
}

}  // namespace

std::vector<FacePiece> visibleFaces(const BuildMap& bm, FaceStats& stats, Log& log) {
    std::vector<FacePiece> out = uncoveredFaces(bm, stats);
    // A sealed map: no point entity sees the void. Then world faces whose
    // front looks into the void (straight out and most of the half-space
    // above them) are the outer skin of the map and are dropped.
    size_t ndir = 0;
    const glm::dvec3* dirs = escapeDirections(ndir);
    findLeak(bm, dirs, ndir, stats, log);
    if (stats.leaked) return out;
    return withoutOuterSkin(bm, std::move(out), dirs, ndir, stats);
}

}  // namespace q3
