// BSP images of every format the reader knows (IBSP 46/47, RBSP, FBSP):
// refused with BspError, or accepted as a BSP whose every index a consumer
// follows is in range, that writes back and reads again.
#include "fuzz/fuzz_target.h"

#include "bsp/bsp_file.h"
#include "bsp/bsp_info.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<uint8_t> bytes(data, data + size);
    q3::Bsp bsp;
    try {
        bsp = q3::parseBsp(bytes, "fuzz.bsp");
    } catch (const q3::BspError&) {
        return 0;  // refused
    }
    size_t touched = 0;
    for (const q3::BspSurface& s : bsp.surfaces) {
        for (int i = 0; i < s.numVerts; ++i) touched += bsp.drawVerts.at(size_t(s.firstVert + i)).color[0];
        touched += size_t(bsp.shaders.at(size_t(s.shaderNum)).name[0]);
    }
    touched += q3::describeBsp(bsp, "fuzz").size();
    // What was accepted writes back and reads again (a BspError here is a finding).
    const q3::Bsp again = q3::parseBsp(q3::serializeBsp(bsp), "again.bsp");
    if (again.surfaces.size() != bsp.surfaces.size()) __builtin_trap();
    return int(touched & 0);
}
