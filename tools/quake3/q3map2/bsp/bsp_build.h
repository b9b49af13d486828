// The data the BSP stage passes from one step to the next: planes, brushes
// with their faces, and the drawable surfaces that end up in the BSP.
//
//   .map --parse--> MapFile --brushes--> BuildBrush (windings, bevels)
//        --faces--> visible face pieces (CSG against opaque brushes)
//        --surfaces--> BuildSurface (planar, patch, triangle soup)
//        --tree--> nodes and leafs --write--> .bsp + .srf
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "bsp/bsp_types.h"
#include "bsp/winding.h"
#include "map/map_file.h"
#include "shaders/shader_info.h"

namespace q3 {


struct ShaderFlags {
    int32_t contents = flags::ContentsSolid;
    int32_t surface = 0;
};
// Content and surface flags a shader's surfaceparms give a brush side.
ShaderFlags shaderFlags(const ShaderInfo& si);

// Planes stored in pairs (n, d) and (-n, -d) at 2k and 2k+1, axial normals
// snapped exactly, as the engine's tools do.
class PlaneSet {
public:
    int find(const glm::dvec3& normal, double dist);  // adds the pair when new
    const BspPlane& operator[](int i) const { return planes_[size_t(i)]; }
    glm::dvec3 normal(int i) const;
    double dist(int i) const { return planes_[size_t(i)].dist; }
    const std::vector<BspPlane>& all() const { return planes_; }

private:
    std::vector<BspPlane> planes_;
    std::unordered_map<uint64_t, std::vector<int>> buckets_;
};

struct BuildSide {
    int planeNum = -1;
    int shader = -1;         // index into BuildMap::shaders
    const MapBrushSide* source = nullptr;  // null for bevels
    bool bevel = false;
    DWinding winding;        // the side's face on the brush
};

struct BuildBrush {
    int entity = 0;          // index in MapFile::entities
    int mapBrush = 0;        // index within that entity
    int line = 0;
    std::vector<BuildSide> sides;  // first six are the axial -x +x -y +y -z +z
    glm::dvec3 mins{0}, maxs{0};
    int32_t contents = flags::ContentsSolid;
    int shader = -1;         // the brush's shader (its first drawn side's)
    bool opaque = true;      // solid and not translucent: hides faces, blocks light
};

struct BuildShader {
    std::string name;
    ShaderInfo info;
    ShaderFlags flags;
    int imageWidth = 64, imageHeight = 64;  // for texture coordinates
    bool imageFound = false;
};

// A drawable surface before it is written.
struct BuildSurface {
    int shader = -1;
    int entity = 0;              // entity whose model holds it (0: world)
    int32_t type = SurfacePlanar;
    std::vector<BspDrawVert> verts;
    std::vector<int32_t> indexes;
    int patchWidth = 0, patchHeight = 0;
    glm::dvec3 planeNormal{0};   // planar faces
    int sampleSize = 0;          // 0: the default
    int castShadows = 1, receiveShadows = 1;
    float longestCurve = 0;
    glm::dvec3 lightmapAxis{0};  // zero: the light stage picks it from the plane
    bool fromModel = false;      // a misc_model's triangles (filtered into leafs on both sides of a plane)
};

struct BuildMap {
    MapFile map;
    std::vector<BuildShader> shaders;
    std::unordered_map<std::string, int> shaderIndex;  // lower-case name
    PlaneSet planes;
    std::vector<BuildBrush> brushes;      // world brushes first, then per entity
    std::vector<BuildSurface> surfaces;   // world first, then per entity
    // Entities that become inline models ("*1", ...), in order.
    std::vector<int> modelEntities;
};

}  // namespace q3
