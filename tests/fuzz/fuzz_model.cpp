// misc_model files. Selector byte: md3, ase, obj or lwo (the name's
// extension decides the importer, as for a model path in a map). Refused
// with ModelError, or a model whose triangles index its own vertexes.
#include "fuzz/fuzz_target.h"

#include "model/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const char* const kExt[] = {"md3", "ase", "obj", "lwo"};
    q3fuzz::Input in{data, size};
    const std::string name = std::string("models/fuzz/m.") + kExt[in.takeByte() % 4];
    try {
        q3::Model m = q3::loadModel(in.rest(), name);
        for (const q3::ModelSurface& s : m.surfaces)
            for (uint32_t i : s.indexes)
                if (i >= s.verts.size()) __builtin_trap();
    } catch (const q3::ModelError&) {
    }
    return 0;
}
