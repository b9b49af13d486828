// Drawable surfaces of a map being compiled: planar faces from the visible
// brush face pieces, bezier patches from patchDef2, triangle soups from
// misc_model entities (OBJ files through the VFS).
#pragma once

#include <vector>

#include "bsp_brushes.h"
#include "bsp_faces.h"
#include "common/log.h"
#include "vfs/vfs.h"

namespace q3 {

struct SurfaceOptions {
    int sampleSize = 0;  // -samplesize; 0: not given
};

// Appends to BuildMap::surfaces. Models that cannot be read are warned
// about (file and reason) and skipped.
void buildFaceSurfaces(BuildMap& bm, const std::vector<FacePiece>& faces, const SurfaceOptions& opt);
void buildPatchSurfaces(BuildMap& bm, const ShaderResolver& shaders, const SurfaceOptions& opt);
void buildModelSurfaces(BuildMap& bm, const ShaderResolver& shaders, const Vfs& vfs, const SurfaceOptions& opt,
                        Log& log);

// The entity a brush or patch of entity `e` is drawn with (func_group: world).
int owningEntity(const BuildMap& bm, int e);

}  // namespace q3
