// Models for misc_model (.md3, .ase, .lwo, .obj, read with Assimp): their
// triangles grouped by the shader each part names, in the model's own
// coordinates (Quake units, z up), front faces counter-clockwise.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace q3 {

struct ModelVertex {
    glm::vec3 xyz{0};
    glm::vec3 normal{0};  // zero when the file gives none
    glm::vec2 st{0};      // t in the engine's top-down convention
};

struct ModelSurface {
    // The shader: an md3 surface's shader name (its path, as the game
    // reads it), an OBJ usemtl name, or for other formats the material's
    // diffuse texture path without extension (or its name); empty when
    // the file gives none.
    std::string material;
    std::vector<ModelVertex> verts;
    std::vector<uint32_t> indexes;  // triangles
};

struct Model {
    std::vector<ModelSurface> surfaces;
};

struct ModelError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Reads a model from its bytes; `path` (a game path) names it in errors and
// its extension picks the format. Throws ModelError for a file that is not
// a sound md3, that Assimp cannot read, crashes on or takes over a minute
// with (it reads in a child process: isolated_import.h), or that holds no
// triangles. An md3's first frame is used.
Model loadModel(const std::vector<uint8_t>& bytes, const std::string& path);

}  // namespace q3
