#include "trace/native_bvh.h"

#include <immintrin.h>

#include <algorithm>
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

struct Prim {
    Aabb box;
    glm::vec3 centroid;
    uint32_t id;
};

// Binary SAH tree used only during the build.
struct BinNode {
    Aabb box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    uint32_t first = 0, count = 0;
};

constexpr int kBins = 16;
constexpr uint32_t kLeafSize = 4;

class BinaryBuilder {
public:
    explicit BinaryBuilder(std::vector<Prim>& prims) : prims_(prims) {}
    std::vector<BinNode> nodes;

    // Past this depth splits are medians, so the tree (and the traversal
    // stack, at most three entries per level) stays bounded on any input.
    static constexpr int kSahDepth = 48;

    int build(uint32_t first, uint32_t count, int depth = 0) {
        int index = int(nodes.size());
        nodes.push_back({});
        Aabb box, cbox;
        for (uint32_t i = first; i < first + count; ++i) {
            box.grow(prims_[i].box);
            cbox.grow(prims_[i].centroid);
        }
        nodes[size_t(index)].box = box;
        nodes[size_t(index)].first = first;
        nodes[size_t(index)].count = count;
        if (count <= 1) return index;
        int axis = -1;
        float pos = 0, bestCost = 1e30f;
        if (depth >= kSahDepth) {
            glm::vec3 ext = cbox.hi - cbox.lo;
            int a = ext.x > ext.y ? (ext.x > ext.z ? 0 : 2) : (ext.y > ext.z ? 1 : 2);
            uint32_t mid = first + count / 2;
            std::nth_element(prims_.begin() + first, prims_.begin() + mid, prims_.begin() + first + count,
                             [a](const Prim& x, const Prim& y) {
                                 return x.centroid[a] != y.centroid[a] ? x.centroid[a] < y.centroid[a] : x.id < y.id;
                             });
            if (count <= kLeafSize) return index;
            int l = build(first, mid - first, depth + 1);
            int r = build(mid, first + count - mid, depth + 1);
            nodes[size_t(index)].left = l;
            nodes[size_t(index)].right = r;
            return index;
        }
        for (int a = 0; a < 3; ++a) {
            float lo = cbox.lo[a], hi = cbox.hi[a];
            if (hi - lo < 1e-6f) continue;
            Aabb bins[kBins];
            uint32_t counts[kBins] = {};
            float scale = float(kBins) / (hi - lo);
            for (uint32_t i = first; i < first + count; ++i) {
                int b = std::min(kBins - 1, int((prims_[i].centroid[a] - lo) * scale));
                bins[b].grow(prims_[i].box);
                ++counts[b];
            }
            float leftArea[kBins];
            uint32_t leftCount[kBins];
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
                if (leftCount[i - 1] == 0 || n == 0) continue;
                float cost = leftArea[i - 1] * float(leftCount[i - 1]) + acc.area() * float(n);
                if (cost < bestCost) {
                    bestCost = cost;
                    axis = a;
                    pos = lo + float(i) / scale;
                }
            }
        }
        // A leaf is one SSE test of four triangles; stop when splitting costs more.
        float leafCost = box.area() * float((count + kLeafSize - 1) / kLeafSize) * 1.5f;
        if (count <= kLeafSize && (axis < 0 || bestCost >= leafCost)) return index;
        uint32_t mid = first + count / 2;
        if (axis >= 0) {
            auto it = std::partition(prims_.begin() + first, prims_.begin() + first + count,
                                     [&](const Prim& p) { return p.centroid[axis] < pos; });
            mid = uint32_t(it - prims_.begin());
            if (mid == first || mid == first + count) mid = first + count / 2;
        } else {
            // Coincident centroids: a median split keeps leaves small.
            std::sort(prims_.begin() + first, prims_.begin() + first + count,
                      [](const Prim& a, const Prim& b) { return a.id < b.id; });
        }
        int l = build(first, mid - first, depth + 1);
        int r = build(mid, first + count - mid, depth + 1);
        nodes[size_t(index)].left = l;
        nodes[size_t(index)].right = r;
        return index;
    }

private:
    std::vector<Prim>& prims_;
};

}  // namespace

NativeBvh::NativeBvh(const TraceGeometry& g, std::span<const uint32_t> ids) {
    if (ids.empty()) return;
    std::vector<Prim> prims;
    prims.reserve(ids.size());
    for (uint32_t id : ids) {
        const TraceTriangle& t = g.triangles[id];
        Prim p;
        for (const glm::vec3& v : t.v) p.box.grow(v);
        p.centroid = (p.box.lo + p.box.hi) * 0.5f;
        p.id = id;
        prims.push_back(p);
    }
    BinaryBuilder bb(prims);
    bb.build(0, uint32_t(prims.size()));
    const std::vector<BinNode>& bn = bb.nodes;

    auto makeLeaf = [&](const BinNode& n) -> int32_t {
        Leaf4 leaf{};
        for (int k = 0; k < 4; ++k) {
            leaf.id[k] = UINT32_MAX;
            for (int a = 0; a < 3; ++a) leaf.v0[a][k] = leaf.e1[a][k] = leaf.e2[a][k] = 0;
        }
        for (uint32_t k = 0; k < n.count; ++k) {
            const TraceTriangle& t = g.triangles[prims[n.first + k].id];
            glm::vec3 e1 = t.v[1] - t.v[0], e2 = t.v[2] - t.v[0];
            for (int a = 0; a < 3; ++a) {
                leaf.v0[a][k] = t.v[0][a];
                leaf.e1[a][k] = e1[a];
                leaf.e2[a][k] = e2[a];
            }
            leaf.id[k] = prims[n.first + k].id;
        }
        leaves_.push_back(leaf);
        return -1 - int32_t(leaves_.size() - 1);
    };

    // Collapse: each 4-wide node adopts up to four descendants of a binary
    // node, opening the largest interior child first.
    struct Pending {
        int bin;
        int32_t node4;  // index in nodes_
    };
    std::vector<Pending> work;
    auto emit = [&](int bin) -> int32_t {
        if (bn[size_t(bin)].left < 0) return makeLeaf(bn[size_t(bin)]);
        nodes_.push_back({});
        int32_t idx = int32_t(nodes_.size() - 1);
        work.push_back({bin, idx});
        return idx;
    };
    root_ = emit(0);
    while (!work.empty()) {
        Pending p = work.back();
        work.pop_back();
        std::vector<int> kids = {bn[size_t(p.bin)].left, bn[size_t(p.bin)].right};
        while (kids.size() < 4) {
            int best = -1;
            float bestArea = -1;
            for (size_t i = 0; i < kids.size(); ++i) {
                const BinNode& k = bn[size_t(kids[i])];
                if (k.left >= 0 && k.box.area() > bestArea) {
                    bestArea = k.box.area();
                    best = int(i);
                }
            }
            if (best < 0) break;
            int opened = kids[size_t(best)];
            kids[size_t(best)] = bn[size_t(opened)].left;
            kids.insert(kids.begin() + best + 1, bn[size_t(opened)].right);
        }
        Node4 node{};
        for (int k = 0; k < 4; ++k) {
            node.child[k] = kEmpty;
            for (int a = 0; a < 3; ++a) {
                node.bmin[a][k] = 1e30f;
                node.bmax[a][k] = -1e30f;
            }
        }
        for (size_t k = 0; k < kids.size(); ++k) {
            const BinNode& c = bn[size_t(kids[k])];
            for (int a = 0; a < 3; ++a) {
                node.bmin[a][k] = c.box.lo[a];
                node.bmax[a][k] = c.box.hi[a];
            }
        }
        for (size_t k = 0; k < kids.size(); ++k) node.child[k] = emit(kids[k]);  // may grow nodes_
        nodes_[size_t(p.node4)] = node;
    }
    nodes_.shrink_to_fit();
    leaves_.shrink_to_fit();
}

size_t NativeBvh::memoryBytes() const {
    return nodes_.capacity() * sizeof(Node4) + leaves_.capacity() * sizeof(Leaf4);
}

template <bool AnyHit>
bool NativeBvh::traverse(const Ray& ray, const TraceGeometry& g, Hit* hit) const {
    if (root_ == kEmpty) return false;
    auto safeInv = [](float d) { return 1.0f / (std::fabs(d) > 1e-20f ? d : (d < 0 ? -1e-20f : 1e-20f)); };
    const __m128 ox = _mm_set1_ps(ray.origin.x), oy = _mm_set1_ps(ray.origin.y), oz = _mm_set1_ps(ray.origin.z);
    const __m128 dx = _mm_set1_ps(ray.dir.x), dy = _mm_set1_ps(ray.dir.y), dz = _mm_set1_ps(ray.dir.z);
    const __m128 ix = _mm_set1_ps(safeInv(ray.dir.x)), iy = _mm_set1_ps(safeInv(ray.dir.y)),
                 iz = _mm_set1_ps(safeInv(ray.dir.z));
    const __m128 oix = _mm_mul_ps(ox, ix), oiy = _mm_mul_ps(oy, iy), oiz = _mm_mul_ps(oz, iz);
    const __m128 tminV = _mm_set1_ps(ray.tmin + kRayMinT);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), detEps = _mm_set1_ps(1e-12f);
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    const bool filterSelf = ray.ignoreSurface != UINT32_MAX;
    float tmax = ray.tmax - kRayMinT;
    bool found = false;

    struct Entry {
        int32_t node;
        float tnear;
    };
    Entry stack[256];  // the build bounds depth (see kSahDepth)
    int sp = 0;
    stack[sp++] = {root_, ray.tmin};

    while (sp > 0) {
        Entry e = stack[--sp];
        if (e.tnear > tmax) continue;
        int32_t ni = e.node;
        // Descend through interior nodes, keeping the nearest child.
        while (ni >= 0) {
            const Node4& n = nodes_[size_t(ni)];
            __m128 tmaxV = _mm_set1_ps(tmax);
            __m128 t0x = _mm_sub_ps(_mm_mul_ps(_mm_load_ps(n.bmin[0]), ix), oix);
            __m128 t1x = _mm_sub_ps(_mm_mul_ps(_mm_load_ps(n.bmax[0]), ix), oix);
            __m128 t0y = _mm_sub_ps(_mm_mul_ps(_mm_load_ps(n.bmin[1]), iy), oiy);
            __m128 t1y = _mm_sub_ps(_mm_mul_ps(_mm_load_ps(n.bmax[1]), iy), oiy);
            __m128 t0z = _mm_sub_ps(_mm_mul_ps(_mm_load_ps(n.bmin[2]), iz), oiz);
            __m128 t1z = _mm_sub_ps(_mm_mul_ps(_mm_load_ps(n.bmax[2]), iz), oiz);
            __m128 tn = _mm_max_ps(_mm_max_ps(_mm_min_ps(t0x, t1x), _mm_min_ps(t0y, t1y)),
                                   _mm_max_ps(_mm_min_ps(t0z, t1z), tminV));
            __m128 tf = _mm_min_ps(_mm_min_ps(_mm_max_ps(t0x, t1x), _mm_max_ps(t0y, t1y)),
                                   _mm_min_ps(_mm_max_ps(t0z, t1z), tmaxV));
            int mask = _mm_movemask_ps(_mm_cmple_ps(tn, tf));
            if (!mask) {
                ni = kEmpty;
                break;
            }
            alignas(16) float tnear[4];
            _mm_store_ps(tnear, tn);
            int32_t best = kEmpty;
            float bestT = 1e30f;
            for (int k = 0; k < 4; ++k) {
                if (!(mask & (1 << k))) continue;
                if (tnear[k] < bestT) {
                    if (best != kEmpty) stack[sp++] = {best, bestT};
                    best = n.child[k];
                    bestT = tnear[k];
                } else {
                    stack[sp++] = {n.child[k], tnear[k]};
                }
            }
            ni = best;
            if (!AnyHit && sp >= 2) {
                // Keep the stack's top nearest so far-away entries are culled later.
                for (int k = sp - 1; k > 0 && stack[k].tnear > stack[k - 1].tnear; --k) std::swap(stack[k], stack[k - 1]);
            }
        }
        if (ni == kEmpty) continue;
        const Leaf4& L = leaves_[size_t(-1 - ni)];
        __m128 e1x = _mm_load_ps(L.e1[0]), e1y = _mm_load_ps(L.e1[1]), e1z = _mm_load_ps(L.e1[2]);
        __m128 e2x = _mm_load_ps(L.e2[0]), e2y = _mm_load_ps(L.e2[1]), e2z = _mm_load_ps(L.e2[2]);
        __m128 px = _mm_sub_ps(_mm_mul_ps(dy, e2z), _mm_mul_ps(dz, e2y));
        __m128 py = _mm_sub_ps(_mm_mul_ps(dz, e2x), _mm_mul_ps(dx, e2z));
        __m128 pz = _mm_sub_ps(_mm_mul_ps(dx, e2y), _mm_mul_ps(dy, e2x));
        __m128 det = _mm_add_ps(_mm_add_ps(_mm_mul_ps(e1x, px), _mm_mul_ps(e1y, py)), _mm_mul_ps(e1z, pz));
        __m128 okDet = _mm_cmpgt_ps(_mm_and_ps(det, absMask), detEps);
        __m128 inv = _mm_div_ps(one, det);
        __m128 sx = _mm_sub_ps(ox, _mm_load_ps(L.v0[0])), sy = _mm_sub_ps(oy, _mm_load_ps(L.v0[1])),
               sz = _mm_sub_ps(oz, _mm_load_ps(L.v0[2]));
        __m128 u = _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(sx, px), _mm_mul_ps(sy, py)), _mm_mul_ps(sz, pz)), inv);
        __m128 qx = _mm_sub_ps(_mm_mul_ps(sy, e1z), _mm_mul_ps(sz, e1y));
        __m128 qy = _mm_sub_ps(_mm_mul_ps(sz, e1x), _mm_mul_ps(sx, e1z));
        __m128 qz = _mm_sub_ps(_mm_mul_ps(sx, e1y), _mm_mul_ps(sy, e1x));
        __m128 v = _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, qx), _mm_mul_ps(dy, qy)), _mm_mul_ps(dz, qz)), inv);
        __m128 t = _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(e2x, qx), _mm_mul_ps(e2y, qy)), _mm_mul_ps(e2z, qz)), inv);
        __m128 ok = _mm_and_ps(okDet, _mm_cmpge_ps(u, zero));
        ok = _mm_and_ps(ok, _mm_cmpge_ps(v, zero));
        ok = _mm_and_ps(ok, _mm_cmple_ps(_mm_add_ps(u, v), one));
        ok = _mm_and_ps(ok, _mm_cmpgt_ps(t, tminV));
        ok = _mm_and_ps(ok, _mm_cmplt_ps(t, _mm_set1_ps(tmax)));
        int hits = _mm_movemask_ps(ok);
        if (!hits) continue;
        alignas(16) float ts[4], us[4], vs[4];
        _mm_store_ps(ts, t);
        _mm_store_ps(us, u);
        _mm_store_ps(vs, v);
        for (int k = 0; k < 4; ++k) {
            if (!(hits & (1 << k)) || L.id[k] == UINT32_MAX) continue;
            if (ts[k] >= tmax) continue;
            if (filterSelf && ignoresHit(ray, g, L.id[k], ts[k])) continue;
            if constexpr (AnyHit) return true;
            found = true;
            tmax = ts[k];
            hit->hit = true;
            hit->t = ts[k];
            hit->triangle = L.id[k];
            hit->u = us[k];
            hit->v = vs[k];
        }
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
