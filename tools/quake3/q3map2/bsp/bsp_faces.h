// Which parts of brush faces are drawn: faces are cut where other opaque
// brushes of the same entity cover them (CSG), and world faces that look
// out into the void of a sealed map are dropped.
#pragma once

#include <vector>

#include "bsp_build.h"
#include "common/log.h"

namespace q3 {

struct FacePiece {
    int brush = 0;  // index into BuildMap::brushes
    int side = 0;   // index into that brush's sides
    DWinding winding;
};

struct FaceStats {
    size_t sides = 0;           // drawable sides considered
    size_t hidden = 0;          // sides wholly covered by other brushes
    size_t fragmented = 0;      // sides cut into visible pieces
    size_t outside = 0;         // pieces dropped as facing the void
    bool leaked = false;        // an entity sees the void: outside faces kept
    int leakEntity = -1;
};

// A ray from `origin` along `dir` leaves every opaque world brush behind
// (reaches the void).
bool rayEscapes(const BuildMap& bm, const glm::dvec3& origin, const glm::dvec3& dir);

std::vector<FacePiece> visibleFaces(const BuildMap& bm, FaceStats& stats, Log& log);

}  // namespace q3
