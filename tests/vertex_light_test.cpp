// Vertex light of a model soup against analytic values: an icosphere
// (shared vertices, radial normals) under a point light; each vertex facing
// the light gets I 7500 cos / d^2 at its position within 2% (q3map2's rule
// lights the vertex where it lies). A vertex in a shadow or in solid follows
// q3map2's retries on a 4-unit lattice and its surface mean. The same soup
// casts its umbra on the lightmapped floor below it. A panel lit per vertex
// and the same panel lightmapped agree over the surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/test_support.h"

using namespace q3;
using namespace q3test;

namespace {

const char* kShaders = R"(
textures/test/wall
{
	{
		map $lightmap
	}
}
)";

// An icosphere of `level` subdivisions, radius r at c, as one triangle soup.
size_t addSphere(Bsp& b, const glm::vec3& c, float r, int level, int shader) {
    const float t = (1 + std::sqrt(5.0f)) / 2;
    std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : v) p = glm::normalize(p);
    std::vector<int> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6,
                          7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto middle = [&](int a, int b2) {
            auto key = std::minmax(a, b2);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[size_t(a)] + v[size_t(b2)]));
            return mid[key] = int(v.size() - 1);
        };
        std::vector<int> g;
        for (size_t i = 0; i < f.size(); i += 3) {
            int a = f[i], b2 = f[i + 1], cc = f[i + 2];
            int ab = middle(a, b2), bc = middle(b2, cc), ca = middle(cc, a);
            g.insert(g.end(), {a, ab, ca, b2, bc, ab, cc, ca, bc, ab, bc, ca});
        }
        f = g;
    }
    BspSurface s{};
    s.shaderNum = shader;
    s.fogNum = -1;
    s.surfaceType = SurfaceTriangles;
    s.firstVert = int(b.drawVerts.size());
    s.numVerts = int(v.size());
    s.firstIndex = int(b.drawIndexes.size());
    s.numIndexes = int(f.size());
    s.lightmapNum = kLightmapByVertex;
    for (const glm::vec3& n : v) {
        BspDrawVert dv{};
        glm::vec3 p = c + n * r;
        dv.xyz = {p.x, p.y, p.z};
        dv.normal = {n.x, n.y, n.z};
        dv.st[0] = n.x;
        dv.st[1] = n.y;
        for (int k = 0; k < 4; ++k) dv.color[k] = 255;
        b.drawVerts.push_back(dv);
    }
    // Clockwise seen from outside, as the engine winds a front face.
    for (size_t i = 0; i < f.size(); i += 3) b.drawIndexes.insert(b.drawIndexes.end(), {f[i], f[i + 2], f[i + 1]});
    return addRoomSurface(b, s);
}

// A box of flat-shaded faces (four vertices each, the face's normal) as one
// triangle soup.
size_t addCrate(Bsp& b, const glm::vec3& mins, const glm::vec3& maxs, int shader) {
    BspSurface s{};
    s.shaderNum = shader;
    s.fogNum = -1;
    s.surfaceType = SurfaceTriangles;
    s.firstVert = int(b.drawVerts.size());
    s.firstIndex = int(b.drawIndexes.size());
    s.lightmapNum = kLightmapByVertex;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            glm::vec3 n(0);
            n[axis] = side ? 1.0f : -1.0f;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const int base = int(b.drawVerts.size()) - s.firstVert;
            for (int k = 0; k < 4; ++k) {
                glm::vec3 p;
                p[axis] = side ? maxs[axis] : mins[axis];
                p[u] = (k == 1 || k == 2) ? maxs[u] : mins[u];
                p[v] = (k >= 2) ? maxs[v] : mins[v];
                BspDrawVert dv{};
                dv.xyz = {p.x, p.y, p.z};
                dv.normal = {n.x, n.y, n.z};
                for (int c = 0; c < 4; ++c) dv.color[c] = 255;
                b.drawVerts.push_back(dv);
            }
            // Clockwise seen from outside.
            if (side) b.drawIndexes.insert(b.drawIndexes.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
            else b.drawIndexes.insert(b.drawIndexes.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    s.numVerts = int(b.drawVerts.size()) - s.firstVert;
    s.numIndexes = int(b.drawIndexes.size()) - s.firstIndex;
    return addRoomSurface(b, s);
}

// A flat square panel of n x n quads (side `size`, centred at c, facing up)
// as one surface: a triangle soup (vertex lit) or, with `lightmapped`, a
// planar surface of the same triangles.
size_t addPanel(Bsp& b, const glm::vec3& c, float size, int n, int shader, bool lightmapped) {
    BspSurface s{};
    s.shaderNum = shader;
    s.fogNum = -1;
    s.surfaceType = lightmapped ? SurfacePlanar : SurfaceTriangles;
    s.firstVert = int(b.drawVerts.size());
    s.firstIndex = int(b.drawIndexes.size());
    s.lightmapNum = lightmapped ? 0 : kLightmapByVertex;
    s.lightmapVecs[2] = {0, 0, 1};
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            BspDrawVert dv{};
            dv.xyz = {c.x + size * (float(x) / float(n) - 0.5f), c.y + size * (float(y) / float(n) - 0.5f), c.z};
            dv.normal = {0, 0, 1};
            dv.st[0] = float(x) / float(n);
            dv.st[1] = float(y) / float(n);
            for (int k = 0; k < 4; ++k) dv.color[k] = 255;
            b.drawVerts.push_back(dv);
        }
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            int a = y * (n + 1) + x, r = a + 1, u = a + n + 1, ur = u + 1;
            // Clockwise seen from above.
            b.drawIndexes.insert(b.drawIndexes.end(), {a, u, r, r, u, ur});
        }
    s.numVerts = int(b.drawVerts.size()) - s.firstVert;
    s.numIndexes = int(b.drawIndexes.size()) - s.firstIndex;
    return addRoomSurface(b, s);
}

}  // namespace

// The sphere soup of the test below in a box room under a point light,
// written as <t>/baseq3/maps/<name>.bsp; returns the path and the sphere's
// surface index.
std::pair<std::filesystem::path, size_t> sphereRoom(const TempDir& t, const char* name) {
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 230\"\n\"light\" \"300\"\n}\n";
    Bsp b = m.build();
    const size_t sphere = addSphere(b, glm::vec3(0, 0, 110), 40, 3, b.surfaces[0].shaderNum);
    return {writeMap(t.path(), name, b), sphere};
}

TEST(ModelShadow, AModelSoupShadowsTheLightmappedFloorWhereItsUmbraFalls) {
    // Light at height 230 over a sphere of radius 40 centred at height 110:
    // the sphere covers 19.5 degrees around the downward axis as seen from
    // the light, so the floor is in umbra out to 230 tan(19.5) = 81 units
    // from the axis and lit by the inverse square and cosine beyond it.
    TempDir t;
    writeShaders(t.path(), kShaders);
    auto [path, sphere] = sphereRoom(t, "shadow");
    LitMap lit = lightMap(path, "");
    const float photons = 300.0f * 7500.0f;
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(40, 16, 0), glm::vec3(-24, -56, 0)}) {
        auto probe = probeLuxel(lit.run, lit.run.bsp, p, {0, 0, 1});
        ASSERT_TRUE(probe.has_value());
        EXPECT_LT(probe->value.x, 0.5f) << "in the sphere's shadow at " << p.x << " " << p.y;
    }
    for (const glm::vec3 p : {glm::vec3(160, 0, 0), glm::vec3(0, -200, 0), glm::vec3(-150, 120, 0)}) {
        auto probe = probeLuxel(lit.run, lit.run.bsp, p, {0, 0, 1});
        ASSERT_TRUE(probe.has_value());
        const glm::vec3 toLight = glm::vec3(0, 0, 230) - probe->origin;
        const float d = glm::length(toLight);
        const float expected = photons / (d * d) * (toLight.z / d);
        EXPECT_NEAR(probe->value.x, expected, 0.01f * expected) << "outside the shadow at " << p.x << " " << p.y;
    }
    // The sphere's own lit side is not shadowed by its own triangles.
    const BspSurface& s = lit.run.bsp.surfaces[sphere];
    float top = 0;
    for (int k = 0; k < s.numVerts; ++k) top = std::max(top, lit.run.vertexes.light[size_t(s.firstVert + k)].x);
    EXPECT_GT(top, 0.9f * photons / (80.0f * 80.0f));
}

TEST(VertexLight, ASphereUnderAPointLightGetsTheInverseSquareAndCosineAtEachVertex) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    auto [path, sphere] = sphereRoom(t, "sphere");
    const float photons = 300.0f * 7500.0f;
    for (const char* opts : {""}) {
        LitMap lit = lightMap(path, opts);
        const BspSurface& s = lit.run.bsp.surfaces[sphere];
        ASSERT_EQ(s.surfaceType, SurfaceTriangles);
        size_t checked = 0;
        float worst = 0;
        for (int k = 0; k < s.numVerts; ++k) {
            const BspDrawVert& dv = lit.run.bsp.drawVerts[size_t(s.firstVert + k)];
            glm::vec3 p(dv.xyz.x, dv.xyz.y, dv.xyz.z), n(dv.normal.x, dv.normal.y, dv.normal.z);
            glm::vec3 toLight = glm::vec3(0, 0, 230) - p;
            float d = glm::length(toLight), cosine = glm::dot(n, toLight / d);
            if (cosine < 0.05f) continue;
            float expected = photons / (d * d) * cosine;
            float got = lit.run.vertexes.light[size_t(s.firstVert + k)].x;
            EXPECT_NEAR(got, expected, 0.02f * expected) << opts << " vertex " << k;
            worst = std::max(worst, std::fabs(got - expected) / expected);
            ++checked;
        }
        EXPECT_GT(checked, 190u) << opts;
        std::printf("%zu vertices, largest relative difference %.4f\n", checked, worst);
    }
}

// The room of the lattice tests: a light at height 200, a 2-unit slab at
// 100 over the origin and a solid block, and a soup of two triangles
// (normals up) on the corners A (under the slab), B, C (in the open) and D
// (30 units deep in the block), the last surface.
const glm::vec3 kLatticeSoup[4] = {{0, 0, 97.5f}, {128, 0, 97.5f}, {128, 64, 97.5f}, {-150, 0, 30}};

// The light of the lattice room's light (300 at height 200 over the origin)
// on an upward-facing point, unshadowed.
float directFromAbove(const glm::vec3& p) {
    const glm::vec3 toLight = glm::vec3(0, 0, 200) - p;
    const float dist = glm::length(toLight);
    return 300.0f * 7500.0f / (dist * dist) * (toLight.z / dist);
}

Bsp latticeRoom() {
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
    m.solids.push_back({glm::vec3(-32, -32, 100), glm::vec3(32, 32, 102)});
    m.solids.push_back({glm::vec3(-200, -50, 0), glm::vec3(-100, 50, 60)});
    Bsp b = m.build();
    addRoomTriangles(b, SurfaceTriangles, kLightmapByVertex, {std::begin(kLatticeSoup), std::end(kLatticeSoup)},
                     {{0, 0, 1}}, {0, 2, 1, 0, 3, 2});
    return b;
}

// q3map2's rules for a vertex that its own point does not light. A soup of
// two triangles (normals up) under a point light at height 200: vertex A
// lies 2.5 units under a 2-unit slab, so its own point is in the slab's
// shadow; of its lattice points 4 units up is inside the slab, 4 down is in
// the shadow too, and 8 up is above the slab: A takes the light there.
// Vertex D is 30 units deep in a solid block, as is every lattice point
// around it: it takes the mean of the surface's lit vertices. B and C lie
// in the open and are lit where they lie.
TEST(VertexLight, ADarkVertexTakesTheFirstLitLatticePointAndOneInSolidItsSurfaceMean) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    Bsp b = latticeRoom();
    const size_t soup = b.surfaces.size() - 1;
    const glm::vec3 a = kLatticeSoup[0], bv = kLatticeSoup[1], c = kLatticeSoup[2];
    LitMap lit = lightMap(writeMap(t.path(), "lattice", b), "");
    auto direct = directFromAbove;
    const int first = lit.run.bsp.surfaces[soup].firstVert;
    auto got = [&](int k) { return lit.run.vertexes.light[size_t(first + k)].x; };
    const float expectA = direct(a + glm::vec3(0, 0, 8)), expectB = direct(bv), expectC = direct(c);
    EXPECT_NEAR(got(0), expectA, 0.01f * expectA) << "A: the lattice point 8 units up";
    EXPECT_NEAR(got(1), expectB, 0.01f * expectB);
    EXPECT_NEAR(got(2), expectC, 0.01f * expectC);
    const float mean = (expectA + expectB + expectC) / 3.0f;
    EXPECT_NEAR(got(3), mean, 0.01f * mean) << "D: the mean of A, B and C";
}

// q3map2 takes a vertex's lattice point only in a cluster of the surface's
// leaves or one that sees them. The room of the lattice test is split at
// z = 101 into a lower leaf (cluster 0, which holds the soup) and an upper
// one (cluster 1, the light's) whose PVS row lacks cluster 0: vertex A's
// lattice points above the split no longer count, those below are in the
// slab's shadow, so A stays dark; B and C (cluster 0, which sees the light)
// are lit where they lie, and D in solid takes their mean.
TEST(VertexLight, ALatticePointInAClusterThatCannotSeeTheSurfaceGivesItNoLight) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    Bsp b = latticeRoom();
    const size_t soup = b.surfaces.size() - 1;
    // The room leaf (cluster 0, which holds the soup) becomes the part
    // below z = 101; a new leaf with the same brushes, cluster 1, takes the
    // part above.
    const int32_t roomRef = -3;
    BspLeaf upper = b.leafs[2];
    upper.cluster = 1;
    upper.numLeafSurfaces = 0;
    b.leafs.push_back(upper);
    b.planes.push_back({{0, 0, 1}, 101});
    BspNode split = b.nodes.back();
    split.planeNum = int32_t(b.planes.size() - 1);
    split.children[0] = -int32_t(b.leafs.size());  // the upper leaf
    split.children[1] = roomRef;
    b.nodes.push_back(split);
    for (size_t n = 0; n + 1 < b.nodes.size(); ++n)
        for (int32_t& c : b.nodes[n].children)
            if (c == roomRef) c = int32_t(b.nodes.size() - 1);
    // Cluster 0 sees both, cluster 1 only itself.
    b.visibility = {2, 0, 0, 0, 1, 0, 0, 0, 0x3, 0x2};
    const glm::vec3 bv = kLatticeSoup[1], c = kLatticeSoup[2];
    LitMap lit = lightMap(writeMap(t.path(), "clusters", b), "");
    auto direct = directFromAbove;
    const int first = lit.run.bsp.surfaces[soup].firstVert;
    auto got = [&](int k) { return lit.run.vertexes.light[size_t(first + k)].x; };
    const float expectB = direct(bv), expectC = direct(c);
    EXPECT_EQ(got(0), 0.0f) << "A: its lit lattice points are in cluster 1";
    EXPECT_NEAR(got(1), expectB, 0.01f * expectB);
    EXPECT_NEAR(got(2), expectC, 0.01f * expectC);
    const float mean = (expectB + expectC) / 2.0f;
    EXPECT_NEAR(got(3), mean, 0.01f * mean) << "D: the mean of B and C";
}

// The lattice room's light over a 32-unit drawn panel facing down at
// height z, centred over the origin.
Bsp roomUnderPanel(float z) {
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
    m.polygons.push_back({{{-16, -16, z}, {16, -16, z}, {16, 16, z}, {-16, 16, z}}, {0, 0, -1}, "textures/test/wall"});
    return m.build();
}

// q3map2 ignores shadow-ray hits within 1.5 units of a vertex: a vertex 1
// unit under a small drawn panel is lit by the light straight above it as
// if the panel were not there (without the rule it would be dark there and
// take the light of its lattice point above the panel, 4 units higher).
TEST(VertexLight, AHitWithinTheInhibitRadiusDoesNotShadowAVertex) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    Bsp b = roomUnderPanel(101);
    const glm::vec3 under(0, 0, 100);
    const size_t soup = addRoomTriangles(b, SurfaceTriangles, kLightmapByVertex,
                                         {under, glm::vec3(128, 0, 100), glm::vec3(128, 64, 100)}, {{0, 0, 1}}, {0, 2, 1});
    LitMap lit = lightMap(writeMap(t.path(), "inhibit", b), "");
    const float expected = directFromAbove(under);
    const float got = lit.run.vertexes.light[size_t(lit.run.bsp.surfaces[soup].firstVert)].x;
    EXPECT_NEAR(got, expected, 0.01f * expected);
}

// With -areavertex the same holds for each sample, pushed 1 unit off its
// triangle: a small soup 2 units under the panel has its samples 1 unit
// under it, and they get the light above as if the panel were not there.
TEST(VertexLight, AHitWithinTheInhibitRadiusDoesNotShadowAnAreaVertexSample) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    Bsp b = roomUnderPanel(102);
    const std::vector<glm::vec3> corners = {glm::vec3(0, 0, 100), glm::vec3(8, 0, 100), glm::vec3(8, 4, 100)};
    const size_t soup = addRoomTriangles(b, SurfaceTriangles, kLightmapByVertex, corners, {{0, 0, 1}}, {0, 2, 1});
    LitMap lit = lightMap(writeMap(t.path(), "inhibit_area", b), "-areavertex");
    const float w[3] = {11.0f / 18.0f, 7.0f / 36.0f, 7.0f / 36.0f};
    for (int k = 0; k < 3; ++k) {
        // The vertex's sample: the middle of its part of the triangle, 1 up.
        const glm::vec3 at =
            corners[size_t(k)] * w[0] + corners[size_t((k + 1) % 3)] * w[1] + corners[size_t((k + 2) % 3)] * w[2] +
            glm::vec3(0, 0, 1);
        const float expected = directFromAbove(at);
        const float got = lit.run.vertexes.light[size_t(lit.run.bsp.surfaces[soup].firstVert + k)].x;
        EXPECT_NEAR(got, expected, 0.01f * expected) << "vertex " << k;
    }
}

// A crate soup in the corner of the room, touching the floor and a wall,
// lit from in front at about 45 degrees. With -areavertex the vertices of
// its lit faces that touch the floor are no darker than the floor's luxels
// beside them by more than 10% (the front face and the floor there see the
// light at nearly the same angle and distance). q3map2's rule lights those
// vertices where they lie, on the floor, and the 1.5-unit inhibit radius
// keeps the floor and the crate's own faces from shadowing them: they get
// the light at the face's angle, 0.85 of the floor's (asked: above 0.8).
TEST(VertexLight, ACrateTouchingTheFloorAndAWallHasNoDarkContactVerticesWithAreaVertex) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"-40 0 150\"\n\"light\" \"300\"\n}\n";
    Bsp b = m.build();
    const glm::vec3 mins(-256, -40, 0), maxs(-190, 40, 64);
    const size_t crate = addCrate(b, mins, maxs, b.surfaces[0].shaderNum);
    const std::filesystem::path path = writeMap(t.path(), "crate", b);
    const glm::vec3 light(-40, 0, 150);
    for (const char* opts : {"-areavertex", ""}) {
        const bool area = *opts != 0;
        LitMap lit = lightMap(path, opts);
        const BspSurface& s = lit.run.bsp.surfaces[crate];
        size_t checked = 0;
        float lowest = 1e9f;
        for (int k = 0; k < s.numVerts; ++k) {
            const BspDrawVert& dv = lit.run.bsp.drawVerts[size_t(s.firstVert + k)];
            glm::vec3 p(dv.xyz.x, dv.xyz.y, dv.xyz.z), n(dv.normal.x, dv.normal.y, dv.normal.z);
            if (p.z > 0.5f || n.z != 0) continue;  // side faces' vertices on the floor
            if (glm::dot(n, glm::normalize(light - p)) < 0.3f) continue;  // faces turned from the light
            // The floor luxel beside the vertex, 12 units out from the face.
            auto floor = probeLuxel(lit.run, lit.run.bsp, p + n * 12.0f, {0, 0, 1});
            ASSERT_TRUE(floor) << opts << " vertex " << k;
            const float got = lightGray(lit.run.vertexes.light[size_t(s.firstVert + k)]);
            const float beside = lightGray(floor->value);
            ASSERT_GT(beside, 10.0f);
            EXPECT_GE(got, (area ? 0.9f : 0.8f) * beside) << opts << " vertex " << k << " at " << p.x << " " << p.y
                                                          << " " << p.z;
            lowest = std::min(lowest, got / beside);
            ++checked;
        }
        EXPECT_EQ(checked, 2u) << opts << ": the front face's two floor vertices";
        std::printf("%s: %zu contact vertices, lowest vertex / floor luxel %.3f\n", area ? opts : "one point (q3map2)",
                    checked, lowest);
    }
}

// The same mesh (a 128-unit panel of 8 x 8 quads, 64 units under a point
// light off to one side) lit per vertex as a model soup and lightmapped as a
// planar surface: the light over the surface (the vertex colours
// interpolated over each triangle, the luxels over the panel) agrees within
// 5%, with q3map2's one point per vertex and with -areavertex.
TEST(VertexLight, TheSameMeshLitPerVertexAndLightmappedAgreesOverTheSurface) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    const glm::vec3 centre(0, 0, 64);
    const float size = 128;
    auto build = [&](bool lightmapped, const char* name) {
        BoxMap m;
        m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"40 0 128\"\n\"light\" \"300\"\n}\n";
        Bsp b = m.build();
        size_t panel = addPanel(b, centre, size, 8, b.surfaces[0].shaderNum, lightmapped);
        return std::make_pair(writeMap(t.path(), name, b), panel);
    };
    auto [lmPath, lmPanel] = build(true, "panel_lightmapped");
    auto [vPath, vPanel] = build(false, "panel_vertex");
    LitMap lm = lightMap(lmPath, "");
    int raw = lm.run.layout.surfaceRaw[lmPanel];
    ASSERT_GE(raw, 0);
    // The lightmap's mean over the panel: its luxels interpolated
    // bilinearly, so the luxels on the panel's edges count half (a quarter
    // in the corners).
    double luxelSum = 0, weights = 0;
    size_t luxels = 0;
    const RawLightmap& r = lm.run.layout.raws[size_t(raw)];
    for (size_t i = 0; i < r.luxelCount(); ++i) {
        const SurfaceSample& sm = r.samples[i];
        const float dx = std::fabs(sm.origin.x - centre.x), dy = std::fabs(sm.origin.y - centre.y);
        if (sm.cluster < 0 || dx > size / 2 + 0.01f || dy > size / 2 + 0.01f) continue;
        const double w = (dx > size / 2 - 0.01f ? 0.5 : 1.0) * (dy > size / 2 - 0.01f ? 0.5 : 1.0);
        luxelSum += w * lm.run.stores[size_t(raw)].light[i].x;
        weights += w;
        ++luxels;
    }
    ASSERT_GT(luxels, 40u);
    const double luxelMean = luxelSum / weights;
    for (const char* opts : {"", "-areavertex"}) {
        LitMap v = lightMap(vPath, opts);
        const BspSurface& s = v.run.bsp.surfaces[vPanel];
        ASSERT_EQ(s.surfaceType, SurfaceTriangles);
        // Gouraud shading's mean over each (equal-area) triangle is the mean
        // of its three vertices.
        double sum = 0;
        for (int k = 0; k < s.numIndexes; ++k)
            sum += v.run.vertexes.light[size_t(s.firstVert + v.run.bsp.drawIndexes[size_t(s.firstIndex + k)])].x;
        const double vertexMean = sum / double(s.numIndexes);
        std::printf("%s: lightmapped mean %.2f over %zu luxels, per-vertex mean %.2f (%.2f%%)\n", *opts ? opts : "one point",
                    luxelMean, luxels, vertexMean, 100.0 * (vertexMean / luxelMean - 1.0));
        EXPECT_NEAR(vertexMean, luxelMean, 0.05 * luxelMean) << opts;
    }
}

// A model soup whose stage is alpha-tested (alphaFunc GE128) casts its
// shadow only where its texture is drawn: a panel whose texture is opaque
// on its -x half and clear on its +x half, under a point light, shadows the
// floor under the opaque half only. Without the alpha test the whole panel
// shadows.
TEST(ModelShadow, AnAlphaTestedModelTextureCutsItsShadow) {
    // 8 x 8 texels, BGRA, bottom row first: alpha 255 in columns 0-3, 0 in 4-7.
    std::string tga(18, '\0');
    tga[2] = 2;
    tga[12] = 8;
    tga[14] = 8;
    tga[16] = 32;
    tga[17] = 8;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) tga += std::string{char(60), char(120), char(60), char(x < 4 ? 255 : 0)};
    for (bool alphaTested : {true, false}) {
        TempDir t;
        writeFile(t / "baseq3" / "textures" / "test" / "leaves.tga", tga);
        writeShaders(t.path(), std::string(kShaders) + "textures/test/leaves\n{\n\tcull none\n\t{\n\t\tmap textures/test/leaves.tga\n" +
                                   (alphaTested ? "\t\talphaFunc GE128\n" : "") + "\t}\n}\n");
        BoxMap m;
        m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 230\"\n\"light\" \"300\"\n}\n";
        Bsp b = m.build();
        BspShader leaves{};
        std::snprintf(leaves.name, sizeof(leaves.name), "textures/test/leaves");
        b.shaders.push_back(leaves);
        addPanel(b, glm::vec3(0, 0, 100), 128, 8, int(b.shaders.size() - 1), false);
        LitMap lit = lightMap(writeMap(t.path(), "leaves", b), "");
        auto opaque = probeLuxel(lit.run, lit.run.bsp, {-32, 0, 0}, {0, 0, 1});
        auto clear = probeLuxel(lit.run, lit.run.bsp, {32, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(opaque && clear);
        glm::vec3 toLight = glm::vec3(0, 0, 230) - clear->origin;
        const float d = glm::length(toLight), open = 300.0f * 7500.0f / (d * d) * (toLight.z / d);
        EXPECT_EQ(opaque->value.x, 0.0f) << "under the drawn half";
        if (alphaTested)
            EXPECT_NEAR(clear->value.x, open, 0.01f * open) << "under the clear half";
        else
            EXPECT_EQ(clear->value.x, 0.0f) << "without the alpha test the panel is opaque";
    }
}
