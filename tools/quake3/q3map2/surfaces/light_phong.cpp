#include "light_phong.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace q3 {

std::vector<Vec3f> smoothNormals(const Bsp& bsp, const std::vector<SurfaceSettings>& settings) {
    std::vector<Vec3f> normals(bsp.drawVerts.size());
    std::vector<float> angle(bsp.drawVerts.size(), 0);
    for (size_t i = 0; i < bsp.drawVerts.size(); ++i) normals[i] = bsp.drawVerts[i].normal;
    bool any = false;
    for (size_t s = 0; s < bsp.surfaces.size(); ++s) {
        const BspSurface& surf = bsp.surfaces[s];
        if (surf.surfaceType == SurfaceTriangles) continue;
        float a = settings[s].shadeAngleDegrees * 3.14159265358979323846f / 180.0f;
        if (a <= 0) continue;
        any = true;
        for (int v = 0; v < surf.numVerts; ++v) angle[size_t(surf.firstVert + v)] = a;
    }
    if (!any) return normals;
    // Group vertices by exact position, in index order.
    std::map<std::tuple<float, float, float>, std::vector<uint32_t>> groups;
    for (uint32_t i = 0; i < bsp.drawVerts.size(); ++i)
        if (angle[i] > 0) groups[{bsp.drawVerts[i].xyz.x, bsp.drawVerts[i].xyz.y, bsp.drawVerts[i].xyz.z}].push_back(i);
    for (const auto& [pos, members] : groups) {
        if (members.size() < 2) continue;
        for (uint32_t i : members) {
            const Vec3f& ni = bsp.drawVerts[i].normal;
            float sx = 0, sy = 0, sz = 0;
            std::vector<Vec3f> votes;
            for (uint32_t j : members) {
                const Vec3f& nj = bsp.drawVerts[j].normal;
                float dot = std::clamp(ni.x * nj.x + ni.y * nj.y + ni.z * nj.z, -1.0f, 1.0f);
                if (std::acos(dot) >= std::min(angle[i], angle[j])) continue;
                bool seen = false;  // each distinct normal votes once
                for (const Vec3f& v : votes)
                    if (std::fabs(v.x - nj.x) < 0.01f && std::fabs(v.y - nj.y) < 0.01f && std::fabs(v.z - nj.z) < 0.01f) seen = true;
                if (seen) continue;
                votes.push_back(nj);
                sx += nj.x;
                sy += nj.y;
                sz += nj.z;
            }
            float l = std::sqrt(sx * sx + sy * sy + sz * sz);
            if (l > 1e-6f) normals[i] = {sx / l, sy / l, sz / l};
        }
    }
    return normals;
}

}  // namespace q3
