// Relighting real OpenArena maps: the output validates, every lump the light
// stage does not own is unchanged, the run is deterministic, and the
// lightmaps agree with the ones q3map2 shipped at least as well as the
// stored regression floors (sampled at every lightmapped vertex; see
// docs/light-quality.md). A change that moves these numbers must update
// the floors in the same commit and say why.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "bsp/bsp_file.h"
#include "support/lightmap_metrics.h"
#include "support/light_probe.h"
#include "support/test_support.h"
#include "surface_settings.h"
#include "world_settings.h"

using namespace q3;

namespace {

struct Case {
    const char* pk3;  // nullptr: the copy the game would load
    const char* map;
    const char* options;  // the map's own _q3map2_cmdline light options
    double pearson, within25, medianLo, medianHi;
};

void expectSameExceptLight(const Bsp& in, const Bsp& out, const char* map) {
    EXPECT_EQ(0, std::memcmp(in.shaders.data(), out.shaders.data(), in.shaders.size() * sizeof(BspShader))) << map;
    EXPECT_EQ(in.planes.size(), out.planes.size());
    EXPECT_EQ(0, std::memcmp(in.planes.data(), out.planes.data(), in.planes.size() * sizeof(BspPlane))) << map;
    EXPECT_EQ(0, std::memcmp(in.nodes.data(), out.nodes.data(), in.nodes.size() * sizeof(BspNode))) << map;
    EXPECT_EQ(0, std::memcmp(in.leafs.data(), out.leafs.data(), in.leafs.size() * sizeof(BspLeaf))) << map;
    EXPECT_EQ(in.leafSurfaces, out.leafSurfaces) << map;
    EXPECT_EQ(in.leafBrushes, out.leafBrushes) << map;
    EXPECT_EQ(0, std::memcmp(in.models.data(), out.models.data(), in.models.size() * sizeof(BspModel))) << map;
    EXPECT_EQ(0, std::memcmp(in.brushes.data(), out.brushes.data(), in.brushes.size() * sizeof(BspBrush))) << map;
    EXPECT_EQ(0, std::memcmp(in.brushSides.data(), out.brushSides.data(), in.brushSides.size() * sizeof(BspBrushSide)));
    EXPECT_EQ(in.drawIndexes, out.drawIndexes) << map;
    EXPECT_EQ(in.visibility, out.visibility) << map;
    ASSERT_EQ(in.drawVerts.size(), out.drawVerts.size());
    for (size_t i = 0; i < in.drawVerts.size(); ++i) {
        const BspDrawVert &a = in.drawVerts[i], &b = out.drawVerts[i];
        ASSERT_EQ(0, std::memcmp(&a.xyz, &b.xyz, sizeof(a.xyz) + sizeof(a.st))) << map << " drawvert " << i;
        ASSERT_EQ(0, std::memcmp(&a.normal, &b.normal, sizeof(a.normal))) << map << " drawvert " << i;
        ASSERT_EQ(a.color[3], b.color[3]);
    }
    ASSERT_EQ(in.surfaces.size(), out.surfaces.size());
    for (size_t i = 0; i < in.surfaces.size(); ++i) {
        BspSurface a = in.surfaces[i], b = out.surfaces[i];
        a.lightmapNum = b.lightmapNum = 0;
        ASSERT_EQ(0, std::memcmp(&a, &b, sizeof(a))) << map << " surface " << i;
    }
    EXPECT_EQ(out.lightGrid.size() % 8, 0u);
    EXPECT_EQ(out.lightmaps.size() % kLightmapPageBytes, 0u);
}

}  // namespace

TEST(LightCorpus, RelightsOpenArenaMapsCloseToTheShippedLightmaps) {
    SKIP_WITHOUT_CORPUS();
    // Floors: what this light stage reaches today over the surfaces the engine
    // draws (oa_ctf2 with its -bounce 8 0.954 / 97.1% / 1.000, oa_minia 0.872 / 22.6% / 0.618,
    // aggressor 0.944 / 75.1% / 0.965, kaos 0.762 / 56.3% / 0.919, q3dm6ish 0.909 / 90.5% / 1.000),
    // less what Embree's code paths on another CPU may move: a regression fails.
    // aggressor and kaos moved down when points on a node's plane began to
    // count as in the open leaf, as in q3map2: relit by upstream q3map2 with
    // the same options, kaos agrees with the shipped map to 0.668 / 51.9% /
    // 0.905 and this stage 0.664 / 53.0% / 0.907 (both with every shader file
    // read in alphabetical order, as upstream was given them). aggressor's
    // within-25% moved down again when lightmaps of at most 2 x 2 luxels
    // took their dimmest colour as q3map2 stores them: against upstream's
    // own relight it rose from 97.3% to 98.6% (against the shipped map
    // upstream 0.795 / 46.8%, this stage 0.798 / 47.1%).
    const Case cases[] = {
        {nullptr, "oa_ctf2", "-dark -fast -filter -patchshadows -dirty -bounce 8 -samples 3 -gamma 1", 0.935, 0.955, 0.99,
         1.01},
        // Darker than shipped at the median vertex (0.60): so is upstream q3map2
        // relighting it with the same options (0.878 / 22.6% / 0.594, see
        // docs/light-quality.md); the shipped lightmaps have less dirt than
        // -dirty gives. (Lightmaps merged across shaders and patches sized
        // as q3map2 does took it from 0.872 / 22.6% / 0.618 to 0.871 / 21.9%
        // / 0.600.)
        {nullptr, "oa_minia", "-patchshadows -dirty -fast -filter -super 2", 0.855, 0.215, 0.59, 0.63},
        // openarena-081-maps versions that keep their light entities (no cmdline recorded).
        {"pak1-maps.pk3", "aggressor", "-fast -patchshadows", 0.935, 0.745, 0.955, 0.985},
        {"pak1-maps.pk3", "kaos", "-fast -patchshadows", 0.74, 0.555, 0.905, 0.935},
        {"pak1-maps.pk3", "q3dm6ish", "-fast -patchshadows", 0.875, 0.88, 0.99, 1.01},
    };
    q3test::TempDir t;
    for (const Case& c : cases) {
        std::filesystem::path bsp = c.pk3 ? q3test::extractCorpusMapFrom(c.pk3, c.map, t.path())
                                          : q3test::extractCorpusMap(c.map, t.path());
        Bsp original = readBspFile(bsp);
        q3test::LitMap lit = q3test::lightMap(bsp, c.options, 2, q3test::openArenaBasePath());
        std::vector<uint8_t> bytes = serializeBsp(lit.run.bsp);
        Bsp relit = parseBsp(bytes, std::string(c.map) + " (relit)");
        expectSameExceptLight(original, relit, c.map);
        LightmapAgreement m = compareLightmaps(original, relit);
        std::printf("%s: %zu vertices, pearson %.3f, within 25%% %.1f%%, median ratio %.3f\n", c.map, m.vertices, m.pearson,
                    100 * m.within25, m.medianRatio);
        EXPECT_GT(m.vertices, 4000u);
        EXPECT_GE(m.pearson, c.pearson) << c.map;
        EXPECT_GE(m.within25, c.within25) << c.map;
        EXPECT_GE(m.medianRatio, c.medianLo) << c.map;
        EXPECT_LE(m.medianRatio, c.medianHi) << c.map;
    }
}

TEST(LightCorpus, ThreadCountDoesNotChangeTheOutput) {
    SKIP_WITHOUT_CORPUS();
    q3test::TempDir t;
    std::filesystem::path bsp = q3test::extractCorpusMap("oa_ctf2", t.path());
    // Bounced light included: its transfers and bounces are gathered per
    // patch in a fixed order, whatever thread found them.
    const char* opts = "-fast -samples 2 -dirty -bounce 8";
    q3test::LitMap one = q3test::lightMap(bsp, opts, 1, q3test::openArenaBasePath());
    q3test::LitMap two = q3test::lightMap(bsp, opts, 2, q3test::openArenaBasePath());
    EXPECT_TRUE(serializeBsp(one.run.bsp) == serializeBsp(two.run.bsp));
}

// The light grid through the light tree against every light traced, on a
// real map with over a thousand area lights: the light arriving at each grid
// point (the sum of its cube's faces) within 1% mean and 5% largest, with
// fewer shadow rays. Without -fast: with it (as with -fastgrid) the grid's
// area lights stop at their falloff tolerance and are traced without cuts.
TEST(LightCorpus, TheLightTreeGridStaysWithinItsErrorOnOaCtf2) {
    SKIP_WITHOUT_CORPUS();
    q3test::TempDir t;
    std::filesystem::path bsp = q3test::extractCorpusMap("oa_ctf2", t.path());
    q3test::LitMap exhaustive = q3test::lightMap(bsp, "-hdr -nolighttree", 2, q3test::openArenaBasePath());
    q3test::LitMap cut = q3test::lightMap(bsp, "-hdr", 2, q3test::openArenaBasePath());
    EXPECT_GT(cut.run.summary.count("lights"), 1000u);
    EXPECT_LT(cut.run.summary.count("rays traced"), exhaustive.run.summary.count("rays traced") / 2);
    q3test::GridLightError err;
    ASSERT_TRUE(q3test::gridLightError(exhaustive.run.grid, cut.run.grid, err));
    EXPECT_GT(err.cells, 1000u);
    EXPECT_LT(err.mean, 0.01);
    EXPECT_LT(err.largest, 0.05);
}

// Without -fast (q3map2's default) the luxels that hundreds of oa_ctf2's
// lights reach take cuts too: within 1% mean and 5% largest of every light
// traced, with fewer rays, and the same at one and two threads.
TEST(LightCorpus, TheLightTreeLuxelsStayWithinTheirErrorOnOaCtf2) {
    SKIP_WITHOUT_CORPUS();
    q3test::TempDir t;
    std::filesystem::path bsp = q3test::extractCorpusMap("oa_ctf2", t.path());
    q3test::LitMap exhaustive = q3test::lightMap(bsp, "-nogrid -nolighttree", 2, q3test::openArenaBasePath());
    q3test::LitMap cut = q3test::lightMap(bsp, "-nogrid", 2, q3test::openArenaBasePath());
    q3test::LitMap cut1 = q3test::lightMap(bsp, "-nogrid", 1, q3test::openArenaBasePath());
    EXPECT_LT(cut.run.summary.count("rays traced") * 4, exhaustive.run.summary.count("rays traced") * 3);
    q3test::GridLightError err;
    ASSERT_TRUE(q3test::luxelLightError(exhaustive.run, cut.run, err));
    EXPECT_GT(err.cells, 10000u);
    EXPECT_LT(err.mean, 0.01);
    EXPECT_LT(err.largest, 0.05);
    EXPECT_GT(err.mean, 0.0) << "the luxels took cuts";
    ASSERT_EQ(cut.run.stores.size(), cut1.run.stores.size());
    for (size_t r = 0; r < cut.run.stores.size(); ++r) EXPECT_EQ(cut.run.stores[r].light, cut1.run.stores[r].light) << r;
}

// The lighting kind of every surface (lightmap, vertex, none) is decided as
// q3map2's light stage decides it, from the surface type and the shader, not
// from the BSP's own marks. Every shipped map was lit by q3map2 (or id's
// q3map, which wrote -1 where q3map2 writes -3), so its marks are the
// reference. The few surfaces that disagree have shaders that OpenArena's
// data defines differently from what the map was compiled with: they are
// listed, and any other disagreement fails.
TEST(LightCorpus, LightingKindsMatchTheShippedMarks) {
    SKIP_WITHOUT_CORPUS();
    const std::map<std::string, int> expected = {
        // Shipped lightmapped; today's shader says surfaceparm nolightmap.
        {"oa_ctf2old textures/sfx/xflame3", 14},
        {"q3dm6ish textures/skies/xtoxicsky_q3ctf3", 20},
        // Shipped vertex lit; today's shader has no surfaceparm that asks for it.
        {"slimefac textures/cosmo_sfx/decal2", 4},
    };
    q3test::TempDir t;
    std::set<std::string> seen;
    size_t maps = 0, surfaces = 0;
    std::map<std::string, int> disagree;
    for (const q3test::CorpusEntry& e : q3test::corpusBspEntries()) {
        std::string name = std::filesystem::path(e.entry).stem().string();
        if (!seen.insert(name).second) continue;
        std::filesystem::path bsp = q3test::extractCorpusMap(name, t.path());
        CaptureLog log;
        CommonOptions common;
        common.game.basePaths = {q3test::openArenaBasePath()};
        common.game.fsGames = {"baseoa"};
        LightInputs in = loadLightInputs(bsp, common, log);
        std::vector<SurfaceSettings> ss = resolveSurfaceSettings(in, LightOptions{}, log);
        for (size_t i = 0; i < ss.size(); ++i) {
            const BspSurface& s = in.bsp.surfaces[i];
            if (s.surfaceType == SurfaceFlare) continue;
            bool shippedLightmap = s.lightmapNum >= 0;
            if (shippedLightmap == (ss[i].lighting == SurfaceLighting::Lightmap)) continue;
            disagree[name + " " + ss[i].shader->name]++;
        }
        ++maps;
        surfaces += ss.size();
    }
    for (auto& [k, n] : disagree) std::printf("%5d surfaces: %s\n", n, k.c_str());
    std::printf("%zu maps, %zu surfaces\n", maps, surfaces);
    EXPECT_GT(maps, 60u);
    EXPECT_GT(surfaces, 100000u);
    EXPECT_EQ(disagree, expected);
}
