#include "light_phong.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace q3 {

namespace {

constexpr float kPositionEpsilon = 0.001f;  // coincident vertices
constexpr float kVoteEpsilon = 0.01f;       // one vote per distinct normal
constexpr double kAngleEpsilon = 0.000001;
constexpr size_t kMaxGroup = 256;

bool coincident(const Vec3f& a, const Vec3f& b) {
    return std::fabs(a.x - b.x) < kPositionEpsilon && std::fabs(a.y - b.y) < kPositionEpsilon &&
           std::fabs(a.z - b.z) < kPositionEpsilon;
}

bool sameNormal(const Vec3f& a, const Vec3f& b) {
    return std::fabs(a.x - b.x) <= kVoteEpsilon && std::fabs(a.y - b.y) <= kVoteEpsilon &&
           std::fabs(a.z - b.z) <= kVoteEpsilon;
}

// The vertices in cells of twice the position epsilon, so coincident ones
// are in the same or a neighbouring cell.
class PositionIndex {
public:
    explicit PositionIndex(const std::vector<BspDrawVert>& v) {
        for (uint32_t i = 0; i < v.size(); ++i) cells_[key(cell(v[i].xyz))].push_back(i);
    }
    // Indexes at and after `from` coincident with p, ascending.
    std::vector<uint32_t> near(const std::vector<BspDrawVert>& v, uint32_t from) const {
        std::vector<uint32_t> out;
        const auto c = cell(v[from].xyz);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
                    if (it == cells_.end()) continue;
                    for (uint32_t j : it->second)
                        if (j >= from && coincident(v[from].xyz, v[j].xyz)) out.push_back(j);
                }
        std::sort(out.begin(), out.end());
        return out;
    }

private:
    static std::array<int64_t, 3> cell(const Vec3f& p) {
        const float s = 1.0f / (2 * kPositionEpsilon);
        return {int64_t(std::floor(p.x * s)), int64_t(std::floor(p.y * s)), int64_t(std::floor(p.z * s))};
    }
    static uint64_t key(const std::array<int64_t, 3>& c) {
        return (uint64_t(c[0]) * 73856093u) ^ (uint64_t(c[1]) * 19349663u) ^ (uint64_t(c[2]) * 83492791u);
    }
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

}  // namespace

std::vector<Vec3f> smoothNormals(const Bsp& bsp, const std::vector<SurfaceSettings>& settings) {
    const std::vector<BspDrawVert>& v = bsp.drawVerts;
    std::vector<Vec3f> normals(v.size());
    for (size_t i = 0; i < v.size(); ++i) normals[i] = v[i].normal;
    std::vector<double> angle(v.size(), 0);
    std::vector<bool> done(v.size(), false);
    bool any = false;
    for (size_t s = 0; s < bsp.surfaces.size(); ++s) {
        const BspSurface& surf = bsp.surfaces[s];
        const double a = double(settings[s].shadeAngleDegrees) * 3.14159265358979323846 / 180.0;
        any |= a > 0;
        for (int k = 0; k < surf.numVerts; ++k) {
            const size_t f = size_t(surf.firstVert + k);
            if (f >= v.size()) break;
            angle[f] = a;
            if (surf.surfaceType == SurfaceTriangles) done[f] = true;  // soups keep their normals
        }
    }
    if (!any) return normals;
    const PositionIndex index(v);
    // As q3map2: in index order, a vertex not yet smoothed gathers the later
    // coincident ones within the smaller of the two angles, and they all
    // take the normalised sum of their distinct normals.
    for (uint32_t i = 0; i < v.size(); ++i) {
        if (done[i]) continue;
        std::vector<uint32_t> group;
        std::vector<Vec3f> votes;
        double sx = 0, sy = 0, sz = 0;
        for (uint32_t j : index.near(v, i)) {
            if (group.size() >= kMaxGroup) break;
            if (done[j]) continue;
            const double limit = std::min(angle[i], angle[j]);
            const Vec3f &a = v[i].normal, &b = v[j].normal;
            const double dot = std::clamp(double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z, -1.0, 1.0);
            if (std::acos(dot) + kAngleEpsilon >= limit) continue;
            group.push_back(j);
            done[j] = true;
            if (std::none_of(votes.begin(), votes.end(), [&](const Vec3f& n) { return sameNormal(n, b); }) &&
                votes.size() < kMaxGroup) {
                votes.push_back(b);
                sx += b.x, sy += b.y, sz += b.z;
            }
        }
        if (group.size() < 2) continue;
        const double l = std::sqrt(sx * sx + sy * sy + sz * sz);
        if (l == 0) continue;
        for (uint32_t j : group) normals[j] = {float(sx / l), float(sy / l), float(sz / l)};
    }
    return normals;
}

}  // namespace q3
