// The HDR sidecars a relight reads back: selector byte 0 the RGBE set,
// 1 a float sidecar (.q3lf), 2 an OpenEXR page (through a file, as the
// reader takes a path). Each refuses with an exception or returns arrays
// of the sizes its header states.
#include "fuzz/fuzz_target.h"

#include <exception>

#include "hdr/hdr_files.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    q3fuzz::Input in{data, size};
    const uint8_t which = in.takeByte() % 3;
    try {
        if (which == 0) {
            q3::RgbeSet set = q3::decodeRgbeSet(in.rest());
            const size_t page = set.layers.size() * size_t(set.pageSize) * size_t(set.pageSize) * 4;
            for (const auto& p : set.pages)
                if (p.size() != page) __builtin_trap();
        } else if (which == 1) {
            std::string kind;
            uint32_t components = 0;
            std::vector<float> v = q3::decodeFloatSidecar(in.rest(), kind, components);
            if (components == 0 && !v.empty()) __builtin_trap();
        } else {
            const auto path = q3fuzz::scratchDir() / "page.exr";
            q3fuzz::writeFile(path, in.rest());
            int w = 0, h = 0;
            for (const q3::HdrLayer& l : q3::readExr(path.string(), w, h))
                if (l.rgb.size() != size_t(w) * size_t(h) * 3) __builtin_trap();
        }
    } catch (const std::exception&) {
    }
    return 0;
}
