#include "bsp_brushes.h"

#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "common/strings.h"

namespace q3 {

namespace {

constexpr double kNormalEpsilon = 1e-5, kDistEpsilon = 0.01;

glm::dvec3 snapNormal(glm::dvec3 n) {
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(n[i] - 1) < kNormalEpsilon) return glm::dvec3(i == 0, i == 1, i == 2);
        if (std::fabs(n[i] + 1) < kNormalEpsilon) return -glm::dvec3(i == 0, i == 1, i == 2);
    }
    return n;
}

double snapDist(double d) {
    double r = std::round(d);
    return std::fabs(d - r) < kDistEpsilon ? r : d;
}

}  // namespace

int PlaneSet::find(const glm::dvec3& normalIn, double distIn) {
    glm::dvec3 n = snapNormal(normalIn);
    double d = snapDist(distIn);
    auto key = [](double dist) { return uint64_t(int64_t(std::floor(std::fabs(dist)))); };
    for (int64_t k = int64_t(key(d)) - 1; k <= int64_t(key(d)) + 1; ++k) {
        auto it = buckets_.find(uint64_t(k));
        if (it == buckets_.end()) continue;
        for (int i : it->second) {
            glm::dvec3 pn = normal(i);
            if (std::fabs(pn.x - n.x) < kNormalEpsilon && std::fabs(pn.y - n.y) < kNormalEpsilon &&
                std::fabs(pn.z - n.z) < kNormalEpsilon && std::fabs(planes_[size_t(i)].dist - d) < kDistEpsilon)
                return i;
        }
    }
    int index = int(planes_.size());
    planes_.push_back({{float(n.x), float(n.y), float(n.z)}, float(d)});
    planes_.push_back({{float(-n.x), float(-n.y), float(-n.z)}, float(-d)});
    buckets_[key(d)].push_back(index);
    buckets_[key(d)].push_back(index + 1);
    return index;
}

glm::dvec3 PlaneSet::normal(int i) const {
    const BspPlane& p = planes_[size_t(i)];
    return {p.normal.x, p.normal.y, p.normal.z};
}

namespace {

// Names a brush in warnings: the file line and its place in the map.
struct BrushPlace {
    const std::string& source;
    int line;
    size_t brush, entity;
    std::string where() const { return format("%s:%d: brush %zu of entity %zu", source.c_str(), line, brush, entity); }
};

// The brush's sides, one per plane, in file order; none when two sides face
// each other on one plane (the brush then encloses no volume).
std::vector<BuildSide> planeSides(const MapBrush& mb, PlaneSet& planes, const ShaderResolver& shaders,
                                  const BrushPlace& place, Log& log) {
    std::vector<BuildSide> sides;
    for (const MapBrushSide& ms : mb.sides) {
        glm::dvec3 n;
        double d;
        if (!sidePlane(ms, n, d)) {
            log.warning(place.where() + ": a side's three points are in a line; side ignored");
            continue;
        }
        int pn = planes.find(n, d);
        bool dup = false, opposite = false;
        for (const BuildSide& s : sides) {
            dup |= s.planeNum == pn;
            opposite |= s.planeNum == (pn ^ 1);
        }
        if (dup) {
            log.warning(place.where() + ": two sides on the same plane; the second is ignored");
            continue;
        }
        if (opposite) return {};
        BuildSide s;
        s.planeNum = pn;
        s.shader = shaders(ms.shader);
        s.source = &ms;
        sides.push_back(std::move(s));
    }
    return sides;
}

// Faces: each side's plane clipped by all the others. Sets the brush's bounds
// around the faces and returns how many sides keep one.
int clipFaces(std::vector<BuildSide>& sides, const PlaneSet& planes, BuildBrush& b) {
    b.mins = glm::dvec3(1e30);
    b.maxs = glm::dvec3(-1e30);
    int faces = 0;
    for (BuildSide& s : sides) {
        DWinding w = baseWinding(planes.normal(s.planeNum), planes.dist(s.planeNum));
        for (const BuildSide& o : sides) {
            if (&o == &s || w.empty()) continue;
            w = clipBehind(w, planes.normal(o.planeNum), planes.dist(o.planeNum), 0.001);
        }
        if (w.size() >= 3 && windingArea(w) > 1e-3) {
            s.winding = std::move(w);
            ++faces;
            for (const glm::dvec3& p : s.winding) {
                b.mins = glm::min(b.mins, p);
                b.maxs = glm::max(b.maxs, p);
            }
        }
    }
    return faces;
}

bool reachesPastWorldLimit(const BuildBrush& b) {
    bool huge = false;
    for (int i = 0; i < 3; ++i) huge |= b.mins[i] < -131072 || b.maxs[i] > 131072;
    return huge;
}

// Contents from every side's shader; the brush is opaque when solid and no
// side is translucent.
void resolveContents(BuildBrush& b, const std::vector<BuildSide>& sides, const std::vector<BuildShader>& shaders) {
    b.contents = 0;
    bool translucent = false;
    for (const BuildSide& s : sides) {
        if (s.winding.empty()) continue;
        const BuildShader& sh = shaders[size_t(s.shader)];
        b.contents |= sh.flags.contents;
        translucent |= (sh.flags.contents & flags::ContentsTranslucent) != 0;
        if (b.shader < 0) b.shader = s.shader;
    }
    // A solid side among liquid or clip sides does not make the brush solid.
    if (b.contents & (flags::ContentsWater | flags::ContentsSlime | flags::ContentsLava | flags::ContentsFog |
                      flags::ContentsPlayerClip | flags::ContentsBotClip | flags::ContentsAreaPortal))
        b.contents &= ~flags::ContentsSolid;
    b.opaque = (b.contents & flags::ContentsSolid) && !translucent;
}

// The first six sides: -x +x -y +y -z +z, bevels where the brush has no such
// side; then the other sides that keep a face, in their order.
std::vector<BuildSide> axialFirst(std::vector<BuildSide> sides, const BuildBrush& b, PlaneSet& planes) {
    std::vector<BuildSide> ordered;
    for (int axis = 0; axis < 3; ++axis) {
        for (int dir = -1; dir <= 1; dir += 2) {
            glm::dvec3 n(0);
            n[axis] = dir;
            double d = dir < 0 ? -b.mins[axis] : b.maxs[axis];
            int pn = planes.find(n, d);
            auto it = std::find_if(sides.begin(), sides.end(), [&](const BuildSide& s) { return s.planeNum == pn; });
            if (it != sides.end()) {
                ordered.push_back(std::move(*it));
                sides.erase(it);
            } else {
                BuildSide bev;
                bev.planeNum = pn;
                bev.shader = b.shader;
                bev.bevel = true;
                ordered.push_back(std::move(bev));
            }
        }
    }
    for (BuildSide& s : sides)
        if (!s.winding.empty()) ordered.push_back(std::move(s));
    return ordered;
}

// One map brush as a convex solid owned by entity `owner`; none (with a
// warning) when it is degenerate.
std::optional<BuildBrush> buildBrush(BuildMap& bm, const MapBrush& mb, int owner, const ShaderResolver& shaders,
                                     const BrushPlace& place, Log& log) {
    BuildBrush b;
    b.entity = owner;
    b.mapBrush = int(place.brush);
    b.line = mb.line;
    std::vector<BuildSide> sides = planeSides(mb, bm.planes, shaders, place, log);
    if (clipFaces(sides, bm.planes, b) < 4) {
        log.warning(place.where() + ": the brush encloses no volume; dropped");
        return std::nullopt;
    }
    if (reachesPastWorldLimit(b)) {
        log.warning(place.where() + ": the brush reaches past +-131072 units; dropped");
        return std::nullopt;
    }
    resolveContents(b, sides, bm.shaders);
    b.sides = axialFirst(std::move(sides), b, bm.planes);
    return b;
}

}  // namespace

void buildBrushes(BuildMap& bm, const ShaderResolver& shaders, const std::string& source, Log& log) {
    for (size_t ei = 0; ei < bm.map.entities.size(); ++ei) {
        const MapEntity& ent = bm.map.entities[ei];
        int owner = iequals(ent.classname(), "func_group") ? 0 : int(ei);
        for (size_t bi = 0; bi < ent.brushes.size(); ++bi) {
            const MapBrush& mb = ent.brushes[bi];
            const BrushPlace place{source, mb.line, bi, ei};
            if (std::optional<BuildBrush> b = buildBrush(bm, mb, owner, shaders, place, log))
                bm.brushes.push_back(std::move(*b));
        }
    }
    // World brushes first, then each entity's, keeping file order within each.
    std::stable_sort(bm.brushes.begin(), bm.brushes.end(),
                     [](const BuildBrush& a, const BuildBrush& b) { return a.entity < b.entity; });
}

}  // namespace q3
