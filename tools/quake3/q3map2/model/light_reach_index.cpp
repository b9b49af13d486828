#include "light_reach_index.h"

#include <algorithm>
#include <glm/common.hpp>

namespace q3 {

namespace {

constexpr uint32_t kLeafLights = 8;

bool overlaps(const glm::vec3& amin, const glm::vec3& amax, const glm::vec3& bmin, const glm::vec3& bmax) {
    return amin.x <= bmax.x && amin.y <= bmax.y && amin.z <= bmax.z && bmin.x <= amax.x && bmin.y <= amax.y &&
           bmin.z <= amax.z;
}

}  // namespace

LightReachIndex::LightReachIndex(const std::vector<Light>& lights, Receivers receivers) {
    for (uint32_t i = 0; i < lights.size(); ++i) {
        const Light& l = lights[i];
        if (!(receivers == Receivers::Grid ? l.grid : l.surfaces)) continue;
        if (l.type == LightType::Sun || !(l.envelope < kWorldEnvelope)) {
            unbounded_.push_back(i);
            continue;
        }
        order_.push_back(i);
    }
    lo_.resize(order_.size());
    hi_.resize(order_.size());
    for (size_t k = 0; k < order_.size(); ++k) {
        const Light& l = lights[order_[k]];
        lo_[k] = l.origin - glm::vec3(l.envelope);
        hi_[k] = l.origin + glm::vec3(l.envelope);
    }
    if (!order_.empty()) {
        nodes_.reserve(2 * order_.size() / kLeafLights + 2);
        build(0, uint32_t(order_.size()));
    }
}

// Splits at the median of the cube centres along their widest axis; the
// order of equal centres is the light index, so the tree does not depend on
// the sort's implementation.
uint32_t LightReachIndex::build(uint32_t first, uint32_t count) {
    const uint32_t at = uint32_t(nodes_.size());
    nodes_.emplace_back();
    glm::vec3 mn(1e30f), mx(-1e30f), cmn(1e30f), cmx(-1e30f);
    for (uint32_t k = first; k < first + count; ++k) {
        mn = glm::min(mn, lo_[k]);
        mx = glm::max(mx, hi_[k]);
        const glm::vec3 c = (lo_[k] + hi_[k]) * 0.5f;
        cmn = glm::min(cmn, c);
        cmx = glm::max(cmx, c);
    }
    nodes_[at].mins = mn;
    nodes_[at].maxs = mx;
    if (count <= kLeafLights) {
        nodes_[at].first = first;
        nodes_[at].count = count;
        return at;
    }
    const glm::vec3 ext = cmx - cmn;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    std::vector<uint32_t> slots(count);
    for (uint32_t k = 0; k < count; ++k) slots[k] = first + k;
    const uint32_t half = count / 2;
    auto centre = [&](uint32_t k) { return lo_[k][axis] + hi_[k][axis]; };
    std::nth_element(slots.begin(), slots.begin() + half, slots.end(), [&](uint32_t a, uint32_t b) {
        const float ca = centre(a), cb = centre(b);
        return ca < cb || (ca == cb && order_[a] < order_[b]);
    });
    std::vector<uint32_t> ord(count);
    std::vector<glm::vec3> lo(count), hi(count);
    for (uint32_t k = 0; k < count; ++k) {
        ord[k] = order_[slots[k]];
        lo[k] = lo_[slots[k]];
        hi[k] = hi_[slots[k]];
    }
    std::copy(ord.begin(), ord.end(), order_.begin() + first);
    std::copy(lo.begin(), lo.end(), lo_.begin() + first);
    std::copy(hi.begin(), hi.end(), hi_.begin() + first);
    build(first, half);
    const uint32_t right = build(first + half, count - half);
    nodes_[at].right = right;
    return at;
}

void LightReachIndex::query(const glm::vec3& mins, const glm::vec3& maxs, std::vector<uint32_t>& out) const {
    out = unbounded_;
    const size_t fromUnbounded = out.size();
    if (!nodes_.empty()) {
        uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes_[stack[--top]];
            if (!overlaps(n.mins, n.maxs, mins, maxs)) continue;
            if (n.count > 0) {
                for (uint32_t k = n.first; k < n.first + n.count; ++k)
                    if (overlaps(lo_[k], hi_[k], mins, maxs)) out.push_back(order_[k]);
                continue;
            }
            const uint32_t self = uint32_t(&n - nodes_.data());
            stack[top++] = n.right;
            stack[top++] = self + 1;
        }
    }
    if (out.size() > fromUnbounded) std::sort(out.begin(), out.end());
}

}  // namespace q3
