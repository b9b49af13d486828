// The .srf surface-extra file written by q3map2's BSP stage: per-surface
// shader, sample size, lightmap axis, shadow flags and patch curve length.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bsp/bsp_types.h"
#include "common/log.h"

namespace q3 {

struct SurfaceExtra {
    std::string shader;
    int parentSurface = -1;
    int entity = 0;
    int castShadows = 1;
    int receiveShadows = 1;
    int sampleSize = 0;          // 0: use the global default
    Vec3f ambientColor{0, 0, 0}; // zero: use the global ambient
    float longestCurve = 0;
    Vec3f lightmapAxis{0, 0, 0}; // zero: derive from the plane
    // Written as a comment after the surface number (as q3map2 does), never
    // read back: the surface type, its vertex and index counts, and whether
    // it is planar. type -1: no comment.
    int type = -1;
    int vertexCount = 0, indexCount = 0;
    bool planar = false;
};

struct SurfaceExtras {
    SurfaceExtra defaults;
    std::vector<SurfaceExtra> surfaces;
    const SurfaceExtra& forSurface(size_t i) const {
        return i < surfaces.size() ? surfaces[i] : defaults;
    }
};

// Parses .srf text; malformed blocks are warned about (with file and line)
// and skipped.
SurfaceExtras parseSrf(const std::string& text, const std::string& source, Log& log);
// The text of a .srf file for `extras`: the default block, then one block
// per surface with the keys that differ from it (shader always).
std::string formatSrf(const SurfaceExtras& extras, const std::string& comment);

// The lightmap axis q3map2's BSP stage records for a planar surface: the
// signed unit axis nearest the normal, ties going to z, then x, then y.
Vec3f srfPlaneAxis(const Vec3f& normal);
// For a curved patch: the first of -z, +z, -x, +x, -y, +y that every control
// vertex normal is within about 75 degrees of (dot at least 0.25), else zero
// (the light stage then maps the patch by its rows and columns).
Vec3f srfCurvedPatchAxis(const BspDrawVert* verts, size_t count);

// nullopt when the file does not exist.
std::optional<SurfaceExtras> readSrfFile(const std::filesystem::path& path, Log& log);

}  // namespace q3
