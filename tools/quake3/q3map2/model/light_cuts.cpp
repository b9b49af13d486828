// A point's cut through the light tree (light_cuts.h).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "form_factor.h"
#include "illuminator.h"
#include "light_visibility.h"

namespace q3 {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// An inner node's light is an estimate anyway: a representative more than
// five of its radii away is taken as a small disc (area times the cosines
// over pi d^2, within 4% of the exact factor there).
bool farEnough(const Light& l, float dist2) { return dist2 > 25.0f * l.radius * l.radius; }

// A receiver of a cut, a surface sample or a point in space: the light
// model places each light for it (areaQuery: the receiver kind's
// rejections, the push off the emitter's plane). A leaf is lit exactly as
// the light model lights it; an inner node's representative is placed by
// the same rules without the falloff cut-off (which is the single light's,
// not the node's), its form factor estimated.
template <bool Surface>
struct CutReceiver {
    const LightTree& tree;
    const LightModel& model;
    Receiver r;

    float bound(const LightTreeNode& n, bool& zero) const {
        if constexpr (Surface) return tree.surfaceBound(n, r.origin, r.normal, r.twoSided, zero);
        else return tree.pointBound(n, r.origin, zero);
    }
    bool leaf(const Light& l, CutEntry& e) const {
        FormFactorQuery q;
        LightArrival a;
        if (!model.template areaQueryAt<Surface>(l, r, q)) return false;
        const float f = pointToPolygonFormFactor(q.point, q.normal, l.winding);
        if (!model.finishArea(l, r, q, f, a)) return false;
        e.factor = a.add;
        e.color = a.color;
        e.dir = a.dir;
        e.cosine = a.cosine;
        e.ray = a.shadow;
        return true;
    }
    bool inner(const Light& l, CutEntry& e) const {
        FormFactorQuery q;
        if (!model.template areaQueryAt<Surface>(l, r, q, false)) return false;
        const glm::vec3 fromLight = q.point - l.origin;
        const float qd2 = glm::dot(fromLight, fromLight);
        if constexpr (Surface) {
            LightArrival a;
            const float f = farEnough(l, qd2) ? l.area * glm::dot(fromLight, l.normal) * glm::dot(-fromLight, r.normal) /
                                                    (kPi * qd2 * qd2)
                                              : pointToPolygonFormFactor(q.point, q.normal, l.winding);
            if (!model.finishArea(l, r, q, f, a, false)) return false;
            e.factor = a.add / l.add;
            e.dir = a.dir;
            e.cosine = a.cosine;
            e.ray = a.shadow;
        } else {
            float f = farEnough(l, qd2) ? l.area * glm::dot(fromLight, l.normal) / (kPi * qd2 * std::sqrt(qd2))
                                        : pointToPolygonFormFactor(q.point, q.dir, l.winding);
            if (f <= 0) {
                if (f < 0 && l.twoSided) f = -f;
                else return false;
            }
            e.factor = f;
            e.dir = q.dir;
            e.cosine = 1;
            e.ray = Ray{};
            e.ray.origin = r.origin;
            e.ray.dir = q.dir;
            e.ray.tmax = q.dist;
        }
        return true;
    }
};

struct CutContext {
    const LightTree& tree;
    const std::vector<Light>& lights;
    const LightVisibility& visibility;
    float nodeEps;
    ShadowTest shadows;
};

bool sameRay(const Ray& a, const Ray& b) {
    return a.tmax == b.tmax && a.dir == b.dir && a.origin == b.origin;
}

float shadowedGray(const CutEntry& e) { return lightGray(e.color) * (e.traced ? lightGray(e.trans) : 1.0f); }

// The cut itself, for either kind of receiver: first against the light
// before shadows (no rays), then against the shadowed light. Leaves the
// cut's nodes in sc.entries.
template <class Geometry>
class Cut {
public:
    Cut(const CutContext& ctx, const Geometry& g, const CutCandidates& cand, CutScratch& sc)
        : ctx_(ctx), tree_(ctx.tree), g_(g), cand_(cand), sc_(sc) {}

    // Returns the rays it traced.
    uint64_t run(float known, bool fromLast) {
        sc_.entries.clear();
        splitUnshadowed(known, fromLast);
        refineShadowed(known);
        for (const CutEntry& e : sc_.entries) sc_.frontier.push_back(e.node);
        return traced_;
    }

private:
    // Fills e for node ni; false when the node gives the receiver nothing
    // (it then leaves the cut). A child whose representative is its
    // parent's reuses the parent's geometry and shadow ray (a leaf takes
    // its factor again exactly).
    // (Inlined: it is the cut's inner loop, called for every node visited.)
    [[gnu::always_inline]] bool evaluate(uint32_t ni, const CutEntry* parent, CutEntry& e) const {
        const LightTreeNode& n = tree_.node(ni);
        e = CutEntry{};
        e.node = ni;
        e.leaf = n.leaf();
        const Light& l = ctx_.lights[n.rep];
        const bool sameRep = parent && tree_.node(parent->node).rep == n.rep;
        if (n.leaf()) {
            // A leaf is never split: no bound, only its exact light.
            if (!cand_.has(n.first) || !g_.leaf(l, e)) return false;
            if (sameRep && parent->traced && sameRay(parent->ray, e.ray)) {
                e.trans = parent->trans;
                e.traced = true;
            }
            return true;
        }
        if (!cand_.any(n)) return false;
        bool zero = false;
        e.bound = g_.bound(n, zero);
        if (zero) return false;
        if (sameRep) {
            e.factor = parent->factor;
            e.dir = parent->dir;
            e.cosine = parent->cosine;
            e.ray = parent->ray;
            e.trans = parent->trans;
            e.traced = parent->traced;
        } else if (!cand_.has(tree_.position()[n.rep]) || !g_.inner(l, e)) {
            e.factor = 0;
        }
        if (e.factor > 0) {
            e.color = n.intensity * (e.factor / l.area);
            // Near a small representative its factor over its area says
            // more than the node's other lights can give: the estimate is
            // held to the bound, so a node's error never passes its bound.
            const float estimate = lightGray(e.color);
            if (estimate > e.bound) e.color *= e.bound / estimate;
        }
        return true;
    }

    // The cut against the light before shadows, with no rays: the inner
    // node of the largest bound is split while its bound passes the error
    // allowed a node. (A node's true light and its estimate both lie
    // between 0 and its bound.) It starts from the root, or from the last
    // receiver's cut (every node that cut ended with, those that gave that
    // receiver nothing included).
    void splitUnshadowed(float known, bool fromLast) {
        std::vector<uint32_t>& start = sc_.start;
        start.clear();
        if (fromLast && !sc_.frontier.empty()) start.swap(sc_.frontier);
        else start.push_back(tree_.root());
        sc_.frontier.clear();
        std::vector<uint32_t>& culled = sc_.frontier;
        std::vector<uint32_t>& heap = sc_.heap;
        heap.clear();
        std::vector<CutEntry>& open = sc_.next;
        open.clear();
        float total = known;
        auto byBound = [&](uint32_t a, uint32_t b) { return open[a].bound < open[b].bound; };
        auto place = [&](const CutEntry& e) {
            total += lightGray(e.color);
            if (e.leaf) {
                sc_.entries.push_back(e);
            } else {
                open.push_back(e);
                heap.push_back(uint32_t(open.size() - 1));
                std::push_heap(heap.begin(), heap.end(), byBound);
            }
        };
        for (uint32_t ni : start) {
            CutEntry e;
            if (evaluate(ni, nullptr, e)) place(e);
            else culled.push_back(ni);
        }
        while (!heap.empty() && open[heap.front()].bound > ctx_.nodeEps * total) {
            const uint32_t top = heap.front();
            std::pop_heap(heap.begin(), heap.end(), byBound);
            heap.pop_back();
            const CutEntry parent = open[top];
            total -= lightGray(parent.color);
            for (uint32_t c : tree_.node(parent.node).child) {
                CutEntry e;
                if (evaluate(c, &parent, e)) place(e);
                else culled.push_back(c);
            }
        }
        for (uint32_t h : heap) sc_.entries.push_back(open[h]);
    }

    // Traces the listed entries that give light and have no ray yet.
    void traceList(const std::vector<uint32_t>& list) {
        std::vector<CutEntry>& entries = sc_.entries;
        sc_.rays.clear();
        sc_.which.clear();
        for (uint32_t i : list) {
            CutEntry& e = entries[i];
            if (e.traced || e.factor <= 0) continue;
            if (ctx_.shadows == ShadowTest::None) {
                e.trans = glm::vec3(1);
                e.traced = true;
                continue;
            }
            sc_.rays.push_back(e.ray);
            sc_.which.push_back(i);
        }
        if (sc_.rays.empty()) return;
        sc_.trans.resize(sc_.rays.size());
        ctx_.visibility.trace(sc_.rays, ctx_.shadows, sc_.trans, sc_.occluded);
        for (size_t k = 0; k < sc_.which.size(); ++k) {
            entries[sc_.which[k]].trans = sc_.trans[k].color;
            entries[sc_.which[k]].traced = true;
        }
        traced_ += sc_.rays.size();
    }

    // Splits entries[i] into its children: the first that gives light
    // takes the parent's place, the other goes to the end (both listed in
    // `fresh`); a parent with neither is left as a leaf that gives nothing.
    void split(size_t i, std::vector<uint32_t>& fresh) {
        std::vector<CutEntry>& entries = sc_.entries;
        const CutEntry parent = entries[i];
        bool placed = false;
        uint32_t gaveNothing[2];
        int nothing = 0;
        for (uint32_t c : tree_.node(parent.node).child) {
            CutEntry child;
            if (!evaluate(c, &parent, child)) {
                gaveNothing[nothing++] = c;
                continue;
            }
            if (!placed) {
                entries[i] = child;
                fresh.push_back(uint32_t(i));
                placed = true;
            } else {
                fresh.push_back(uint32_t(entries.size()));
                entries.push_back(child);
            }
        }
        if (!placed) {
            entries[i].leaf = true;
            entries[i].factor = 0;
            entries[i].color = glm::vec3(0);
        } else {
            // (The cut's nodes must hold every light exactly once: a parent
            // left in place stands for its children.)
            for (int k = 0; k < nothing; ++k) sc_.frontier.push_back(gaveNothing[k]);
        }
    }

    // The cut against the shadowed light: trace it; split the inner nodes
    // whose bound passes the error allowed of what got through, trace the
    // new nodes, again until none passes.
    void refineShadowed(float known) {
        std::vector<CutEntry>& entries = sc_.entries;
        std::vector<uint32_t>& fresh = sc_.fresh;
        fresh.resize(entries.size());
        for (uint32_t i = 0; i < entries.size(); ++i) fresh[i] = i;
        traceList(fresh);
        float shadowed = known;
        for (const CutEntry& e : entries) shadowed += shadowedGray(e);
        for (;;) {
            const float allowed = ctx_.nodeEps * shadowed;
            fresh.clear();
            const size_t count = entries.size();
            for (size_t i = 0; i < count; ++i) {
                if (entries[i].leaf || entries[i].bound <= allowed) continue;
                shadowed -= shadowedGray(entries[i]);
                split(i, fresh);
            }
            if (fresh.empty()) break;
            traceList(fresh);
            for (uint32_t i : fresh) shadowed += shadowedGray(entries[i]);
        }
    }

    const CutContext& ctx_;
    const LightTree& tree_;
    const Geometry& g_;
    const CutCandidates& cand_;
    CutScratch& sc_;
    uint64_t traced_ = 0;
};

template <class Geometry>
uint64_t cutThrough(const CutContext& ctx, const Geometry& g, const CutCandidates& cand, float known, bool fromLast,
                    CutScratch& sc) {
    return Cut<Geometry>(ctx, g, cand, sc).run(known, fromLast);
}

}  // namespace

void Illuminator::pointCut(const glm::vec3& p, const CutCandidates& cand, float known, bool fromLast,
                           std::vector<PointContribution>& out, CutScratch& sc) const {
    if (lightTree_.empty()) return;
    Receiver r;
    r.origin = p;
    r.cluster = cand.cluster;
    r.surface = false;
    const CutContext ctx{lightTree_, lights_, visibility_, std::max(0.0f, settings_.lightTreeError),
                         pointShadowTest()};
    rays_.fetch_add(cutThrough(ctx, CutReceiver<false>{lightTree_, model_, r}, cand, known, fromLast, sc),
                    std::memory_order_relaxed);
    // A single light of the cut gets its faces' own form factors; a node
    // standing for many is far and small enough to arrive from one direction.
    for (const CutEntry& e : sc.entries)
        if (e.gives()) {
            PointContribution c{e.color * e.trans, e.dir, {}};
            if (!settings_.cubeFaces) {
                out.push_back(c);
                continue;
            }
            c.face = projectedFaces(e.dir);
            const LightTreeNode& n = lightTree_.node(e.node);
            if (n.leaf()) {
                const Light& l = lights_[n.rep];
                // (a leaf's factor is its light's add, the form factor times l.add)
                c.face = areaFaces(l, pushedOffEmitter(l, p, glm::dot(p, l.normal) - l.planeDist), e.factor / l.add);
            }
            out.push_back(c);
        }
}

void Illuminator::surfaceCut(const SurfaceSample& s, const SampleFlags& flags, const CutCandidates& cand, float known,
                             bool fromLast, CutScratch& sc) const {
    const Receiver r = surfaceReceiver(s, flags);
    // Luxels and vertexes take half the grid's error: neighbouring luxels'
    // differences show on a wall, where the grid is blended between cells
    // and lights only models.
    const CutContext ctx{lightTree_, lights_, visibility_, std::max(0.0f, 0.5f * settings_.lightTreeError),
                         surfaceShadowTest(flags)};
    rays_.fetch_add(cutThrough(ctx, CutReceiver<true>{lightTree_, model_, r}, cand, known, fromLast, sc),
                    std::memory_order_relaxed);
}

}  // namespace q3
