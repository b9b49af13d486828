// Tessellation of bezier patch surfaces (grids of 3x3 quadratic pieces).
#pragma once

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

// Evaluates each 3x3 piece on an even grid of `stepsPerPiece` steps a side
// (no flatness test), each quad split in two along diagonals that alternate
// like a checkerboard, as q3map2 lays a patch's mesh over its lightmap.
PatchMesh tessellatePatchEvenly(const BspDrawVert* control, int width, int height, int stepsPerPiece);

// The patch surface at parameters (u, v) in [0,1] across the whole control
// grid, each 3x3 piece taking an equal share (the engine's lightmap mapping).
BspDrawVert evaluatePatch(const BspDrawVert* control, int width, int height, float u, float v);

// Length of the longest row (alongU) or column of the tessellated patch.
float patchLongestCurve(const BspDrawVert* control, int width, int height, bool alongU);

// A mesh's extent along its rows and its columns as q3map2 sizes a patch's
// lightmap from it: the columns (rows) whose points all lie within 0.1 unit
// of the line through their neighbours are dropped, then each remaining
// step between columns counts as its longest segment over the rows, and the
// steps are summed (rows alike).
struct MeshSpan {
    float alongRows = 0, alongColumns = 0;
};
MeshSpan meshSpan(const PatchMesh& mesh);

}  // namespace q3
