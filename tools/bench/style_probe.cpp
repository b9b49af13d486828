// The static and styled lightmap values a BSP draws at the named points of a
// .points file, read through the map's custom shader script as the engine
// reads it (tests/support/style_probe.h):
//
//   style_probe map.bsp scripts/q3map2_<map>.shader <game dir> map.points

#include <cstdio>
#include <fstream>
#include <iterator>
#include "bsp/bsp_file.h"
#include "support/style_probe.h"
#include "support/sample_maps.h"
int main(int argc, char** argv) {
    if (argc < 5) { std::fprintf(stderr, "usage: style_probe map.bsp script.shader gamedir map.points\n"); return 2; }
    std::ifstream f(argv[1], std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
    q3::Bsp bsp = q3::parseBsp(bytes, argv[1], false);
    std::ifstream sf(argv[2]);
    std::string script((std::istreambuf_iterator<char>(sf)), {});
    for (const q3test::PointCheck& c : q3test::readPointChecks(argv[4])) {
        auto p = q3test::probeStyles(bsp, script, argv[3], c.point, c.normal);
        if (!p) { std::printf("%s -\n", c.name.c_str()); continue; }
        std::printf("%s static %.2f", c.name.c_str(), double(p->staticValue));
        for (size_t k = 0; k < p->styles.size(); ++k) std::printf(" style%d %.2f", p->styles[k], double(p->values[k]));
        std::printf("\n");
    }
}
