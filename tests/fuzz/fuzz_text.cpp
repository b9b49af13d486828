// The text readers that warn rather than refuse: .srf files, shader
// scripts and entity lumps. Selector byte: 0 .srf, 1 shader script,
// 2 entities (parsed, written back and parsed again to the same list).
#include "fuzz/fuzz_target.h"

#include "bsp/entities.h"
#include "bsp/srf_file.h"
#include "shaders/shader_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    q3fuzz::Input in{data, size};
    const uint8_t which = in.takeByte() % 3;
    const std::string text = in.text();
    q3::Log quiet(false, nullptr, nullptr);
    if (which == 0) {
        q3::SurfaceExtras extras = q3::parseSrf(text, "fuzz.srf", quiet);
        std::string back = q3::formatSrf(extras, "fuzz");
        q3::SurfaceExtras again = q3::parseSrf(back, "again.srf", quiet);
        if (again.surfaces.size() != extras.surfaces.size()) __builtin_trap();
    } else if (which == 1) {
        std::vector<q3::ShaderInfo> shaders = q3::parseShaderScript(text, "scripts/fuzz.shader", quiet);
        size_t n = 0;
        for (const q3::ShaderInfo& s : shaders) n += s.name.size() + s.suns.size();
        (void)n;
    } else {
        std::vector<q3::Entity> ents = q3::parseEntities(text, "fuzz entities", quiet);
        std::vector<q3::Entity> again = q3::parseEntities(q3::unparseEntities(ents), "again", quiet);
        if (again.size() != ents.size()) __builtin_trap();
    }
    return 0;
}
