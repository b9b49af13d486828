// The ambient cubes on a real map: oa_ctf2 relit with -fast, each lit cell
// just above a floor (a luxel facing up at most 40 units under it, within 8
// units sideways, the floor's light smooth around it) against that floor
// luxel. The cube's +Z face is the
// irradiance of a surface facing up at the cell, the luxel the irradiance of
// the floor under it: close, the cell a little higher. With -gridfit cube
// the fit's error is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "light_grid.h"
#include "support/light_probe.h"
#include "support/luxel_locator.h"
#include "support/test_support.h"

using namespace q3;

TEST(AmbientCubeCorpus, UpFacesAboveFloorsAgreeWithTheFloorBelow) {
    if (q3test::openArenaBasePath().empty()) GTEST_SKIP() << "needs the OpenArena packages";
    q3test::TempDir t;
    const std::filesystem::path bsp = q3test::extractCorpusMap("oa_ctf2", t.path());
    const char* extra = std::getenv("Q3L_CUBE_OPTS");
    const q3test::LitMap lit = q3test::lightMap(bsp, extra ? extra : "-fast -hdr", 2, q3test::openArenaBasePath());
    const GridLayout g = layoutGrid(lit.run.bsp, {64, 64, 128});
    const LuxelLocator floors(lit.run.layout);
    std::vector<double> ratios;
    for (size_t i = 0; i < lit.run.grid.size(); ++i) {
        const GridSample& s = lit.run.grid[i];
        if (!s.valid) continue;
        const int bx = g.bounds[0], by = g.bounds[1];
        const glm::vec3 c = g.mins + glm::vec3(float(int(i) % bx), float((int(i) / bx) % by), float(int(i) / (bx * by))) * g.size;
        auto ref = floors.find(c, {0, 0, 1}, 48);
        if (!ref) continue;
        const RawLightmap& raw = lit.run.layout.raws[ref->raw];
        const glm::vec3 p = raw.samples[ref->luxel].origin, n = raw.samples[ref->luxel].normal;
        if (n.z < 0.99f || c.z - p.z <= 0 || c.z - p.z > 40 || std::fabs(c.x - p.x) > 8 || std::fabs(c.y - p.y) > 8) continue;
        const float floorLight = lit.run.stores[ref->raw].light[ref->luxel].x, up = s.cube[4].x;
        if (floorLight < 4) continue;
        // Only where the floor's light is smooth (the floor 32 units around
        // within 10%): near a light low over the floor, or an edge of light,
        // a surface 15 to 40 units higher rightly gets other light.
        bool smooth = true;
        for (const glm::vec2 o : {glm::vec2(32, 0), glm::vec2(-32, 0), glm::vec2(0, 32), glm::vec2(0, -32)}) {
            auto nb = floors.find(p + glm::vec3(o, 0), {0, 0, 1}, 8);
            smooth = smooth && nb &&
                     std::fabs(lit.run.stores[nb->raw].light[nb->luxel].x / floorLight - 1) <= 0.10f;
        }
        if (!smooth) continue;
        ratios.push_back(double(up) / double(floorLight));
        if (std::getenv("Q3L_CUBE_DEBUG"))
            std::printf("cell %.0f %.0f %.0f dz %.1f up %.2f floor %.2f ratio %.3f\n", double(c.x), double(c.y), double(c.z),
                        double(c.z - p.z), double(up), double(floorLight), double(up) / double(floorLight));
    }
    ASSERT_GT(ratios.size(), 50u);
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios[ratios.size() / 2];
    const double within = double(std::count_if(ratios.begin(), ratios.end(), [](double r) { return std::fabs(r - 1) <= 0.10; })) /
                          double(ratios.size());
    std::printf("oa_ctf2 -fast: %zu cells over floors, up face / floor luxel median %.3f, %.1f%% within 10%%\n",
                ratios.size(), median, 100 * within);
    EXPECT_NEAR(median, 1.0, 0.05);
    EXPECT_GT(within, 0.90);
}
