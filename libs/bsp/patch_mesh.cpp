#include "bsp/patch_mesh.h"

#include <algorithm>
#include <cmath>

namespace q3 {

namespace {

struct V {
    float p[3], st[2], lm[2], n[3], c[4];
};

V fromDraw(const BspDrawVert& d) {
    V v;
    for (int i = 0; i < 3; ++i) {
        v.p[i] = d.xyz[i];
        v.n[i] = d.normal[i];
    }
    for (int i = 0; i < 2; ++i) {
        v.st[i] = d.st[i];
        v.lm[i] = d.lightmap[i];
    }
    for (int i = 0; i < 4; ++i) v.c[i] = d.color[i];
    return v;
}

V quad(const V& a, const V& b, const V& c, float t) {
    float w0 = (1 - t) * (1 - t), w1 = 2 * t * (1 - t), w2 = t * t;
    V o;
    float* out = &o.p[0];
    const float *pa = &a.p[0], *pb = &b.p[0], *pc = &c.p[0];
    for (size_t i = 0; i < sizeof(V) / sizeof(float); ++i) out[i] = w0 * pa[i] + w1 * pb[i] + w2 * pc[i];
    return o;
}

BspDrawVert toDraw(const V& v) {
    BspDrawVert d{};
    for (int i = 0; i < 3; ++i) d.xyz[i] = v.p[i];
    float len = std::sqrt(v.n[0] * v.n[0] + v.n[1] * v.n[1] + v.n[2] * v.n[2]);
    for (int i = 0; i < 3; ++i) d.normal[i] = len > 0 ? v.n[i] / len : 0;
    for (int i = 0; i < 2; ++i) {
        d.st[i] = v.st[i];
        d.lightmap[i] = v.lm[i];
    }
    for (int i = 0; i < 4; ++i) d.color[i] = uint8_t(std::clamp(std::lround(v.c[i]), 0L, 255L));
    return d;
}

float deviation(const BspDrawVert& a, const BspDrawVert& b, const BspDrawVert& c) {
    float d2 = 0;
    for (int i = 0; i < 3; ++i) {
        float m = (2 * b.xyz[i] - a.xyz[i] - c.xyz[i]) * 0.25f;
        d2 += m * m;
    }
    return std::sqrt(d2);
}

int levelFor(float dev, float tolerance, int maxLevel) {
    if (!(dev > tolerance)) return 1;
    return std::clamp(int(std::ceil(std::sqrt(dev / tolerance))), 1, maxLevel);
}

// Two triangles a quad, as q3map2 splits its meshes' quads: each quad's
// corners from (x, y) down, across and up, every other quad starting a
// corner on, the first triangle q0 q1 q2 and the second q0 q2 q3.
void addAlternatingQuads(PatchMesh& mesh) {
    for (int y = 0; y + 1 < mesh.height; ++y)
        for (int x = 0; x + 1 < mesh.width; ++x) {
            const uint32_t pw[5] = {uint32_t(y * mesh.width + x), uint32_t((y + 1) * mesh.width + x),
                                    uint32_t((y + 1) * mesh.width + x + 1), uint32_t(y * mesh.width + x + 1),
                                    uint32_t(y * mesh.width + x)};
            const int r = (x + y) & 1;
            for (uint32_t i : {pw[r], pw[r + 1], pw[r + 2], pw[r], pw[r + 2], pw[r + 3]}) mesh.indexes.push_back(i);
        }
}

}  // namespace

PatchMesh tessellatePatch(const BspDrawVert* ctrl, int width, int height, float tolerance, int maxLevel) {
    PatchMesh m;
    if (width < 3 || height < 3 || width % 2 == 0 || height % 2 == 0) return m;
    tolerance = std::max(tolerance, 0.01f);
    int piecesX = (width - 1) / 2, piecesY = (height - 1) / 2;
    // One subdivision count per column of pieces (along u) and per row (along v).
    std::vector<int> levelU(size_t(piecesX), 1), levelV(size_t(piecesY), 1);
    for (int px = 0; px < piecesX; ++px)
        for (int row = 0; row < height; ++row) {
            const BspDrawVert* r = ctrl + row * width + px * 2;
            levelU[size_t(px)] = std::max(levelU[size_t(px)], levelFor(deviation(r[0], r[1], r[2]), tolerance, maxLevel));
        }
    for (int py = 0; py < piecesY; ++py)
        for (int col = 0; col < width; ++col) {
            const BspDrawVert* c = ctrl + py * 2 * width + col;
            levelV[size_t(py)] =
                std::max(levelV[size_t(py)], levelFor(deviation(c[0], c[width], c[2 * width]), tolerance, maxLevel));
        }
    // Parameter samples along each direction: (piece, t).
    std::vector<std::pair<int, float>> us, vs;
    for (int px = 0; px < piecesX; ++px)
        for (int k = 0; k < levelU[size_t(px)] + (px == piecesX - 1 ? 1 : 0); ++k)
            us.emplace_back(px, float(k) / float(levelU[size_t(px)]));
    for (int py = 0; py < piecesY; ++py)
        for (int k = 0; k < levelV[size_t(py)] + (py == piecesY - 1 ? 1 : 0); ++k)
            vs.emplace_back(py, float(k) / float(levelV[size_t(py)]));
    m.width = int(us.size());
    m.height = int(vs.size());
    m.verts.reserve(size_t(m.width) * size_t(m.height));
    for (const auto& [py, tv] : vs) {
        for (const auto& [px, tu] : us) {
            V rows[3];
            for (int j = 0; j < 3; ++j) {
                const BspDrawVert* r = ctrl + (py * 2 + j) * width + px * 2;
                rows[j] = quad(fromDraw(r[0]), fromDraw(r[1]), fromDraw(r[2]), tu);
            }
            m.verts.push_back(toDraw(quad(rows[0], rows[1], rows[2], tv)));
        }
    }
    for (int y = 0; y + 1 < m.height; ++y)
        for (int x = 0; x + 1 < m.width; ++x) {
            uint32_t a = uint32_t(y * m.width + x), b = a + 1, c = a + uint32_t(m.width), d = c + 1;
            m.indexes.insert(m.indexes.end(), {a, c, b, b, c, d});
        }
    return m;
}

BspDrawVert evaluatePatch(const BspDrawVert* ctrl, int width, int height, float u, float v) {
    int piecesX = (width - 1) / 2, piecesY = (height - 1) / 2;
    float fu = std::clamp(u, 0.0f, 1.0f) * float(piecesX), fv = std::clamp(v, 0.0f, 1.0f) * float(piecesY);
    int px = std::min(piecesX - 1, int(fu)), py = std::min(piecesY - 1, int(fv));
    float tu = fu - float(px), tv = fv - float(py);
    V rows[3];
    for (int j = 0; j < 3; ++j) {
        const BspDrawVert* r = ctrl + (py * 2 + j) * width + px * 2;
        rows[j] = quad(fromDraw(r[0]), fromDraw(r[1]), fromDraw(r[2]), tu);
    }
    return toDraw(quad(rows[0], rows[1], rows[2], tv));
}

float patchLongestCurve(const BspDrawVert* ctrl, int width, int height, bool alongU) {
    PatchMesh m = tessellatePatch(ctrl, width, height, 1.0f);
    float best = 0;
    int lines = alongU ? m.height : m.width, steps = alongU ? m.width : m.height;
    for (int a = 0; a < lines; ++a) {
        float len = 0;
        for (int b = 1; b < steps; ++b) {
            const BspDrawVert& p = alongU ? m.verts[size_t(a * m.width + b - 1)] : m.verts[size_t((b - 1) * m.width + a)];
            const BspDrawVert& q = alongU ? m.verts[size_t(a * m.width + b)] : m.verts[size_t(b * m.width + a)];
            float dx = q.xyz.x - p.xyz.x, dy = q.xyz.y - p.xyz.y, dz = q.xyz.z - p.xyz.z;
            len += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        best = std::max(best, len);
    }
    return best;
}

namespace {

float distance(const Vec3f& a, const Vec3f& b) {
    const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// How far p lies from the line through a and b (from a when they meet).
float offLine(const Vec3f& p, const Vec3f& a, const Vec3f& b) {
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double px = p.x - a.x, py = p.y - a.y, pz = p.z - a.z;
    const double uu = ux * ux + uy * uy + uz * uz;
    const double t = uu > 0 ? (px * ux + py * uy + pz * uz) / uu : 0.0;
    const double dx = px - t * ux, dy = py - t * uy, dz = pz - t * uz;
    return float(std::sqrt(dx * dx + dy * dy + dz * dz));
}

}  // namespace

namespace {

// The midpoint of two control points, as q3map2 halves its control net:
// colours rounded down, the normal renormalised (a's if they cancel).
BspDrawVert midpoint(const BspDrawVert& a, const BspDrawVert& b) {
    BspDrawVert o{};
    for (int i = 0; i < 3; ++i) o.xyz[i] = (a.xyz[i] + b.xyz[i]) * 0.5f;
    for (int i = 0; i < 2; ++i) {
        o.st[i] = (a.st[i] + b.st[i]) * 0.5f;
        o.lightmap[i] = (a.lightmap[i] + b.lightmap[i]) * 0.5f;
    }
    for (int i = 0; i < 4; ++i) o.color[i] = uint8_t((int(a.color[i]) + int(b.color[i])) >> 1);
    const float nx = a.normal.x + b.normal.x, ny = a.normal.y + b.normal.y, nz = a.normal.z + b.normal.z;
    const float l = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (l > 0) o.normal = {nx / l, ny / l, nz / l};
    else o.normal = a.normal;
    return o;
}

// (prev + 2 mid + next) / 4: the curve's point for the net point `mid`.
void ontoCurve(const BspDrawVert& prev, BspDrawVert& mid, const BspDrawVert& next) {
    for (int i = 0; i < 3; ++i) mid.xyz[i] = (prev.xyz[i] + mid.xyz[i] * 2 + next.xyz[i]) * 0.25f;
    for (int i = 0; i < 2; ++i) {
        mid.st[i] = (prev.st[i] + mid.st[i] * 2 + next.st[i]) * 0.25f;
        mid.lightmap[i] = (prev.lightmap[i] + mid.lightmap[i] * 2 + next.lightmap[i]) * 0.25f;
    }
}

}  // namespace

PatchMesh q3map2PatchMesh(const BspDrawVert* control, int width, int height, int iterations) {
    PatchMesh mesh;
    if (width < 3 || height < 3 || width % 2 == 0 || height % 2 == 0) return mesh;
    // Rows of the control net, halved piece by piece.
    std::vector<std::vector<BspDrawVert>> net(static_cast<size_t>(height));
    for (int y = 0; y < height; ++y) net[size_t(y)].assign(control + size_t(y) * size_t(width), control + size_t(y + 1) * size_t(width));
    auto halve = [](std::vector<BspDrawVert>& line) {
        std::vector<BspDrawVert> out{line[0]};
        for (size_t j = 0; j + 2 < line.size(); j += 2) {
            const BspDrawVert a = midpoint(line[j], line[j + 1]), b = midpoint(line[j + 1], line[j + 2]);
            const BspDrawVert m = midpoint(a, b);
            out.insert(out.end(), {a, m, b, line[j + 2]});
        }
        line = std::move(out);
    };
    // q3map2 stops halving short of 128 points a side.
    constexpr size_t kMaxSide = 128;
    for (int it = 0; it < iterations && 2 * net[0].size() - 1 < kMaxSide && 2 * net.size() - 1 < kMaxSide; ++it) {
        for (auto& row : net) halve(row);
        const size_t w = net[0].size();
        std::vector<std::vector<BspDrawVert>> cols(w);
        for (size_t x = 0; x < w; ++x) {
            for (const auto& row : net) cols[x].push_back(row[x]);
            halve(cols[x]);
        }
        net.assign(cols[0].size(), {});
        for (size_t y = 0; y < net.size(); ++y)
            for (size_t x = 0; x < w; ++x) net[y].push_back(cols[x][y]);
    }
    const size_t w = net[0].size(), h = net.size();
    for (size_t x = 0; x < w; ++x)
        for (size_t y = 1; y + 1 < h; y += 2) ontoCurve(net[y - 1][x], net[y][x], net[y + 1][x]);
    for (size_t y = 0; y < h; ++y)
        for (size_t x = 1; x + 1 < w; x += 2) ontoCurve(net[y][x - 1], net[y][x], net[y][x + 1]);
    // Straight columns, then straight rows among the columns kept.
    constexpr float kLinear = 0.1f;
    std::vector<size_t> cols, rows;
    for (size_t x = 0; x < w; ++x) cols.push_back(x);
    for (size_t y = 0; y < h; ++y) rows.push_back(y);
    for (size_t j = 1; j + 1 < cols.size();) {
        float worst = 0;
        for (size_t y : rows)
            worst = std::max(worst, offLine(net[y][cols[j]].xyz, net[y][cols[j - 1]].xyz, net[y][cols[j + 1]].xyz));
        if (worst < kLinear) cols.erase(cols.begin() + std::ptrdiff_t(j));
        else ++j;
    }
    for (size_t j = 1; j + 1 < rows.size();) {
        float worst = 0;
        for (size_t x : cols)
            worst = std::max(worst, offLine(net[rows[j]][x].xyz, net[rows[j - 1]][x].xyz, net[rows[j + 1]][x].xyz));
        if (worst < kLinear) rows.erase(rows.begin() + std::ptrdiff_t(j));
        else ++j;
    }
    mesh.width = int(cols.size());
    mesh.height = int(rows.size());
    for (size_t y : rows)
        for (size_t x : cols) mesh.verts.push_back(net[y][x]);
    addAlternatingQuads(mesh);
    return mesh;
}

PatchMesh q3map2LightMesh(const BspDrawVert* control, int width, int height) {
    const float longest = std::max(patchLongestCurve(control, width, height, true),
                                   patchLongestCurve(control, width, height, false));
    int iterations = 0;
    while (iterations < 3 && 128.0f * float(1 << iterations) < longest) ++iterations;
    return q3map2PatchMesh(control, width, height, iterations);
}

MeshSpan meshSpan(const PatchMesh& mesh) {
    MeshSpan out;
    auto at = [&](int x, int y) -> const Vec3f& { return mesh.verts[size_t(y) * size_t(mesh.width) + size_t(x)].xyz; };
    for (int x = 0; x + 1 < mesh.width; ++x) {
        float step = 0;
        for (int y = 0; y < mesh.height; ++y) step = std::max(step, distance(at(x, y), at(x + 1, y)));
        out.alongRows += step;
    }
    for (int y = 0; y + 1 < mesh.height; ++y) {
        float step = 0;
        for (int x = 0; x < mesh.width; ++x) step = std::max(step, distance(at(x, y), at(x, y + 1)));
        out.alongColumns += step;
    }
    return out;
}

}  // namespace q3
