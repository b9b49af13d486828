#include "model/md3_check.h"

#include <cstring>

#include "common/strings.h"

namespace q3 {

namespace {

// Quake 3's md3 limits (the engine refuses files beyond them).
constexpr int32_t kMaxFrames = 1024, kMaxTags = 16, kMaxSurfaces = 32, kMaxShaders = 256, kMaxVerts = 4096,
                  kMaxTriangles = 8192;
constexpr int64_t kHeaderBytes = 108, kSurfaceHeaderBytes = 108, kFrameBytes = 56, kTagBytes = 112,
                  kTriangleBytes = 12, kShaderBytes = 68, kStBytes = 8, kVertexBytes = 8;

int32_t int32At(const std::vector<uint8_t>& b, int64_t at) {
    int32_t v = 0;
    std::memcpy(&v, &b[size_t(at)], 4);
    return v;
}

// A block of `count` records of `size` bytes at `offset` lies in [0, end).
bool inside(int64_t offset, int64_t count, int64_t size, int64_t end) {
    return offset >= 0 && count >= 0 && offset + count * size <= end;
}

std::string surfaceProblem(const std::vector<uint8_t>& b, int64_t at, int s, int32_t frames) {
    const int64_t size = int64_t(b.size());
    if (at < 0 || at + kSurfaceHeaderBytes > size) return format("surface %d lies outside the file", s);
    if (std::memcmp(&b[size_t(at)], "IDP3", 4) != 0) return format("surface %d has no IDP3 mark", s);
    const int32_t surfFrames = int32At(b, at + 72), shaders = int32At(b, at + 76), verts = int32At(b, at + 80),
                  tris = int32At(b, at + 84), ofsTris = int32At(b, at + 88), ofsShaders = int32At(b, at + 92),
                  ofsSt = int32At(b, at + 96), ofsXyz = int32At(b, at + 100), ofsEnd = int32At(b, at + 104);
    if (surfFrames != frames) return format("surface %d has %d frames, the model %d", s, surfFrames, frames);
    if (shaders < 0 || shaders > kMaxShaders) return format("surface %d has %d shaders (at most %d)", s, shaders, kMaxShaders);
    if (verts < 0 || verts > kMaxVerts) return format("surface %d has %d vertices (at most %d)", s, verts, kMaxVerts);
    if (tris < 0 || tris > kMaxTriangles) return format("surface %d has %d triangles (at most %d)", s, tris, kMaxTriangles);
    if (ofsEnd < kSurfaceHeaderBytes || at + ofsEnd > size) return format("surface %d ends outside the file", s);
    if (!inside(ofsTris, tris, kTriangleBytes, ofsEnd) || ofsTris < kSurfaceHeaderBytes)
        return format("surface %d's triangles lie outside it (offset %d)", s, ofsTris);
    if (!inside(ofsShaders, shaders, kShaderBytes, ofsEnd) || ofsShaders < kSurfaceHeaderBytes)
        return format("surface %d's shaders lie outside it (offset %d)", s, ofsShaders);
    if (!inside(ofsSt, verts, kStBytes, ofsEnd) || ofsSt < kSurfaceHeaderBytes)
        return format("surface %d's texture coordinates lie outside it (offset %d)", s, ofsSt);
    if (!inside(ofsXyz, int64_t(verts) * frames, kVertexBytes, ofsEnd) || ofsXyz < kSurfaceHeaderBytes)
        return format("surface %d's vertices lie outside it (offset %d)", s, ofsXyz);
    for (int32_t t = 0; t < tris * 3; ++t) {
        const int32_t i = int32At(b, at + ofsTris + int64_t(t) * 4);
        if (i < 0 || i >= verts) return format("surface %d's triangle %d names vertex %d of %d", s, t / 3, i, verts);
    }
    return {};
}

}  // namespace

std::string md3Problem(const std::vector<uint8_t>& b) {
    const int64_t size = int64_t(b.size());
    if (size < kHeaderBytes) return format("%lld bytes, shorter than an md3 header", (long long)size);
    if (std::memcmp(b.data(), "IDP3", 4) != 0) return "no IDP3 mark: not an md3";
    const int32_t version = int32At(b, 4), frames = int32At(b, 76), tags = int32At(b, 80), surfaces = int32At(b, 84),
                  ofsFrames = int32At(b, 92), ofsTags = int32At(b, 96), ofsSurfaces = int32At(b, 100),
                  ofsEnd = int32At(b, 104);
    if (version != 15) return format("version %d (md3 is 15)", version);
    if (frames < 1 || frames > kMaxFrames) return format("%d frames (1 to %d)", frames, kMaxFrames);
    if (tags < 0 || tags > kMaxTags) return format("%d tags (at most %d)", tags, kMaxTags);
    if (surfaces < 0 || surfaces > kMaxSurfaces) return format("%d surfaces (at most %d)", surfaces, kMaxSurfaces);
    if (ofsEnd < kHeaderBytes || ofsEnd > size) return format("ends at %d, outside the file of %lld bytes", ofsEnd, (long long)size);
    if (!inside(ofsFrames, frames, kFrameBytes, size)) return format("frames lie outside the file (offset %d)", ofsFrames);
    if (!inside(ofsTags, int64_t(tags) * frames, kTagBytes, size)) return format("tags lie outside the file (offset %d)", ofsTags);
    int64_t at = ofsSurfaces;
    for (int s = 0; s < surfaces; ++s) {
        if (std::string p = surfaceProblem(b, at, s, frames); !p.empty()) return p;
        at += int32At(b, at + 104);
    }
    return {};
}

}  // namespace q3
