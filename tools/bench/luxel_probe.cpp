// The lightmap values a BSP stores at the named points of a .points file
// (maps/<map>.points), read from the BSP alone, so the outputs of two light
// compilers are read alike:
//
//   luxel_probe map.bsp map.points [-page 512]
//
// prints "name value" per point (mean of R, G, B on the byte scale), or
// "name -" where no lightmapped triangle is under the point.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "bsp/bsp_file.h"
#include "support/bsp_luxel_probe.h"
#include "support/sample_maps.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: luxel_probe map.bsp map.points [-page 512]\n");
        return 2;
    }
    std::ifstream f(argv[1], std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
    q3::Bsp bsp;
    try {
        bsp = q3::parseBsp(bytes, argv[1], false);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    for (int i = 3; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "-page") == 0) bsp.lightmapPageSize = std::atoi(argv[i + 1]);
    for (const q3test::PointCheck& c : q3test::readPointChecks(argv[2])) {
        auto p = q3test::probeLightmap(bsp, c.point, c.normal);
        if (p) std::printf("%s %.2f\n", c.name.c_str(), double(p->value));
        else std::printf("%s -\n", c.name.c_str());
    }
    return 0;
}
