#include "light_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "common/hash_unit.h"
#include "light_model.h"

namespace q3 {

namespace {

constexpr float kPi = 3.14159265358979323846f;
// The light model pushes a point up to 16 units off an emitter's plane
// before it takes the form factor; bounds allow for that.
constexpr float kPushMargin = 16.0f;

using LightOrder = std::vector<uint32_t>;

// The axis to split a range of lights along: the widest of six, the three of
// the lights' centres and the three of their normals (scaled by the range's
// size, so lights facing apart separate first only when that matters as much
// as distance). 0-2 are the centres' x y z, 3-5 the normals'.
int widestAxis(const std::vector<Light>& lights, const LightOrder& order, uint32_t first, uint32_t count) {
    glm::vec3 pmin(std::numeric_limits<float>::max()), pmax(-std::numeric_limits<float>::max());
    glm::vec3 nmin(2.0f), nmax(-2.0f);
    for (uint32_t k = first; k < first + count; ++k) {
        const Light& l = lights[order[k]];
        pmin = glm::min(pmin, l.origin);
        pmax = glm::max(pmax, l.origin);
        nmin = glm::min(nmin, l.normal);
        nmax = glm::max(nmax, l.normal);
    }
    const glm::vec3 pext = pmax - pmin;
    const float scale = 0.5f * glm::length(pext);
    const glm::vec3 next = (nmax - nmin) * scale;
    int axis = 0;
    float best = -1;
    for (int a = 0; a < 6; ++a) {
        float e = a < 3 ? pext[a] : next[a - 3];
        if (e > best) {
            best = e;
            axis = a;
        }
    }
    return axis;
}

// Sorts a range of lights along `axis` (as widestAxis numbers them); equal
// keys keep the lights' index order.
void sortAlong(const std::vector<Light>& lights, int axis, LightOrder::iterator begin, LightOrder::iterator end) {
    auto key = [&](uint32_t li) { return axis < 3 ? lights[li].origin[axis] : lights[li].normal[axis - 3]; };
    std::sort(begin, end, [&](uint32_t a, uint32_t b) {
        float ka = key(a), kb = key(b);
        return ka < kb || (ka == kb && a < b);
    });
}

// How many of a sorted range's lights go to the first half: split where the
// summed intensity along the axis reaches half, so a few strong lights part
// from many weak ones early.
uint32_t intensityHalf(const std::vector<Light>& lights, LightOrder::const_iterator begin, uint32_t count) {
    double all = 0;
    for (auto it = begin; it != begin + count; ++it) all += double(lights[*it].add) * lights[*it].area;
    double run = 0;
    uint32_t half = 1;
    for (uint32_t k = 0; k + 1 < count; ++k) {
        run += double(lights[*(begin + k)].add) * lights[*(begin + k)].area;
        half = k + 1;
        if (run >= 0.5 * all) break;
    }
    return half;
}

// Top-down: split each range of lights in two until every node holds one,
// sorting `order` so that each node's lights are one range of it. Children
// are created after their parent.
void splitTopDown(const std::vector<Light>& lights, LightOrder& order, std::vector<LightTreeNode>& nodes) {
    struct Pending {
        uint32_t node, first, count;
    };
    nodes.reserve(order.size() * 2 - 1);
    nodes.emplace_back();
    std::vector<Pending> stack{{0, 0, uint32_t(order.size())}};
    while (!stack.empty()) {
        Pending p = stack.back();
        stack.pop_back();
        nodes[p.node].first = p.first;
        nodes[p.node].count = p.count;
        if (p.count == 1) continue;
        const int axis = widestAxis(lights, order, p.first, p.count);
        auto begin = order.begin() + p.first, end = begin + p.count;
        sortAlong(lights, axis, begin, end);
        const uint32_t half = intensityHalf(lights, begin, p.count);
        uint32_t left = uint32_t(nodes.size()), right = left + 1;
        nodes.emplace_back();
        nodes.emplace_back();
        nodes[p.node].child[0] = left;
        nodes[p.node].child[1] = right;
        stack.push_back({right, p.first + half, p.count - half});
        stack.push_back({left, p.first, half});
    }
}

// A leaf: light `index` alone.
void sumLeaf(LightTreeNode& n, const Light& l, uint32_t index) {
    glm::vec3 mins = l.origin, maxs = l.origin;
    for (const glm::vec3& v : l.winding) {
        mins = glm::min(mins, v);
        maxs = glm::max(maxs, v);
    }
    n.mins = mins;
    n.maxs = maxs;
    n.axis = l.normal;
    n.cosHalf = 1;
    n.twoSided = l.twoSided;
    n.allFast = l.fast;
    n.intensity = l.color * (l.add * l.area);
    n.intensityGray = lightGray(n.intensity);
    n.addGray = l.add * lightGray(l.color);
    n.maxFastRatio =
        l.falloffTolerance > 0 ? l.add * l.area / (kPi * l.falloffTolerance) : std::numeric_limits<float>::max();
    n.envelope = l.envelope;
    n.pvsMins = l.pvsMins;
    n.pvsMaxs = l.pvsMaxs;
    n.rep = index;
}

// The cone: the mean normal and the widest light from it.
void setNormalCone(LightTreeNode& n, const std::vector<Light>& lights, const LightOrder& order) {
    glm::vec3 sum(0);
    for (uint32_t k = n.first; k < n.first + n.count; ++k) sum += lights[order[k]].normal;
    float len = glm::length(sum);
    if (len < 1e-4f) {
        n.axis = glm::vec3(0, 0, 1);
        n.cosHalf = -1;
    } else {
        n.axis = sum / len;
        n.cosHalf = 1;
        for (uint32_t k = n.first; k < n.first + n.count; ++k)
            n.cosHalf = std::min(n.cosHalf, glm::dot(n.axis, lights[order[k]].normal));
    }
    n.sinHalf = std::sqrt(std::max(0.0f, 1.0f - n.cosHalf * n.cosHalf));
}

// Inner node `ni` from its children `a` and `b`; its representative is one
// of theirs, picked by a hash of `ni` in proportion to their intensities.
void sumInner(LightTreeNode& n, size_t ni, const LightTreeNode& a, const LightTreeNode& b,
              const std::vector<Light>& lights, const LightOrder& order) {
    n.mins = glm::min(a.mins, b.mins);
    n.maxs = glm::max(a.maxs, b.maxs);
    n.twoSided = a.twoSided || b.twoSided;
    n.allFast = a.allFast && b.allFast;
    n.intensity = a.intensity + b.intensity;
    n.intensityGray = a.intensityGray + b.intensityGray;
    n.addGray = a.addGray + b.addGray;
    n.maxFastRatio = std::max(a.maxFastRatio, b.maxFastRatio);
    n.envelope = std::max(a.envelope, b.envelope);
    n.pvsMins = glm::min(a.pvsMins, b.pvsMins);
    n.pvsMaxs = glm::max(a.pvsMaxs, b.pvsMaxs);
    setNormalCone(n, lights, order);
    const float total = a.intensityGray + b.intensityGray;
    const float pickA = total > 0 ? a.intensityGray / total : 0.5f;
    n.rep = hashUnit(ni) < pickA ? a.rep : b.rep;
}

// Bottom-up sums: children are created after their parent, so walking the
// nodes backwards meets both children of a node before it.
void sumBottomUp(const std::vector<Light>& lights, const LightOrder& order, std::vector<LightTreeNode>& nodes) {
    for (size_t ni = nodes.size(); ni-- > 0;) {
        LightTreeNode& n = nodes[ni];
        if (n.leaf()) sumLeaf(n, lights[order[n.first]], order[n.first]);
        else sumInner(n, ni, nodes[n.child[0]], nodes[n.child[1]], lights, order);
    }
}

}  // namespace

LightTree::LightTree(const std::vector<Light>& lights, bool faster) {
    position_.assign(lights.size(), ~0u);
    for (uint32_t i = 0; i < lights.size(); ++i)
        if (holds(lights[i], faster)) order_.push_back(i);
    if (order_.empty()) return;
    splitTopDown(lights, order_, nodes_);
    for (uint32_t k = 0; k < order_.size(); ++k) position_[order_[k]] = k;
    sumBottomUp(lights, order_, nodes_);
}

float LightTree::pointBound(const LightTreeNode& n, const glm::vec3& p, bool& exactZero) const {
    exactZero = false;
    if (glm::any(glm::lessThan(p, n.pvsMins)) || glm::any(glm::greaterThan(p, n.pvsMaxs))) {
        exactZero = true;
        return 0;
    }
    return emitterBound(n, p, exactZero);
}

float LightTree::surfaceBound(const LightTreeNode& n, const glm::vec3& p, const glm::vec3& normal, bool twoSided,
                              bool& exactZero) const {
    exactZero = false;
    if (!twoSided) {
        // A surface takes no light whose centre lies behind it, and every
        // centre lies in the node's box.
        const glm::vec3 far(normal.x > 0 ? n.maxs.x : n.mins.x, normal.y > 0 ? n.maxs.y : n.mins.y,
                            normal.z > 0 ? n.maxs.z : n.mins.z);
        if (glm::dot(far - p, normal) < 0) {
            exactZero = true;
            return 0;
        }
    }
    const float emitter = emitterBound(n, p, exactZero);
    if (exactZero || emitter <= 0) return emitter;
    // The receiver's cosine: the form factor is at most the largest |cos|
    // between the normal and a direction from the (pushed) point to the
    // node's box, here the box's bounding sphere widened by the push.
    const glm::vec3 emins = n.mins - glm::vec3(kPushMargin), emaxs = n.maxs + glm::vec3(kPushMargin);
    const glm::vec3 toBox = 0.5f * (emins + emaxs) - p;
    const float radius = 0.5f * glm::length(emaxs - emins);
    const float dist2 = glm::dot(toBox, toBox);
    if (dist2 <= radius * radius) return emitter;
    const float dist = std::sqrt(dist2);
    const float cosA = std::clamp(glm::dot(toBox, normal) / dist, -1.0f, 1.0f);
    const float sinA = std::sqrt(std::max(0.0f, 1.0f - cosA * cosA));
    const float sinB = radius / dist, cosB = std::sqrt(std::max(0.0f, 1.0f - sinB * sinB));
    // The angle from the normal runs over [a - b, a + b]; |cos| is largest
    // at one of its ends unless the range holds 0 or pi.
    const float cosLow = cosA * cosB + sinA * sinB;   // cos(a - b)
    const float cosHigh = cosA * cosB - sinA * sinB;  // cos(a + b)
    const float sinLow = sinA * cosB - cosA * sinB;   // sin(a - b) < 0: the range holds 0
    const float sinHigh = sinA * cosB + cosA * sinB;  // sin(a + b) < 0: the range holds pi
    if (sinLow <= 0 || sinHigh <= 0) return emitter;
    return emitter * std::max(std::fabs(cosLow), std::fabs(cosHigh));
}

float LightTree::emitterBound(const LightTreeNode& n, const glm::vec3& p, bool& exactZero) const {
    // The push moves a point along an emitter's normal to 8 units in front
    // of its plane, never nearer to the emitter than it was: distances are
    // taken from p itself.
    const glm::vec3 gap = glm::max(glm::max(n.mins - p, p - n.maxs), glm::vec3(0));
    const float r2 = glm::dot(gap, gap);
    if (r2 > n.envelope * n.envelope) {
        exactZero = true;
        return 0;
    }
    if (n.allFast && n.maxFastRatio <= r2) {
        exactZero = true;  // under the cut-off even facing the point
        return 0;
    }
    // The emitter cosine: the largest over normals in the cone and
    // directions to p from the box, widened by the push, with the angle
    // differences taken on cosines and sines (no inverse trigonometry).
    float cosBound = 1;
    if (!n.twoSided && n.cosHalf > -1) {
        const glm::vec3 emins = n.mins - glm::vec3(kPushMargin), emaxs = n.maxs + glm::vec3(kPushMargin);
        const glm::vec3 centre = 0.5f * (emins + emaxs);
        const float radius = 0.5f * glm::length(emaxs - emins);
        const glm::vec3 toPoint = p - centre;
        const float dist2 = glm::dot(toPoint, toPoint);
        if (dist2 > radius * radius) {
            const float dist = std::sqrt(dist2);
            const float cosA = std::clamp(glm::dot(toPoint, n.axis) / dist, -1.0f, 1.0f);
            if (cosA < n.cosHalf) {
                // gamma = angle from the axis less the cone's half-angle, in (0, pi].
                const float sinA = std::sqrt(std::max(0.0f, 1.0f - cosA * cosA));
                const float cosG = cosA * n.cosHalf + sinA * n.sinHalf;
                const float sinG = sinA * n.cosHalf - cosA * n.sinHalf;
                // less the box's half-angle beta as seen from p.
                const float sinB = radius / dist, cosB = std::sqrt(std::max(0.0f, 1.0f - sinB * sinB));
                if (cosG < cosB) {
                    cosBound = cosG * cosB + sinG * sinB;
                    if (cosBound <= 0) {
                        exactZero = true;
                        return 0;
                    }
                }
            }
        }
    }
    if (r2 <= 0) return n.addGray;
    if (n.allFast && n.maxFastRatio * cosBound <= r2) {
        exactZero = true;
        return 0;
    }
    return std::min(n.addGray, n.intensityGray * cosBound / (kPi * r2));
}

}  // namespace q3
