// The one walk over a drawn surface's triangles: a planar surface's or a
// triangle soup's from the index lump, a patch's from a mesh the caller
// tessellates (each pass has its own: the trace scene's, the lightmap's,
// an emitter's). Triangles come in order, corners in order, each with
// its vertex index (into the surface's drawverts, or into the mesh).
#pragma once

#include <cstdint>
#include <type_traits>

#include "bsp/bsp_types.h"
#include "bsp/patch_mesh.h"

namespace q3 {

struct SurfaceTriangle {
    const BspDrawVert* v[3];
    int index[3];    // vertex indexes: into the surface's drawverts, or the patch mesh's
    size_t number;   // the triangle's place in the walk, from 0
};

namespace detail {

// Calls fn(t); a callback that returns false ends the walk.
template <class Fn>
bool visitTriangle(Fn& fn, const SurfaceTriangle& t) {
    if constexpr (std::is_same_v<decltype(fn(t)), bool>) return fn(t);
    else {
        fn(t);
        return true;
    }
}

}  // namespace detail

// The indexed triangles of a surface (planar faces, triangle soups, and a
// patch's own index lump entries); triangles with a corner outside the
// surface's vertices are skipped.
template <class Fn>
void forEachIndexedTriangle(const Bsp& bsp, const BspSurface& s, Fn&& fn) {
    const BspDrawVert* v = bsp.drawVerts.data() + s.firstVert;
    size_t number = 0;
    for (int k = 0; k + 2 < s.numIndexes; k += 3) {
        const int32_t* idx = &bsp.drawIndexes[size_t(s.firstIndex + k)];
        if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0 || idx[0] >= s.numVerts || idx[1] >= s.numVerts ||
            idx[2] >= s.numVerts)
            continue;
        const SurfaceTriangle t{{&v[idx[0]], &v[idx[1]], &v[idx[2]]}, {idx[0], idx[1], idx[2]}, number++};
        if (!detail::visitTriangle(fn, t)) return;
    }
}

// The triangles of a tessellated mesh.
template <class Fn>
void forEachMeshTriangle(const PatchMesh& mesh, Fn&& fn) {
    size_t number = 0;
    for (size_t k = 0; k + 2 < mesh.indexes.size(); k += 3) {
        const uint32_t a = mesh.indexes[k], b = mesh.indexes[k + 1], c = mesh.indexes[k + 2];
        const SurfaceTriangle t{{&mesh.verts[a], &mesh.verts[b], &mesh.verts[c]}, {int(a), int(b), int(c)}, number++};
        if (!detail::visitTriangle(fn, t)) return;
    }
}

// A patch's triangles from `tessellate()` (a PatchMesh of its control grid),
// any other surface's from its indexes.
template <class Tessellate, class Fn>
void forEachTriangle(const Bsp& bsp, const BspSurface& s, Tessellate&& tessellate, Fn&& fn) {
    if (s.surfaceType == SurfacePatch) {
        const PatchMesh mesh = tessellate();
        forEachMeshTriangle(mesh, fn);
    } else {
        forEachIndexedTriangle(bsp, s, fn);
    }
}

}  // namespace q3
