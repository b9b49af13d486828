// The BSP records in memory. Quake 3's IBSP records are laid out exactly as
// on disk (little endian); the Raven format's wider records (RBSP, and
// qfusion's FBSP, which shares its layout) are held as the IBSP record plus
// their extra style slots (RavenData), so every stage reads one shape.
// See docs/formats.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace q3 {

inline constexpr int kBspVersion = 46;
inline constexpr int kBspLumpCount = 17;  // the lumps every format shares
inline constexpr int kLightmapPageSize = 128;
inline constexpr size_t kLightmapPageBytes = 128 * 128 * 3;

// The three file formats: IBSP (Quake 3 46; Quake Live, Wolfenstein and
// Enemy Territory 47), RBSP 1 (Jedi Outcast and Academy, Elite Force,
// Soldier of Fortune 2) and FBSP 1 (qfusion: RBSP's layout, its own ident).
enum class BspFormat { Ibsp, Rbsp, Fbsp };
const char* bspFormatName(BspFormat f);  // "IBSP", "RBSP", "FBSP"
inline bool isRaven(BspFormat f) { return f != BspFormat::Ibsp; }

// A lump's name in messages (lump 17 is IBSP's advertisements, RBSP's light
// array).
const char* lumpName(int lump, BspFormat format = BspFormat::Ibsp);

// Style slots of the Raven formats: slot 0 is the static light; an unused
// slot has style 255 and lightmap number -3.
inline constexpr int kStyleSlots = 4;
inline constexpr uint8_t kStyleNormal = 0, kStyleNone = 255;
// The Raven formats' switchable lights take styles from this up (q3map2's).
inline constexpr size_t kMaxSwitchedLights = 32;

enum LumpIndex : int {
    LumpEntities = 0,
    LumpShaders,
    LumpPlanes,
    LumpNodes,
    LumpLeafs,
    LumpLeafSurfaces,
    LumpLeafBrushes,
    LumpModels,
    LumpBrushes,
    LumpBrushSides,
    LumpDrawVerts,
    LumpDrawIndexes,
    LumpFogs,
    LumpSurfaces,
    LumpLightmaps,
    LumpLightGrid,
    LumpVisibility,
};


enum SurfaceType : int32_t {
    SurfaceBad = 0,
    SurfacePlanar = 1,
    SurfacePatch = 2,
    SurfaceTriangles = 3,
    SurfaceFlare = 4,
    SurfaceFoliage = 5,  // Wolfenstein: ET's foliage; never in a Quake 3 BSP
};

// Quake 3 content and surface flags (the game's surfaceflags.h values).
namespace flags {
inline constexpr int32_t ContentsSolid = 0x1, ContentsLava = 0x8, ContentsSlime = 0x10, ContentsWater = 0x20,
                         ContentsFog = 0x40, ContentsAreaPortal = 0x8000, ContentsPlayerClip = 0x10000,
                         ContentsMonsterClip = 0x20000, ContentsClusterPortal = 0x100000,
                         ContentsDoNotEnter = 0x200000, ContentsBotClip = 0x400000, ContentsOrigin = 0x1000000,
                         ContentsDetail = 0x8000000, ContentsStructural = 0x10000000,
                         ContentsTranslucent = 0x20000000;
inline constexpr int32_t SurfSlick = 0x2, SurfSky = 0x4, SurfNoImpact = 0x10, SurfNoMarks = 0x20,
                         SurfNoDraw = 0x80, SurfHint = 0x100, SurfSkip = 0x200, SurfNoLightmap = 0x400,
                         SurfPointLight = 0x800, SurfMetalSteps = 0x1000, SurfNoSteps = 0x2000,
                         SurfNonSolid = 0x4000, SurfLightFilter = 0x8000, SurfAlphaShadow = 0x10000,
                         SurfNoDlight = 0x20000, SurfDust = 0x40000;
}  // namespace flags

inline constexpr int32_t kLightmapNone = -1;
inline constexpr int32_t kLightmapByVertex = -3;

struct Vec3f {
    float x, y, z;
    float& operator[](int i) { return (&x)[i]; }
    float operator[](int i) const { return (&x)[i]; }
};

struct BspShader {
    char name[64];
    int32_t surfaceFlags;
    int32_t contentFlags;
    std::string nameString() const;
};

struct BspPlane {
    Vec3f normal;
    float dist;
};

struct BspNode {
    int32_t planeNum;
    int32_t children[2];  // negative: -(leaf + 1)
    int32_t mins[3];
    int32_t maxs[3];
};

struct BspLeaf {
    int32_t cluster;
    int32_t area;
    int32_t mins[3];
    int32_t maxs[3];
    int32_t firstLeafSurface;
    int32_t numLeafSurfaces;
    int32_t firstLeafBrush;
    int32_t numLeafBrushes;
};

struct BspModel {
    Vec3f mins;
    Vec3f maxs;
    int32_t firstSurface;
    int32_t numSurfaces;
    int32_t firstBrush;
    int32_t numBrushes;
};

struct BspBrush {
    int32_t firstSide;
    int32_t numSides;
    int32_t shaderNum;
};

struct BspBrushSide {
    int32_t planeNum;
    int32_t shaderNum;
};

struct BspDrawVert {
    Vec3f xyz;
    float st[2];
    float lightmap[2];
    Vec3f normal;
    uint8_t color[4];
};

struct BspFog {
    char shader[64];
    int32_t brushNum;
    int32_t visibleSide;
};

struct BspSurface {
    int32_t shaderNum;
    int32_t fogNum;
    int32_t surfaceType;
    int32_t firstVert;
    int32_t numVerts;
    int32_t firstIndex;
    int32_t numIndexes;
    int32_t lightmapNum;
    int32_t lightmapX, lightmapY;
    int32_t lightmapWidth, lightmapHeight;
    Vec3f lightmapOrigin;
    Vec3f lightmapVecs[3];
    int32_t patchWidth;
    int32_t patchHeight;
};

struct BspGridPoint {
    uint8_t ambient[3];
    uint8_t directed[3];
    uint8_t latLong[2];
};

// The Raven formats' extra slots, one record per surface, vertex and brush
// side (same indices as Bsp's own lists). Slot 0 lives in the IBSP record.
struct RavenSurface {
    uint8_t lightmapStyles[kStyleSlots];
    uint8_t vertexStyles[kStyleSlots];
    int32_t lightmapNum[kStyleSlots - 1];  // slots 1..3
    int32_t lightmapX[kStyleSlots - 1];
    int32_t lightmapY[kStyleSlots - 1];
};

struct RavenVertex {
    float lightmap[kStyleSlots - 1][2];   // slots 1..3
    uint8_t color[kStyleSlots - 1][4];
};

// One grid cell's four style slots (on disk 30 bytes, shared by the cells
// whose values are within a few steps, through lump 17's index array).
struct RavenGridPoint {
    uint8_t ambient[kStyleSlots][3];
    uint8_t directed[kStyleSlots][3];
    uint8_t styles[kStyleSlots];
    uint8_t latLong[2];
};

struct RavenData {
    std::vector<RavenSurface> surfaces;
    std::vector<RavenVertex> verts;
    std::vector<int32_t> brushSideSurfaces;  // the surface a side made, -1 none
    // The grid, one point per cell (slot 0 also in Bsp::lightGrid).
    std::vector<RavenGridPoint> grid;
};

static_assert(sizeof(RavenSurface) == 44);
static_assert(sizeof(RavenVertex) == 36);
static_assert(sizeof(RavenGridPoint) == 30);
static_assert(sizeof(BspShader) == 72);
static_assert(sizeof(BspPlane) == 16);
static_assert(sizeof(BspNode) == 36);
static_assert(sizeof(BspLeaf) == 48);
static_assert(sizeof(BspModel) == 40);
static_assert(sizeof(BspBrush) == 12);
static_assert(sizeof(BspBrushSide) == 8);
static_assert(sizeof(BspDrawVert) == 44);
static_assert(sizeof(BspFog) == 72);
static_assert(sizeof(BspSurface) == 104);
static_assert(sizeof(BspGridPoint) == 8);

// How the lumps sat in the file they were read from, so an unchanged BSP is
// written back byte for byte whatever tool wrote it.
// Writers differ in lump order and padding; some add an 18th header entry,
// which lands in headerGap and is kept as it was.
// The header has 17 entries (Quake 3's own compiler) or 18 (q3map2 and the
// Raven formats: the 18th is Quake Live's advertisements or RBSP's grid
// index array); headerLumps says which, so a file is written back with the
// header it had.
inline constexpr int kBspMaxLumps = 18;
inline constexpr int kLumpExtra = 17;  // IBSP advertisements, RBSP light array
struct BspLayout {
    std::vector<int> order;  // non-empty lump indices in file order
    std::array<int32_t, kBspMaxLumps> offset{};
    std::array<int32_t, kBspMaxLumps> length{};
    std::array<std::vector<uint8_t>, kBspMaxLumps> gapAfter{};  // bytes up to the next lump / EOF
    std::vector<uint8_t> headerGap;  // bytes between the header and the first lump
    int headerLumps = kBspLumpCount;
    // RBSP: the grid lumps as read, written back while the grid is unchanged
    // (another tool's sharing of points may differ from this one's).
    std::vector<uint8_t> ravenGridLump, ravenGridArray;
    std::vector<RavenGridPoint> ravenGridRead;
    size_t ravenBadGridIndices = 0;  // cells whose index passes the points
    bool valid = false;
};

struct Bsp {
    BspFormat format = BspFormat::Ibsp;
    int32_t version = kBspVersion;
    std::string entities;  // raw lump bytes (text, usually NUL-terminated)
    std::vector<BspShader> shaders;
    std::vector<BspPlane> planes;
    std::vector<BspNode> nodes;
    std::vector<BspLeaf> leafs;
    std::vector<int32_t> leafSurfaces;
    std::vector<int32_t> leafBrushes;
    std::vector<BspModel> models;
    std::vector<BspBrush> brushes;
    std::vector<BspBrushSide> brushSides;
    std::vector<BspDrawVert> drawVerts;
    std::vector<int32_t> drawIndexes;
    std::vector<BspFog> fogs;
    std::vector<BspSurface> surfaces;
    std::vector<uint8_t> lightmaps;   // 128*128*3 bytes per page
    std::vector<uint8_t> lightGrid;   // 8 bytes per point (in RBSP slot 0 of raven.grid)
    std::vector<uint8_t> visibility;  // numClusters, bytesPerCluster, rows
    std::vector<uint8_t> advertisements;  // IBSP lump 17 (Quake Live), kept as read
    RavenData raven;                      // RBSP and FBSP only
    // The lightmap page side the game uses (128; 512 for tenebrae and
    // qfusion): the BSP does not say, the -game does.
    int lightmapPageSize = kLightmapPageSize;
    BspLayout layout;

    size_t lightmapPageBytes() const { return size_t(lightmapPageSize) * size_t(lightmapPageSize) * 3; }
    size_t lightmapPageCount() const { return lightmaps.size() / lightmapPageBytes(); }
    // Entity text without trailing NULs.
    std::string entityText() const;
    void setEntityText(const std::string& text);
};

}  // namespace q3
