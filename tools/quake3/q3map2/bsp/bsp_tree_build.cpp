#include "bsp_tree_build.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

namespace q3 {

namespace {

// A convex polyhedron as its faces: outward plane numbers and windings.
struct Poly {
    std::vector<int> planes;
    std::vector<DWinding> faces;
    bool empty() const { return faces.size() < 4; }
};

Poly polyFromPlanes(const PlaneSet& ps, const std::vector<int>& planes) {
    Poly p;
    for (size_t i = 0; i < planes.size(); ++i) {
        DWinding w = baseWinding(ps.normal(planes[i]), ps.dist(planes[i]));
        for (size_t j = 0; j < planes.size() && !w.empty(); ++j)
            if (j != i) w = clipBehind(w, ps.normal(planes[j]), ps.dist(planes[j]), 0.001);
        if (w.size() >= 3 && windingArea(w) > 1e-4) {
            p.planes.push_back(planes[i]);
            p.faces.push_back(std::move(w));
        }
    }
    if (p.empty()) p = {};
    return p;
}

PlaneSide classifyPoly(const Poly& p, const glm::dvec3& n, double d, double eps = kOnPlaneEpsilon) {
    bool f = false, b = false;
    for (const DWinding& w : p.faces)
        for (const glm::dvec3& v : w) {
            double t = glm::dot(n, v) - d;
            f |= t > eps;
            b |= t < -eps;
        }
    if (f && b) return PlaneSide::Cross;
    return f ? PlaneSide::Front : b ? PlaneSide::Back : PlaneSide::On;
}

// Front and back parts of `p` across plane `pn`.
void splitPoly(const PlaneSet& ps, const Poly& p, int pn, Poly& front, Poly& back) {
    front = {};
    back = {};
    PlaneSide side = classifyPoly(p, ps.normal(pn), ps.dist(pn));
    if (side == PlaneSide::Front || side == PlaneSide::On) {
        front = p;
        return;
    }
    if (side == PlaneSide::Back) {
        back = p;
        return;
    }
    std::vector<int> fp = p.planes, bp = p.planes;
    fp.push_back(pn ^ 1);
    bp.push_back(pn);
    front = polyFromPlanes(ps, fp);
    back = polyFromPlanes(ps, bp);
}

void polyBounds(const Poly& p, glm::dvec3& mins, glm::dvec3& maxs) {
    mins = glm::dvec3(1e30);
    maxs = glm::dvec3(-1e30);
    for (const DWinding& w : p.faces)
        for (const glm::dvec3& v : w) {
            mins = glm::min(mins, v);
            maxs = glm::max(maxs, v);
        }
}

struct Fragment {
    int brush;
    Poly poly;
};

class TreeBuilder {
public:
    TreeBuilder(BuildMap& bm, BuiltTree& out) : bm_(bm), out_(out) {}

    int build(Poly region, std::vector<Fragment> frags, int depth) {
        out_.depth = std::max(out_.depth, depth);
        int best = -1;
        long bestScore = 0;
        std::set<int> tried;
        for (const Fragment& f : frags) {
            for (int pn : f.poly.planes) {
                int canon = pn & ~1;
                if (!tried.insert(canon).second) continue;
                glm::dvec3 n = bm_.planes.normal(canon);
                double d = bm_.planes.dist(canon);
                if (classifyPoly(region, n, d) != PlaneSide::Cross) continue;
                long splits = 0, front = 0, back = 0;
                for (const Fragment& g : frags) {
                    PlaneSide s = classifyPoly(g.poly, n, d);
                    splits += s == PlaneSide::Cross;
                    front += s == PlaneSide::Front;
                    back += s == PlaneSide::Back;
                }
                bool axial = std::fabs(n.x) == 1 || std::fabs(n.y) == 1 || std::fabs(n.z) == 1;
                long score = splits * 8 + std::labs(front - back) - (axial ? 16 : 0);
                if (best < 0 || score < bestScore || (score == bestScore && canon < best)) {
                    best = canon;
                    bestScore = score;
                }
            }
        }
        if (best < 0 || depth > 1000) return makeLeaf(region, !frags.empty());

        int nodeIndex = int(out_.nodes.size());
        out_.nodes.push_back({});
        out_.nodes[size_t(nodeIndex)].planeNum = best;
        Poly rf, rb;
        splitPoly(bm_.planes, region, best, rf, rb);
        std::vector<Fragment> ff, fb;
        for (Fragment& f : frags) {
            Poly pf, pb;
            splitPoly(bm_.planes, f.poly, best, pf, pb);
            if (!pf.empty()) ff.push_back({f.brush, std::move(pf)});
            if (!pb.empty()) fb.push_back({f.brush, std::move(pb)});
        }
        frags.clear();
        int front = build(std::move(rf), std::move(ff), depth + 1);
        int back = build(std::move(rb), std::move(fb), depth + 1);
        TreeNode& node = out_.nodes[size_t(nodeIndex)];
        node.children[0] = front;
        node.children[1] = back;
        glm::dvec3 mins(1e30), maxs(-1e30);
        for (int c : {front, back}) {
            const glm::dvec3& cmin = c >= 0 ? out_.nodes[size_t(c)].mins : out_.leafs[size_t(-c - 1)].mins;
            const glm::dvec3& cmax = c >= 0 ? out_.nodes[size_t(c)].maxs : out_.leafs[size_t(-c - 1)].maxs;
            mins = glm::min(mins, cmin);
            maxs = glm::max(maxs, cmax);
        }
        node.mins = mins;
        node.maxs = maxs;
        return nodeIndex;
    }

private:
    int makeLeaf(const Poly& region, bool opaque) {
        TreeLeaf leaf;
        leaf.opaque = opaque;
        if (region.empty()) leaf.mins = leaf.maxs = glm::dvec3(0);
        else polyBounds(region, leaf.mins, leaf.maxs);
        out_.leafs.push_back(std::move(leaf));
        (opaque ? out_.opaqueLeafs : out_.emptyLeafs)++;
        return -int(out_.leafs.size());
    }

    BuildMap& bm_;
    BuiltTree& out_;
};

// Leafs reached by a set of points: both sides where they straddle a node
// plane; `onSide` picks the side (0 front, 1 back, -1 both) when all lie on it.
void filterPoints(const BuildMap& bm, const BuiltTree& t, int node, const std::vector<glm::dvec3>& pts,
                  const glm::dvec3& faceNormal, std::vector<int>& leafs) {
    if (node < 0) {
        leafs.push_back(-node - 1);
        return;
    }
    const TreeNode& nd = t.nodes[size_t(node)];
    glm::dvec3 n = bm.planes.normal(nd.planeNum);
    double d = bm.planes.dist(nd.planeNum);
    bool f = false, b = false;
    for (const glm::dvec3& p : pts) {
        double s = glm::dot(n, p) - d;
        f |= s > kOnPlaneEpsilon;
        b |= s < -kOnPlaneEpsilon;
    }
    if (!f && !b) {
        double facing = glm::dot(faceNormal, n);
        if (facing > 0) f = true;
        else if (facing < 0) b = true;
        else f = b = true;
    }
    if (f) filterPoints(bm, t, nd.children[0], pts, faceNormal, leafs);
    if (b) filterPoints(bm, t, nd.children[1], pts, faceNormal, leafs);
}

}  // namespace

BuiltTree buildTree(BuildMap& bm, const glm::dvec3& minsIn, const glm::dvec3& maxsIn) {
    BuiltTree out;
    glm::dvec3 mins = glm::floor(minsIn) - 16.0, maxs = glm::ceil(maxsIn) + 16.0;
    std::vector<int> boxPlanes;
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 n(0);
        n[axis] = -1;
        boxPlanes.push_back(bm.planes.find(n, -mins[axis]));
        n[axis] = 1;
        boxPlanes.push_back(bm.planes.find(n, maxs[axis]));
    }
    Poly region = polyFromPlanes(bm.planes, boxPlanes);
    std::vector<Fragment> frags;
    for (size_t i = 0; i < bm.brushes.size(); ++i) {
        const BuildBrush& b = bm.brushes[i];
        if (b.entity != 0 || !b.opaque || (b.contents & flags::ContentsDetail)) continue;
        std::vector<int> planes;
        for (const BuildSide& s : b.sides) planes.push_back(s.planeNum);
        Poly p = polyFromPlanes(bm.planes, planes);
        if (!p.empty()) frags.push_back({int(i), std::move(p)});
    }
    TreeBuilder builder(bm, out);
    int root = builder.build(std::move(region), std::move(frags), 0);
    if (root < 0) {
        // The engine needs a node: split the lone leaf through the middle.
        TreeLeaf only = out.leafs[0];
        out.leafs.clear();
        double mid = std::floor((mins.x + maxs.x) / 2);
        TreeNode nd;
        nd.planeNum = bm.planes.find({1, 0, 0}, mid);
        nd.children[0] = -1;
        nd.children[1] = -2;
        nd.mins = mins;
        nd.maxs = maxs;
        TreeLeaf a = only, b = only;
        a.mins.x = mid;
        b.maxs.x = mid;
        out.leafs = {a, b};
        out.emptyLeafs = only.opaque ? 0 : 2;
        out.opaqueLeafs = only.opaque ? 2 : 0;
        out.nodes.push_back(nd);
    }

    std::vector<int> hit;
    for (size_t i = 0; i < bm.brushes.size(); ++i) {
        const BuildBrush& b = bm.brushes[i];
        if (b.entity != 0) continue;
        std::vector<glm::dvec3> pts;
        for (const BuildSide& s : b.sides) pts.insert(pts.end(), s.winding.begin(), s.winding.end());
        hit.clear();
        filterPoints(bm, out, 0, pts, glm::dvec3(0), hit);
        for (int l : hit) out.leafs[size_t(l)].brushes.push_back(int(i));
    }
    for (size_t i = 0; i < bm.surfaces.size(); ++i) {
        const BuildSurface& s = bm.surfaces[i];
        if (s.entity != 0) continue;
        std::vector<glm::dvec3> pts;
        for (const BspDrawVert& v : s.verts) pts.emplace_back(v.xyz.x, v.xyz.y, v.xyz.z);
        hit.clear();
        filterPoints(bm, out, 0, pts, s.type == SurfacePlanar && !s.fromModel ? s.planeNormal : glm::dvec3(0), hit);
        for (int l : hit) out.leafs[size_t(l)].surfaces.push_back(int(i));
    }
    for (TreeLeaf& l : out.leafs) {
        for (auto* v : {&l.brushes, &l.surfaces}) {
            std::sort(v->begin(), v->end());
            v->erase(std::unique(v->begin(), v->end()), v->end());
        }
    }
    return out;
}

}  // namespace q3
