// Tessellation of bezier patch surfaces (grids of 3x3 quadratic pieces).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

struct PatchMesh {
    int width = 0, height = 0;            // vertices per row and per column
    std::vector<BspDrawVert> verts;       // row-major, width * height
    std::vector<uint32_t> indexes;        // triangles into verts
};

// Subdivides each 3x3 piece so that the curve strays at most `tolerance`
// units from its chords (like the engine's r_subdivisions, default 4), with
// every piece of a row (column) using the same count so neighbours meet.
// Attributes (st, lightmap st, normal, colour) are interpolated too.
PatchMesh tessellatePatch(const BspDrawVert* control, int width, int height, float tolerance = 4.0f,
                          int maxLevel = 16);

// The patch surface at parameters (u, v) in [0,1] across the whole control
// grid, each 3x3 piece taking an equal share (the engine's lightmap mapping).
BspDrawVert evaluatePatch(const BspDrawVert* control, int width, int height, float u, float v);

// Length of the longest row (alongU) or column of the tessellated patch.
float patchLongestCurve(const BspDrawVert* control, int width, int height, bool alongU);

// The mesh q3map2's light stage lights a patch with (its lightmap mesh, and
// the pieces a patch's surface light is cut into): each 3x3 piece halved
// `iterations` times by midpoints of the control net (normals and colours
// stay on the net), then every other point moved onto the curve (position,
// st and lightmap st only), then the columns and rows within 0.1 unit of
// the line through their neighbours dropped. Each quad is two triangles in
// `indexes`, the diagonals alternating like a checkerboard (forEachMeshQuad).
PatchMesh q3map2PatchMesh(const BspDrawVert* control, int width, int height, int iterations);
// q3map2PatchMesh at the light stage's iterations: 0 to 3 as the patch's
// longest curve is at most 128, 256, 512 units or longer (its patch
// subdivisions, 8).
PatchMesh q3map2LightMesh(const BspDrawVert* control, int width, int height);

// The quads of a mesh built by q3map2PatchMesh, as
// q3map2 walks them: row by row, each from its corner (x, y) down, across and
// up, every other quad starting a corner on (so its first triangle is q[0],
// q[1], q[2] and its second q[0], q[2], q[3]). `flat`: the fourth corner
// lies within 0.1 unit of the plane through the first three.
template <class Fn>
void forEachMeshQuad(const PatchMesh& mesh, Fn&& fn) {
    for (size_t i = 0; i + 5 < mesh.indexes.size(); i += 6) {
        const uint32_t q[4] = {mesh.indexes[i], mesh.indexes[i + 1], mesh.indexes[i + 2], mesh.indexes[i + 5]};
        const Vec3f &a = mesh.verts[q[0]].xyz, &b = mesh.verts[q[1]].xyz, &c = mesh.verts[q[2]].xyz,
                    &d = mesh.verts[q[3]].xyz;
        const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
        const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
        const bool flat = len > 0 && std::fabs((nx * (d.x - a.x) + ny * (d.y - a.y) + nz * (d.z - a.z)) / len) < 0.1;
        fn(q, flat);
    }
}

// A mesh's extent along its rows and its columns as q3map2 sizes a patch's
// lightmap from it (q3map2PatchMesh's): each step between columns counts as
// its longest segment over the rows, and the steps are summed (rows alike).
struct MeshSpan {
    float alongRows = 0, alongColumns = 0;
};
MeshSpan meshSpan(const PatchMesh& mesh);

}  // namespace q3
