// The checks an md3 must pass before the model importer reads it: Quake 3's
// layout (header, frames, tags, surfaces and their triangles, shaders, st
// and vertices) with every count within the engine's limits and every
// offset inside the file, and every triangle's corners among its surface's
// vertices. A file that fails any is refused with what is wrong, so a
// damaged or hostile md3 never reaches the importer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace q3 {

// Empty when the bytes are a sound md3; else what is wrong with them.
std::string md3Problem(const std::vector<uint8_t>& bytes);

}  // namespace q3
