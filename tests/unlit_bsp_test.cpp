// A BSP that no light stage has seen: q3map2's BSP stage marks every surface
// -3 (vertex lit), leaves lump 14 empty and writes a .srf beside it. The
// light stage must decide each surface's lighting as q3map2's light stage
// does (from the surface type and the shader), so such a BSP lights exactly
// like the same map marked lightmapped.
#include <gtest/gtest.h>

#include <cstring>
#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "bsp/srf_file.h"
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

textures/test/vertexlit
{
	surfaceparm nolightmap
	{
		map textures/test/vertexlit.tga
		rgbGen vertex
	}
}
)";

BoxMap testRoom() {
    BoxMap m;
    m.mins = {-256, -256, 0};
    m.maxs = {256, 256, 256};
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    m.quads.push_back({{{-64, -64, 48}, {64, -64, 48}, {64, 64, 48}, {-64, 64, 48}}, "textures/test/wall"});
    return m;
}

// The .srf q3map2's BSP stage writes for these surfaces: the plane's signed
// major axis and the default sample size.
SurfaceExtras upstreamSrf(const Bsp& b) {
    SurfaceExtras x;
    x.defaults.sampleSize = 16;
    for (const BspSurface& s : b.surfaces) {
        SurfaceExtra e = x.defaults;
        e.shader = b.shaders[size_t(s.shaderNum)].name;
        const Vec3f& n = s.lightmapVecs[2];
        float ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
        if (az >= ax && az >= ay) e.lightmapAxis = {0, 0, n.z > 0 ? 1.0f : -1.0f};
        else if (ax >= ay) e.lightmapAxis = {n.x > 0 ? 1.0f : -1.0f, 0, 0};
        else e.lightmapAxis = {0, n.y > 0 ? 1.0f : -1.0f, 0};
        x.surfaces.push_back(e);
    }
    return x;
}

void makeUnlit(Bsp& b) {
    for (BspSurface& s : b.surfaces) s.lightmapNum = kLightmapByVertex;
    b.lightmaps.clear();
    b.lightGrid.clear();
    for (BspDrawVert& v : b.drawVerts) {
        v.lightmap[0] = v.lightmap[1] = 0;
        for (int c = 0; c < 3; ++c) v.color[c] = 255;
    }
}

}  // namespace

TEST(UnlitBsp, LightsLikeTheSameMapMarkedLightmapped) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m = testRoom();
    Bsp marked = m.build();
    Bsp unlit = marked;
    makeUnlit(unlit);
    std::filesystem::path markedPath = t / "baseq3/maps/marked.bsp", unlitPath = t / "baseq3/maps/unlit.bsp";
    writeFile(markedPath, serializeBsp(marked));
    writeFile(unlitPath, serializeBsp(unlit));
    std::string srf = formatSrf(upstreamSrf(unlit), "test");
    writeFile(t / "baseq3/maps/marked.srf", srf);
    writeFile(t / "baseq3/maps/unlit.srf", srf);

    LitMap a = lightMap(markedPath, "-fast");
    LitMap b = lightMap(unlitPath, "-fast");
    ASSERT_GT(a.run.layout.raws.size(), 6u);
    ASSERT_EQ(a.run.layout.raws.size(), b.run.layout.raws.size());
    for (size_t r = 0; r < a.run.layout.raws.size(); ++r) {
        EXPECT_EQ(a.run.layout.raws[r].surfaces, b.run.layout.raws[r].surfaces);
        EXPECT_EQ(a.run.layout.raws[r].width, b.run.layout.raws[r].width);
        EXPECT_EQ(a.run.layout.raws[r].height, b.run.layout.raws[r].height);
    }
    EXPECT_GT(b.run.bsp.lightmaps.size(), 0u);
    EXPECT_EQ(a.run.bsp.lightmaps, b.run.bsp.lightmaps);
    ASSERT_EQ(a.run.bsp.surfaces.size(), b.run.bsp.surfaces.size());
    for (size_t i = 0; i < a.run.bsp.surfaces.size(); ++i) {
        EXPECT_GE(b.run.bsp.surfaces[i].lightmapNum, 0) << "surface " << i;
        EXPECT_EQ(a.run.bsp.surfaces[i].lightmapNum, b.run.bsp.surfaces[i].lightmapNum) << "surface " << i;
    }
    for (size_t v = 0; v < a.run.bsp.drawVerts.size(); ++v) {
        EXPECT_EQ(a.run.bsp.drawVerts[v].lightmap[0], b.run.bsp.drawVerts[v].lightmap[0]);
        EXPECT_EQ(a.run.bsp.drawVerts[v].lightmap[1], b.run.bsp.drawVerts[v].lightmap[1]);
    }
    // And the light is the analytic point light on the floor under it.
    auto p = probeLuxel(b.run, b.run.bsp, {128, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(p.has_value());
    glm::vec3 toLight = glm::vec3(0, 0, 128) - p->origin;
    float d = glm::length(toLight);
    float expected = 300.0f * 7500.0f / (d * d) * glm::dot(p->normal, toLight / d);
    EXPECT_NEAR(p->value.x, expected, 0.01f * expected);
}

namespace {
float redOf(const BspDrawVert& v) { return float(v.color[0]); }
}  // namespace

TEST(UnlitBsp, SoupsAndNolightmapShadersStayVertexLit) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m = testRoom();
    m.quads.push_back({{{-200, -200, 16}, {-150, -200, 16}, {-150, -150, 16}, {-200, -150, 16}}, "textures/test/vertexlit"});
    m.quads.push_back({{{150, 150, 16}, {200, 150, 16}, {200, 200, 16}, {150, 200, 16}}, "textures/test/wall"});
    Bsp b = m.build();
    const size_t nolightmap = b.surfaces.size() - 2, soup = b.surfaces.size() - 1;
    b.surfaces[soup].surfaceType = SurfaceTriangles;
    b.surfaces[soup].lightmapVecs[2] = {0, 0, 0};
    makeUnlit(b);
    // The lightmapped marks of a shipped BSP are not read either: a soup the
    // BSP claims has a lightmap is still vertex lit.
    b.surfaces[soup].lightmapNum = 0;
    std::filesystem::path path = t / "baseq3/maps/vl.bsp";
    writeFile(path, serializeBsp(b));
    LitMap lit = lightMap(path, "-fast");
    LitMap area = lightMap(path, "-fast -areavertex");
    for (size_t i : {nolightmap, soup}) {
        EXPECT_EQ(lit.run.bsp.surfaces[i].lightmapNum, kLightmapByVertex) << "surface " << i;
        EXPECT_EQ(lit.run.layout.surfaceRaw[i], -1) << "surface " << i;
        const BspSurface& s = lit.run.bsp.surfaces[i];
        const BspDrawVert* dvs = &lit.run.bsp.drawVerts[size_t(s.firstVert)];
        auto pos = [&](int k) { return glm::vec3(dvs[k].xyz.x, dvs[k].xyz.y, dvs[k].xyz.z); };
        auto irradiance = [](const glm::vec3& p) {
            glm::vec3 toLight = glm::vec3(0, 0, 128) - p;
            float d = glm::length(toLight);
            return 300.0f * 7500.0f / (d * d) * toLight.z / d;
        };
        for (int v = 0; v < s.numVerts; ++v) {
            // As q3map2: the light at the vertex (the sample sits 1 unit off the surface).
            const float atVertex = irradiance(pos(v));
            EXPECT_NEAR(redOf(dvs[v]), std::min(255.0f, atVertex), 1.0f + 0.03f * atVertex)
                << "surface " << i << " vertex " << v;
            // -areavertex: a vertex stands for the part of its triangles
            // nearer to it than to their other corners, and gets the mean
            // light over that part, found here by a fine grid over each triangle.
            double sum = 0;
            int n = 0;
            for (int tri = 0; tri + 2 < s.numIndexes; tri += 3) {
                const int32_t* idx = &lit.run.bsp.drawIndexes[size_t(s.firstIndex + tri)];
                int c = idx[0] == v ? 0 : idx[1] == v ? 1 : idx[2] == v ? 2 : -1;
                if (c < 0) continue;
                const int steps = 60;
                for (int a = 0; a <= steps; ++a)
                    for (int bi = 0; a + bi <= steps; ++bi) {
                        float w[3] = {float(a) / steps, float(bi) / steps, float(steps - a - bi) / steps};
                        if (w[c] < w[(c + 1) % 3] || w[c] < w[(c + 2) % 3]) continue;
                        sum += irradiance(pos(idx[0]) * w[0] + pos(idx[1]) * w[1] + pos(idx[2]) * w[2]);
                        ++n;
                    }
            }
            ASSERT_GT(n, 0);
            const float expected = float(sum / n);
            // Vertex light in bytes, truncated.
            const BspDrawVert& av = area.run.bsp.drawVerts[size_t(s.firstVert + v)];
            EXPECT_NEAR(redOf(av), std::min(255.0f, expected), 1.0f + 0.03f * expected)
                << "surface " << i << " vertex " << v << " (-areavertex)";
        }
    }
    size_t lightmapped = 0;
    for (const BspSurface& s : lit.run.bsp.surfaces) lightmapped += s.lightmapNum >= 0;
    EXPECT_EQ(lightmapped, lit.run.bsp.surfaces.size() - 2);
}

TEST(UnlitBsp, NolmMakesEverySurfaceVertexLit) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    Bsp b = testRoom().build();
    makeUnlit(b);
    std::filesystem::path path = t / "baseq3/maps/nolm.bsp";
    writeFile(path, serializeBsp(b));
    LitMap lit = lightMap(path, "-fast -nolm");
    for (const BspSurface& s : lit.run.bsp.surfaces) EXPECT_EQ(s.lightmapNum, kLightmapByVertex);
    EXPECT_TRUE(lit.run.bsp.lightmaps.empty());
    EXPECT_TRUE(lit.run.layout.raws.empty());
}
