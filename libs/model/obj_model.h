// Wavefront OBJ models for misc_model: triangles grouped by material
// (`usemtl` names the shader, as q3map2's model loader does).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace q3 {

struct ModelVertex {
    glm::vec3 xyz{0};
    glm::vec3 normal{0};  // zero when the file gives none
    glm::vec2 st{0};      // t already flipped to the engine's top-down convention
};

struct ModelSurface {
    std::string material;  // usemtl name; empty when none was given
    std::vector<ModelVertex> verts;
    std::vector<uint32_t> indexes;  // triangles
};

struct Model {
    std::vector<ModelSurface> surfaces;
};

struct ModelError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Faces with more than three corners are split into fans. Malformed lines
// throw ModelError naming `source` and the line.
Model parseObj(const std::string& text, const std::string& source);

}  // namespace q3
