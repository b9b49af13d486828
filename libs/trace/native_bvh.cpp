#include "trace/native_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace q3 {

namespace {

struct Aabb {
    glm::vec3 lo{1e30f}, hi{-1e30f};
    void grow(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    float area() const {
        glm::vec3 d = hi - lo;
        if (d.x < 0) return 0;
        return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
};

struct BuildPrim {
    Aabb box;
    glm::vec3 centroid;
    uint32_t id;
};

constexpr int kBins = 16;
constexpr uint32_t kMaxLeaf = 8;
constexpr float kTraversalCost = 1.0f, kIntersectCost = 1.0f;

struct Builder {
    std::vector<BuildPrim>& prims;
    std::vector<std::array<float, 8>> dummy;
    int maxDepth = 0;

    struct Split {
        int axis = -1;
        float pos = 0;
        float cost = 1e30f;
    };

    Split findSplit(uint32_t first, uint32_t count, const Aabb& centroidBox) const {
        Split best;
        for (int axis = 0; axis < 3; ++axis) {
            float lo = centroidBox.lo[axis], hi = centroidBox.hi[axis];
            if (hi - lo < 1e-6f) continue;
            Aabb bins[kBins];
            uint32_t counts[kBins] = {};
            float scale = float(kBins) / (hi - lo);
            for (uint32_t i = first; i < first + count; ++i) {
                int b = std::min(kBins - 1, int((prims[i].centroid[axis] - lo) * scale));
                bins[b].grow(prims[i].box);
                ++counts[b];
            }
            float leftArea[kBins - 1];
            uint32_t leftCount[kBins - 1];
            Aabb acc;
            uint32_t n = 0;
            for (int i = 0; i < kBins - 1; ++i) {
                acc.grow(bins[i]);
                n += counts[i];
                leftArea[i] = acc.area();
                leftCount[i] = n;
            }
            acc = Aabb();
            n = 0;
            for (int i = kBins - 1; i > 0; --i) {
                acc.grow(bins[i]);
                n += counts[i];
                float cost = leftArea[i - 1] * float(leftCount[i - 1]) + acc.area() * float(n);
                if (leftCount[i - 1] > 0 && n > 0 && cost < best.cost) {
                    best.cost = cost;
                    best.axis = axis;
                    best.pos = lo + float(i) / scale;
                }
            }
        }
        return best;
    }
};

}  // namespace

NativeBvh::NativeBvh(const TraceGeometry& g, std::span<const uint32_t> ids) {
    std::vector<BuildPrim> prims;
    prims.reserve(ids.size());
    for (uint32_t id : ids) {
        const TraceTriangle& t = g.triangles[id];
        BuildPrim p;
        for (const glm::vec3& v : t.v) p.box.grow(v);
        p.centroid = (p.box.lo + p.box.hi) * 0.5f;
        p.id = id;
        prims.push_back(p);
    }
    Builder b{prims, {}, 0};
    nodes_.reserve(prims.size() * 2 + 1);
    nodes_.push_back({});
    struct Task {
        uint32_t node, first, count;
        int depth;
    };
    std::vector<Task> stack;
    if (!prims.empty()) stack.push_back({0, 0, uint32_t(prims.size()), 1});
    else nodes_[0] = {{1e30f, 1e30f, 1e30f}, 0, {-1e30f, -1e30f, -1e30f}, 0};
    while (!stack.empty()) {
        Task task = stack.back();
        stack.pop_back();
        depth_ = std::max(depth_, task.depth);
        Aabb box, cbox;
        for (uint32_t i = task.first; i < task.first + task.count; ++i) {
            box.grow(prims[i].box);
            cbox.grow(prims[i].centroid);
        }
        Node& node = nodes_[task.node];
        for (int k = 0; k < 3; ++k) {
            node.bmin[k] = box.lo[k];
            node.bmax[k] = box.hi[k];
        }
        auto makeLeaf = [&] {
            nodes_[task.node].leftOrFirst = task.first;
            nodes_[task.node].count = task.count;
        };
        if (task.count <= 2) {
            makeLeaf();
            continue;
        }
        Builder::Split split = b.findSplit(task.first, task.count, cbox);
        float leafCost = kIntersectCost * float(task.count);
        float splitCost = kTraversalCost + kIntersectCost * split.cost / std::max(box.area(), 1e-12f);
        if (split.axis < 0 || (splitCost >= leafCost && task.count <= kMaxLeaf)) {
            if (split.axis < 0 && task.count > kMaxLeaf) {
                // All centroids coincide: split the list in half.
                split.axis = 0;
            } else {
                makeLeaf();
                continue;
            }
        }
        uint32_t mid;
        if (split.cost < 1e30f) {
            auto it = std::partition(prims.begin() + task.first, prims.begin() + task.first + task.count,
                                     [&](const BuildPrim& p) { return p.centroid[split.axis] < split.pos; });
            mid = uint32_t(it - prims.begin());
        } else {
            mid = task.first + task.count / 2;
        }
        if (mid == task.first || mid == task.first + task.count) mid = task.first + task.count / 2;
        uint32_t left = uint32_t(nodes_.size());
        nodes_.push_back({});
        nodes_.push_back({});
        nodes_[task.node].leftOrFirst = left;
        nodes_[task.node].count = 0;
        stack.push_back({left + 1, mid, task.first + task.count - mid, task.depth + 1});
        stack.push_back({left, task.first, mid - task.first, task.depth + 1});
    }
    tris_.reserve(prims.size());
    for (const BuildPrim& p : prims) {
        const TraceTriangle& t = g.triangles[p.id];
        tris_.push_back({t.v[0], t.v[1] - t.v[0], t.v[2] - t.v[0], p.id});
    }
    nodes_.shrink_to_fit();
}

size_t NativeBvh::memoryBytes() const { return nodes_.capacity() * sizeof(Node) + tris_.capacity() * sizeof(Tri); }

template <bool AnyHit>
bool NativeBvh::traverse(const Ray& ray, const TraceGeometry& g, Hit* hit) const {
    if (tris_.empty()) return false;
    const glm::vec3 o = ray.origin, d = ray.dir;
    const glm::vec3 inv(1.0f / (d.x != 0 ? d.x : 1e-30f), 1.0f / (d.y != 0 ? d.y : 1e-30f),
                        1.0f / (d.z != 0 ? d.z : 1e-30f));
    const glm::vec3 oi = o * inv;
    const bool filterSelf = ray.ignoreSurface != UINT32_MAX;
    float tmax = ray.tmax;
    bool found = false;
    uint32_t stack[96];
    int sp = 0;
    uint32_t nodeIndex = 0;

    auto slab = [&](const Node& n, float& tnear) {
        float tx1 = n.bmin[0] * inv.x - oi.x, tx2 = n.bmax[0] * inv.x - oi.x;
        float ty1 = n.bmin[1] * inv.y - oi.y, ty2 = n.bmax[1] * inv.y - oi.y;
        float tz1 = n.bmin[2] * inv.z - oi.z, tz2 = n.bmax[2] * inv.z - oi.z;
        float t0 = std::max(std::max(std::min(tx1, tx2), std::min(ty1, ty2)), std::max(std::min(tz1, tz2), ray.tmin));
        float t1 = std::min(std::min(std::max(tx1, tx2), std::max(ty1, ty2)), std::min(std::max(tz1, tz2), tmax));
        tnear = t0;
        return t0 <= t1;
    };

    {
        float tn;
        if (!slab(nodes_[0], tn)) return false;
    }
    for (;;) {
        const Node& n = nodes_[nodeIndex];
        if (n.count > 0) {
            for (uint32_t i = n.leftOrFirst; i < n.leftOrFirst + n.count; ++i) {
                const Tri& t = tris_[i];
                glm::vec3 p = glm::cross(d, t.e2);
                float det = glm::dot(t.e1, p);
                if (std::fabs(det) < 1e-12f) continue;
                float invDet = 1.0f / det;
                glm::vec3 s = o - t.v0;
                float u = glm::dot(s, p) * invDet;
                if (u < 0.0f || u > 1.0f) continue;
                glm::vec3 q = glm::cross(s, t.e1);
                float v = glm::dot(d, q) * invDet;
                if (v < 0.0f || u + v > 1.0f) continue;
                float tt = glm::dot(t.e2, q) * invDet;
                if (tt <= ray.tmin || tt >= tmax) continue;
                if (filterSelf && ignoresHit(ray, g, t.id, tt)) continue;
                if constexpr (AnyHit) return true;
                found = true;
                tmax = tt;
                hit->hit = true;
                hit->t = tt;
                hit->triangle = t.id;
                hit->u = u;
                hit->v = v;
            }
        } else {
            uint32_t a = n.leftOrFirst, b = a + 1;
            float ta, tb;
            bool ha = slab(nodes_[a], ta), hb = slab(nodes_[b], tb);
            if (ha && hb) {
                if (tb < ta) std::swap(a, b);
                stack[sp++] = b;
                nodeIndex = a;
                continue;
            }
            if (ha) {
                nodeIndex = a;
                continue;
            }
            if (hb) {
                nodeIndex = b;
                continue;
            }
        }
        if (sp == 0) break;
        nodeIndex = stack[--sp];
    }
    return found;
}

bool NativeBvh::occluded(const Ray& ray, const TraceGeometry& g) const { return traverse<true>(ray, g, nullptr); }

Hit NativeBvh::closestHit(const Ray& ray, const TraceGeometry& g) const {
    Hit h;
    traverse<false>(ray, g, &h);
    return h;
}

}  // namespace q3
