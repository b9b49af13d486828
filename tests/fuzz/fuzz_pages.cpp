// Page images a mapper hands back: -import's lightmap pages (selector even:
// a BSP of two 128 pages, the input its second page file, every other page
// as exported) and -ssbump's height maps (selector odd: decoded, and when
// small enough, turned into a bump map with few directions).
#include "fuzz/fuzz_target.h"

#include "image/image.h"
#include "ssbump.h"
#include "lightmap_export.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    q3fuzz::Input in{data, size};
    if ((in.takeByte() & 1) == 0) {
        q3::Bsp bsp;
        bsp.lightmaps.assign(bsp.lightmapPageBytes() * 2, 77);
        const auto dir = q3fuzz::scratchDir();
        const auto pages = q3::exportedPages(bsp);
        q3fuzz::writeFile(dir / pages[0].first, pages[0].second);
        q3fuzz::writeFile(dir / pages[1].first, in.rest());
        const std::vector<uint8_t> before = bsp.lightmaps;
        std::vector<std::string> problems;
        const bool ok = q3::importPages(bsp, dir, problems);
        if (ok != problems.empty()) __builtin_trap();
        if (!ok && bsp.lightmaps != before) __builtin_trap();
        if (bsp.lightmaps.size() != before.size()) __builtin_trap();
    } else if (auto img = q3::decodeImage(in.rest(), "height.tga")) {
        if (img->width <= 64 && img->height <= 64) {
            q3::ThreadPool pool(1);
            q3::SsbumpOptions opt;
            opt.directions = 8;
            const std::vector<uint8_t> rgb = q3::makeSsbump(*img, opt, pool);
            if (rgb.size() != size_t(img->width) * size_t(img->height) * 3) __builtin_trap();
        }
    }
    return 0;
}
