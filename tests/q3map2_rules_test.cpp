// Rules of q3map2's that decide how shipped maps light, one small map each:
// each test lights a room built in code the way the rule says q3map2 lights
// it, with a control that differs only in what the rule is about.
#include <gtest/gtest.h>

#include "support/box_map.h"
#include "support/light_probe.h"
#include "support/test_support.h"
#include "bsp/bsp_file.h"

using namespace q3;
using namespace q3test;

namespace {

std::vector<glm::vec3> square(glm::vec3 centre, float half) {
    return {centre + glm::vec3(-half, -half, 0), centre + glm::vec3(half, -half, 0), centre + glm::vec3(half, half, 0),
            centre + glm::vec3(-half, half, 0)};
}

}  // namespace

// A lone CR does not end a line for q3map2, and q3map2 ignores the tokens
// after a directive's arguments: a surface light written after a surfaceparm
// with only a CR between them (OpenArena's dm17_jpad) lights nothing.
TEST(Q3map2Rules, ASurfaceLightAfterALoneCarriageReturnOnASurfaceparmLineIsNotRead) {
    const char* walls = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";
    for (bool loneCR : {true, false}) {
        TempDir t;
        writeShaders(t.path(), std::string(walls) + "textures/test/pad\n{\n\tsurfaceparm nomarks" +
                                   (loneCR ? "\r" : "\n") + "\tq3map_surfacelight 2000\n\tq3map_lightRGB 1 1 1\n}\n");
        BoxMap m;
        m.polygons.push_back({square({0, 0, 200}, 32), {0, 0, -1}, "textures/test/pad"});
        LitMap lit = lightMap(m.write(t.path(), loneCR ? "cr" : "lf"), "-fast");
        auto floor = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(floor.has_value());
        if (loneCR) {
            EXPECT_EQ(floor->value.x, 0.0f) << "the surface light shares a line with surfaceparm nomarks";
        } else {
            // The control: on its own line the light is read (a 64-unit square
            // 200 units up, so roughly 2000 * 3 * 0.25 * F with F about 0.03).
            EXPECT_GT(floor->value.x, 20.0f);
        }
    }
}

// q3map2 leaves out of its shadow casters every surface whose shader lump
// entry the BSP stage flagged nodraw, whatever the script says: the
// collision-only copies of patches that -patchmeta keeps (flags 0xc80) cast
// no second shadow under -patchshadows.
TEST(Q3map2Rules, ASurfaceFlaggedNodrawInTheBspCastsNoShadow) {
    for (bool nodraw : {true, false}) {
        TempDir t;
        writeShaders(t.path(), "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n"
                               "textures/test/slab\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
        BoxMap m;
        m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 200\"\n\"light\" \"300\"\n}\n";
        m.polygons.push_back({square({0, 0, 100}, 48), {0, 0, 1}, "textures/test/slab"});
        Bsp b = m.build();
        for (BspShader& s : b.shaders)
            if (nodraw && s.nameString() == "textures/test/slab") s.surfaceFlags |= flags::SurfNoDraw | flags::SurfNoLightmap;
        std::filesystem::path path = t.path() / "baseq3" / "maps" / "slab.bsp";
        writeFile(path, serializeBsp(b));
        LitMap lit = lightMap(path, "-fast");
        auto under = probeLuxel(lit.run, lit.run.bsp, {0, 0, 0}, {0, 0, 1});
        ASSERT_TRUE(under.has_value());
        const float open = 300.0f * 7500.0f / (200.0f * 200.0f);  // inverse square, straight down
        if (nodraw)
            EXPECT_NEAR(under->value.x, open, 0.02f * open) << "the nodraw slab casts no shadow";
        else
            EXPECT_EQ(under->value.x, 0.0f) << "the drawn slab shadows the floor under it";
    }
}
