// Small BSPs built in code for light tests: a hollow box room (six wall
// brushes, their inner faces drawn) with optional solid boxes inside, a BSP
// tree whose one empty leaf is the room's interior, and the given entities.
// Every drawn face is a lightmapped planar quad facing into the room.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"

namespace q3test {

struct BoxSolid {
    glm::vec3 mins, maxs;
    std::string shader = "textures/test/wall";
    bool drawn = true;     // its faces are surfaces (else only a brush)
    int skipFace = -1;     // face index not drawn (0..5: -x +x -y +y -z +z)
    bool structural = false;  // also filed in the solid leaf (else only in the room's, like a detail brush)
};

struct BoxMap {
    glm::vec3 mins{-256, -256, 0}, maxs{256, 256, 256};  // the room's interior
    float wall = 16;
    std::string wallShader = "textures/test/wall";
    std::string ceilingShader;  // empty: wallShader
    std::vector<BoxSolid> solids;
    std::string entities;       // entity text after worldspawn
    std::string worldspawnKeys; // extra "key" "value" lines for worldspawn
    // Extra surfaces: quads given by 4 corners (in order) with a shader.
    struct Quad {
        glm::vec3 v[4];
        std::string shader;
    };
    std::vector<Quad> quads;
    // Extra convex polygons (a triangle fan), facing `normal`.
    struct Polygon {
        std::vector<glm::vec3> v;
        glm::vec3 normal;
        std::string shader;
    };
    std::vector<Polygon> polygons;

    q3::Bsp build() const;
    // Writes <dir>/baseq3/maps/<name>.bsp and returns its path.
    std::filesystem::path write(const std::filesystem::path& dir, const std::string& name) const;
};

// Appends surface `s` (built after BoxMap::build) to the world model and to
// the room's leaf; returns its index.
size_t addRoomSurface(q3::Bsp& b, const q3::BspSurface& s);
// Appends a surface of the given type and lightmap number (a page, or
// kLightmapByVertex) with the first surface's shader: its vertices at
// `points` with `normals` (one for all when a single one is given), its
// triangles `indexes`; returns its index (addRoomSurface).
size_t addRoomTriangles(q3::Bsp& b, int surfaceType, int lightmapNum, const std::vector<glm::vec3>& points,
                        const std::vector<glm::vec3>& normals, const std::vector<int32_t>& indexes);
// Writes `b` as <dir>/baseq3/maps/<name>.bsp and returns its path.
std::filesystem::path writeMap(const std::filesystem::path& dir, const std::string& name, const q3::Bsp& b);

// Writes scripts/test.shader under <dir>/baseq3.
void writeShaders(const std::filesystem::path& dir, const std::string& text);

// The furnace: a closed 512-unit box whose six walls all emit
// q3map_surfacelight 100 (one piece each, no backsplash) and reflect
// grey / 255 (textures/test/glow, written under <dir>/baseq3).
BoxMap furnaceBox(const std::filesystem::path& dir, uint8_t grey);

}  // namespace q3test
