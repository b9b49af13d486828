// A point's cut through the light tree (light_cuts.h).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "form_factor.h"
#include "light_ydnar.h"

namespace q3 {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// Where the representative lights p from: the light model's rules for a
// point in space (PVS box, envelope, the back of a one-sided emitter, the
// push off the emitter's plane) and the shadow ray to the light's centre.
// The form factor of a differential area facing that centre is exact for a
// leaf; for an inner node, whose light is an estimate anyway, a light more
// than five of its radii away is taken as a small disc (area times emitter
// cosine over pi d^2, within 4% of the exact factor there). False when the
// light gives p nothing.
bool representativeGeometry(const Light& l, const glm::vec3& p, bool exact, float& factor, glm::vec3& dir, float& rayLength) {
    if (glm::any(glm::lessThan(p, l.pvsMins)) || glm::any(glm::greaterThan(p, l.pvsMaxs))) return false;
    const glm::vec3 toLight = l.origin - p;
    const float dist2 = glm::dot(toLight, toLight);
    if (dist2 > l.envelope * l.envelope || dist2 <= 0) return false;
    const float d = glm::dot(p, l.normal) - l.planeDist;
    if (!l.twoSided && d < -1.0f) return false;
    const float dist = std::sqrt(dist2);
    dir = toLight / dist;
    const glm::vec3 q = (d > -8.0f && d < 8.0f) ? p + l.normal * (8.0f - d) : p;
    float f;
    const glm::vec3 fromLight = q - l.origin;
    const float qd2 = glm::dot(fromLight, fromLight);
    if (!exact && qd2 > 25.0f * l.radius * l.radius) {
        f = l.area * glm::dot(fromLight, l.normal) / (kPi * qd2 * std::sqrt(qd2));
    } else {
        f = pointToPolygonFormFactor(q, dir, l.winding);
    }
    if (f <= 0) {
        if (f < 0 && l.twoSided) f = -f;
        else return false;
    }
    factor = f;
    rayLength = dist;
    return true;
}

}  // namespace

void Illuminator::pointCut(const glm::vec3& p, const CutCandidates& cand, float known, bool fromLast,
                           std::vector<PointContribution>& out, CutScratch& sc) const {
    const LightTree& tree = lightTree_;
    if (tree.empty()) return;
    const float nodeEps = std::max(0.0f, opt_.lightTreeError);
    std::vector<CutEntry>& entries = sc.entries;
    entries.clear();

    // Fills e for node ni; false when the node gives p nothing (it then
    // leaves the cut). A child whose representative is its parent's reuses
    // the parent's form factor and shadow ray (an inner node's approximate
    // factor is taken again exactly when the child is a leaf).
    auto evaluate = [&](uint32_t ni, const CutEntry* parent, CutEntry& e) -> bool {
        const LightTreeNode& n = tree.node(ni);
        e = CutEntry{};
        e.node = ni;
        e.leaf = n.leaf();
        const Light& l = lights_[n.rep];
        if (n.leaf()) {
            // A leaf is never split: no bound, only its exact light.
            if (!cand.has(n.first) || !representativeGeometry(l, p, true, e.factor, e.dir, e.rayLength)) return false;
            if (parent && tree.node(parent->node).rep == n.rep) {
                e.trans = parent->trans;
                e.traced = parent->traced;
            }
        } else {
            if (!cand.any(n)) return false;
            bool zero = false;
            e.bound = tree.pointBound(n, p, zero);
            if (zero) return false;
            if (parent && tree.node(parent->node).rep == n.rep) {
                e.factor = parent->factor;
                e.dir = parent->dir;
                e.rayLength = parent->rayLength;
                e.trans = parent->trans;
                e.traced = parent->traced;
            } else if (!cand.has(tree.position()[n.rep]) ||
                       !representativeGeometry(l, p, false, e.factor, e.dir, e.rayLength)) {
                e.factor = 0;
            }
        }
        if (e.factor > 0) {
            if (n.leaf()) {
                // Exactly the light model's arrival, with its cut-off.
                const float add = e.factor * l.add;
                if (add <= 0 || (l.fast && add <= l.falloffTolerance)) return false;
                e.color = l.color * add;
            } else {
                e.color = n.intensity * (e.factor / l.area);
            }
        }
        return true;
    };
    auto gray = [](const CutEntry& e) { return lightGray(e.color) * (e.traced ? lightGray(e.trans) : 1.0f); };

    // First the cut against the light before shadows, with no rays: the
    // inner node of the largest bound is split while its bound passes the
    // error allowed a node. (A node's true light and its estimate both lie
    // between 0 and its bound.) It starts from the root, or from the last
    // point's cut (every node that cut ended with, those that gave that
    // point nothing included).
    std::vector<uint32_t>& start = sc.start;
    start.clear();
    if (fromLast && !sc.frontier.empty()) start.swap(sc.frontier);
    else start.push_back(tree.root());
    sc.frontier.clear();
    std::vector<uint32_t>& culled = sc.frontier;
    std::vector<uint32_t>& heap = sc.heap;
    heap.clear();
    std::vector<CutEntry>& open = sc.next;
    open.clear();
    float total = known;
    auto byBound = [&](uint32_t a, uint32_t b) { return open[a].bound < open[b].bound; };
    auto place = [&](const CutEntry& e) {
        total += lightGray(e.color);
        if (e.leaf) {
            entries.push_back(e);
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
    while (!heap.empty() && open[heap.front()].bound > nodeEps * total) {
        const uint32_t top = heap.front();
        std::pop_heap(heap.begin(), heap.end(), byBound);
        heap.pop_back();
        const CutEntry parent = open[top];
        total -= lightGray(parent.color);
        for (uint32_t c : tree.node(parent.node).child) {
            CutEntry e;
            if (evaluate(c, &parent, e)) place(e);
            else culled.push_back(c);
        }
    }
    for (uint32_t h : heap) entries.push_back(open[h]);

    // Then against the shadowed light: trace the cut; split the inner nodes
    // whose bound passes the error allowed of what got through, trace the
    // new nodes, again until none passes. traceList traces the listed
    // entries that give light and have no ray yet.
    auto traceList = [&](const std::vector<uint32_t>& list) {
        sc.rays.clear();
        sc.which.clear();
        for (uint32_t i : list) {
            CutEntry& e = entries[i];
            if (e.traced || e.factor <= 0) continue;
            if (opt_.notrace) {
                e.trans = glm::vec3(1);
                e.traced = true;
                continue;
            }
            Ray& r = sc.rays.emplace_back();
            r.origin = p;
            r.dir = e.dir;
            r.tmin = 0;
            r.tmax = e.rayLength;
            sc.which.push_back(i);
        }
        if (sc.rays.empty()) return;
        sc.trans.assign(sc.rays.size(), Transmission{});
        scene_.transmissionBatch(sc.rays, sc.trans);
        for (size_t k = 0; k < sc.which.size(); ++k) {
            entries[sc.which[k]].trans = sc.trans[k].color;
            entries[sc.which[k]].traced = true;
        }
        rays_.fetch_add(sc.rays.size(), std::memory_order_relaxed);
    };
    std::vector<uint32_t>& fresh0 = sc.fresh;
    fresh0.resize(entries.size());
    for (uint32_t i = 0; i < entries.size(); ++i) fresh0[i] = i;
    traceList(fresh0);
    float shadowed = known;
    for (const CutEntry& e : entries) shadowed += gray(e);
    std::vector<uint32_t>& fresh = sc.fresh;
    for (;;) {
        const float allowed = nodeEps * shadowed;
        fresh.clear();
        const size_t count = entries.size();
        for (size_t i = 0; i < count; ++i) {
            if (entries[i].leaf || entries[i].bound <= allowed) continue;
            const CutEntry parent = entries[i];
            shadowed -= gray(parent);
            // The first child that gives light takes the parent's place, the
            // other goes to the end; a parent with neither is left as a leaf
            // that gives nothing.
            bool placed = false;
            uint32_t gaveNothing[2];
            int nothing = 0;
            for (uint32_t c : tree.node(parent.node).child) {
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
                // (The cut's nodes must hold every light exactly once: a
                // parent left in place stands for its children.)
                for (int k = 0; k < nothing; ++k) culled.push_back(gaveNothing[k]);
            }
        }
        if (fresh.empty()) break;
        traceList(fresh);
        for (uint32_t i : fresh) shadowed += gray(entries[i]);
    }

    for (const CutEntry& e : entries) sc.frontier.push_back(e.node);
    for (const CutEntry& e : entries) {
        if (e.factor <= 0 || (e.trans.x <= 0 && e.trans.y <= 0 && e.trans.z <= 0)) continue;
        out.push_back({e.color * e.trans, e.dir});
    }
}

}  // namespace q3
