#include "bsp/bsp_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "bsp/bsp_raven.h"
#include "common/strings.h"

namespace q3 {

static_assert(std::endian::native == std::endian::little,
              "the BSP reader copies records directly and needs a little-endian host");

namespace {

constexpr size_t headerBytes(int lumps) { return 8 + size_t(lumps) * 8; }

// Lump order q3map2 writes, used when lump sizes changed and no layout applies.
constexpr int kDefaultOrder[kBspLumpCount] = {
    LumpShaders,      LumpPlanes,      LumpLeafs,     LumpNodes,      LumpBrushes,
    LumpBrushSides,   LumpLeafSurfaces, LumpLeafBrushes, LumpModels,  LumpDrawVerts,
    LumpSurfaces,     LumpVisibility,  LumpLightmaps, LumpLightGrid,  LumpEntities,
    LumpFogs,         LumpDrawIndexes,
};
// The Raven formats add the grid's index array after the grid.
constexpr int kRavenDefaultOrder[kBspMaxLumps] = {
    LumpShaders,      LumpPlanes,      LumpLeafs,     LumpNodes,      LumpBrushes,
    LumpBrushSides,   LumpLeafSurfaces, LumpLeafBrushes, LumpModels,  LumpDrawVerts,
    LumpSurfaces,     LumpVisibility,  LumpLightmaps, LumpLightGrid,  kLumpExtra,
    LumpEntities,     LumpFogs,        LumpDrawIndexes,
};

size_t recordSize(int lump, BspFormat format) {
    if (isRaven(format))
        if (size_t r = ravenRecordSize(lump)) return r;
    switch (lump) {
    case LumpEntities: return 1;
    case LumpShaders: return sizeof(BspShader);
    case LumpPlanes: return sizeof(BspPlane);
    case LumpNodes: return sizeof(BspNode);
    case LumpLeafs: return sizeof(BspLeaf);
    case LumpLeafSurfaces: return 4;
    case LumpLeafBrushes: return 4;
    case LumpModels: return sizeof(BspModel);
    case LumpBrushes: return sizeof(BspBrush);
    case LumpBrushSides: return sizeof(BspBrushSide);
    case LumpDrawVerts: return sizeof(BspDrawVert);
    case LumpDrawIndexes: return 4;
    case LumpFogs: return sizeof(BspFog);
    case LumpSurfaces: return sizeof(BspSurface);
    case LumpLightmaps: return kLightmapPageBytes;
    case LumpLightGrid: return sizeof(BspGridPoint);
    case LumpVisibility: return 1;
    default: return 1;  // IBSP lump 17 (advertisements) is kept as bytes
    }
}

int32_t readInt(const std::vector<uint8_t>& b, size_t at) {
    int32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

template <typename T>
void copyLump(const std::vector<uint8_t>& bytes, int32_t off, int32_t len, std::vector<T>& out) {
    out.resize(size_t(len) / sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), bytes.data() + off, out.size() * sizeof(T));
}

template <typename T>
std::vector<uint8_t> lumpBytes(const std::vector<T>& v) {
    std::vector<uint8_t> out(v.size() * sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), v.data(), out.size());
    return out;
}

// The Raven records of `bsp`, their extra slots completed for records a
// stage added, and the grid's cells with slot 0 from lightGrid (which every
// stage writes as for IBSP).
RavenData completedRaven(const Bsp& bsp) {
    RavenData r = bsp.raven;
    r.surfaces.resize(bsp.surfaces.size(), staticRavenSurface());
    r.verts.resize(bsp.drawVerts.size(), RavenVertex{});
    r.brushSideSurfaces.resize(bsp.brushSides.size(), -1);
    const size_t cells = bsp.lightGrid.size() / sizeof(BspGridPoint);
    r.grid.resize(cells, staticRavenGridPoint(BspGridPoint{}));
    for (size_t i = 0; i < cells; ++i) {
        BspGridPoint g;
        std::memcpy(&g, bsp.lightGrid.data() + i * sizeof(g), sizeof(g));
        std::memcpy(r.grid[i].ambient[0], g.ambient, 3);
        std::memcpy(r.grid[i].directed[0], g.directed, 3);
        std::memcpy(r.grid[i].latLong, g.latLong, 2);
    }
    return r;
}

bool sameGrid(const std::vector<RavenGridPoint>& a, const std::vector<RavenGridPoint>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

// Every lump's bytes as the file format stores them.
std::array<std::vector<uint8_t>, kBspMaxLumps> lumpData(const Bsp& bsp) {
    std::array<std::vector<uint8_t>, kBspMaxLumps> d;
    d[LumpEntities].assign(bsp.entities.begin(), bsp.entities.end());
    d[LumpShaders] = lumpBytes(bsp.shaders);
    d[LumpPlanes] = lumpBytes(bsp.planes);
    d[LumpNodes] = lumpBytes(bsp.nodes);
    d[LumpLeafs] = lumpBytes(bsp.leafs);
    d[LumpLeafSurfaces] = lumpBytes(bsp.leafSurfaces);
    d[LumpLeafBrushes] = lumpBytes(bsp.leafBrushes);
    d[LumpModels] = lumpBytes(bsp.models);
    d[LumpBrushes] = lumpBytes(bsp.brushes);
    d[LumpDrawIndexes] = lumpBytes(bsp.drawIndexes);
    d[LumpFogs] = lumpBytes(bsp.fogs);
    d[LumpLightmaps] = bsp.lightmaps;
    d[LumpVisibility] = bsp.visibility;
    if (!isRaven(bsp.format)) {
        d[LumpBrushSides] = lumpBytes(bsp.brushSides);
        d[LumpDrawVerts] = lumpBytes(bsp.drawVerts);
        d[LumpSurfaces] = lumpBytes(bsp.surfaces);
        d[LumpLightGrid] = bsp.lightGrid;
        d[kLumpExtra] = bsp.advertisements;
        return d;
    }
    Bsp full;
    full.surfaces = bsp.surfaces, full.drawVerts = bsp.drawVerts, full.brushSides = bsp.brushSides;
    full.raven = completedRaven(bsp);
    d[LumpBrushSides] = ravenBrushSideBytes(full);
    d[LumpDrawVerts] = ravenDrawVertBytes(full);
    d[LumpSurfaces] = ravenSurfaceBytes(full);
    if (bsp.layout.valid && sameGrid(full.raven.grid, bsp.layout.ravenGridRead)) {
        d[LumpLightGrid] = bsp.layout.ravenGridLump;
        d[kLumpExtra] = bsp.layout.ravenGridArray;
    } else {
        shareRavenGrid(full.raven.grid, d[LumpLightGrid], d[kLumpExtra]);
    }
    return d;
}

void putInt(std::vector<uint8_t>& out, size_t at, int32_t v) { std::memcpy(out.data() + at, &v, 4); }

void append(std::vector<uint8_t>& out, const std::vector<uint8_t>& bytes) {
    if (bytes.empty()) return;
    size_t at = out.size();
    out.resize(at + bytes.size());
    std::memcpy(out.data() + at, bytes.data(), bytes.size());
}

}  // namespace

const char* lumpName(int lump, BspFormat format) {
    static const char* names[kBspMaxLumps] = {
        "entities", "shaders",    "planes",    "nodes",     "leafs",    "leafsurfaces",
        "leafbrushes", "models",  "brushes",   "brushsides", "drawverts", "drawindexes",
        "fogs",     "surfaces",   "lightmaps", "lightgrid", "visibility", "advertisements"};
    if (lump == kLumpExtra && isRaven(format)) return "lightarray";
    return lump >= 0 && lump < kBspMaxLumps ? names[lump] : "unknown";
}

const char* bspFormatName(BspFormat f) {
    switch (f) {
    case BspFormat::Ibsp: return "IBSP";
    case BspFormat::Rbsp: return "RBSP";
    case BspFormat::Fbsp: return "FBSP";
    }
    return "?";
}

std::string BspShader::nameString() const {
    return std::string(name, strnlen(name, sizeof(name)));
}

std::string Bsp::entityText() const {
    std::string s = entities;
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
}

void Bsp::setEntityText(const std::string& text) {
    entities = text;
    entities.push_back('\0');
}

namespace {

// The format from the ident and version, or a message.
BspFormat identify(const std::vector<uint8_t>& bytes, const std::string& name, int32_t& version) {
    if (bytes.size() < 8)
        throw BspError(format("%s: file is %zu bytes, too short for a BSP header", name.c_str(), bytes.size()));
    BspFormat f;
    if (std::memcmp(bytes.data(), "IBSP", 4) == 0) f = BspFormat::Ibsp;
    else if (std::memcmp(bytes.data(), "RBSP", 4) == 0) f = BspFormat::Rbsp;
    else if (std::memcmp(bytes.data(), "FBSP", 4) == 0) f = BspFormat::Fbsp;
    else {
        std::string magic;
        for (int i = 0; i < 4; ++i) {
            char c = char(bytes[size_t(i)]);
            magic += (c >= 32 && c < 127) ? c : '?';
        }
        throw BspError(format("%s: not a BSP this q3map2 reads (magic \"%s\"; IBSP, RBSP or FBSP)", name.c_str(),
                              magic.c_str()));
    }
    version = readInt(bytes, 4);
    const bool known = f == BspFormat::Ibsp ? (version == 46 || version == 47) : version == 1;
    if (!known)
        throw BspError(format("%s: %s version %d is not supported (%s)", name.c_str(), bspFormatName(f), version,
                              f == BspFormat::Ibsp ? "IBSP is 46 (Quake 3) or 47 (Quake Live, Wolfenstein, "
                                                     "Enemy Territory)"
                                                   : "RBSP and FBSP are version 1"));
    return f;
}

// 18 header entries when the file has room for them before its first lump
// and the 18th is a sane range (q3map2 writes 18; Quake 3's compiler 17).
int headerLumpCount(const std::vector<uint8_t>& bytes, BspFormat f) {
    if (isRaven(f)) return kBspMaxLumps;
    if (bytes.size() < headerBytes(kBspMaxLumps)) return kBspLumpCount;
    for (int i = 0; i < kBspLumpCount; ++i) {
        const int32_t off = readInt(bytes, 8 + size_t(i) * 8), len = readInt(bytes, 12 + size_t(i) * 8);
        if (len > 0 && off >= 0 && size_t(off) < headerBytes(kBspMaxLumps)) return kBspLumpCount;
    }
    const int32_t off = readInt(bytes, 8 + size_t(kLumpExtra) * 8), len = readInt(bytes, 12 + size_t(kLumpExtra) * 8);
    const bool sane = off >= 0 && len >= 0 &&
                      (len == 0 || (size_t(off) >= headerBytes(kBspMaxLumps) && int64_t(off) + len <= int64_t(bytes.size())));
    return sane ? kBspMaxLumps : kBspLumpCount;
}

// The lump directory: bounds, record sizes, overlaps; the gaps kept.
void readDirectory(const std::vector<uint8_t>& bytes, const std::string& name, BspFormat f, BspLayout& L) {
    const size_t header = headerBytes(L.headerLumps);
    if (bytes.size() < header)
        throw BspError(format("%s: file is %zu bytes, truncated inside the %zu-byte lump directory", name.c_str(),
                              bytes.size(), header));
    const int64_t fileSize = int64_t(bytes.size());
    for (int i = 0; i < L.headerLumps; ++i) {
        int32_t off = readInt(bytes, 8 + size_t(i) * 8);
        int32_t len = readInt(bytes, 12 + size_t(i) * 8);
        if (len < 0 || off < 0)
            throw BspError(format("%s: lump %s: negative offset %d or length %d", name.c_str(), lumpName(i, f), off, len));
        if (len > 0 && int64_t(off) + int64_t(len) > fileSize)
            throw BspError(format("%s: lump %s: bytes %d..%lld lie outside the %lld-byte file (truncated?)",
                                  name.c_str(), lumpName(i, f), off, (long long)off + len, (long long)fileSize));
        if (len > 0 && size_t(off) < header)
            throw BspError(format("%s: lump %s: offset %d overlaps the %zu-byte header", name.c_str(),
                                  lumpName(i, f), off, header));
        size_t rs = recordSize(i, f);
        if (size_t(len) % rs != 0)
            throw BspError(format("%s: lump %s: length %d is not a multiple of the %zu-byte record", name.c_str(),
                                  lumpName(i, f), len, rs));
        L.offset[size_t(i)] = off;
        L.length[size_t(i)] = len;
        if (len > 0) L.order.push_back(i);
    }
    std::sort(L.order.begin(), L.order.end(), [&](int a, int b) {
        return L.offset[size_t(a)] != L.offset[size_t(b)] ? L.offset[size_t(a)] < L.offset[size_t(b)] : a < b;
    });
    for (size_t k = 0; k + 1 < L.order.size(); ++k) {
        int a = L.order[k], b = L.order[k + 1];
        if (int64_t(L.offset[size_t(a)]) + L.length[size_t(a)] > L.offset[size_t(b)])
            throw BspError(format("%s: lumps %s and %s overlap (bytes %d..%d and %d..%d)", name.c_str(),
                                  lumpName(a, f), lumpName(b, f), L.offset[size_t(a)],
                                  L.offset[size_t(a)] + L.length[size_t(a)], L.offset[size_t(b)],
                                  L.offset[size_t(b)] + L.length[size_t(b)]));
    }
    size_t firstStart = L.order.empty() ? bytes.size() : size_t(L.offset[size_t(L.order.front())]);
    L.headerGap.assign(bytes.begin() + long(header), bytes.begin() + long(firstStart));
    for (size_t k = 0; k < L.order.size(); ++k) {
        int a = L.order[k];
        size_t end = size_t(L.offset[size_t(a)]) + size_t(L.length[size_t(a)]);
        size_t next = k + 1 < L.order.size() ? size_t(L.offset[size_t(L.order[k + 1])]) : bytes.size();
        L.gapAfter[size_t(a)].assign(bytes.begin() + long(end), bytes.begin() + long(next));
    }
    L.valid = true;
}

// The lumps whose records differ between the formats.
void readFormatLumps(const std::vector<uint8_t>& bytes, Bsp& bsp) {
    BspLayout& L = bsp.layout;
    auto off = [&](int i) { return L.offset[size_t(i)]; };
    auto len = [&](int i) { return L.length[size_t(i)]; };
    auto raw = [&](int i) {
        return std::vector<uint8_t>(bytes.begin() + off(i), bytes.begin() + off(i) + len(i));
    };
    if (!isRaven(bsp.format)) {
        copyLump(bytes, off(LumpBrushSides), len(LumpBrushSides), bsp.brushSides);
        copyLump(bytes, off(LumpDrawVerts), len(LumpDrawVerts), bsp.drawVerts);
        copyLump(bytes, off(LumpSurfaces), len(LumpSurfaces), bsp.surfaces);
        copyLump(bytes, off(LumpLightGrid), len(LumpLightGrid), bsp.lightGrid);
        if (L.headerLumps > kLumpExtra) bsp.advertisements = raw(kLumpExtra);
        return;
    }
    readRavenBrushSides(bytes.data() + off(LumpBrushSides), size_t(len(LumpBrushSides)) / kRavenBrushSideBytes, bsp);
    readRavenDrawVerts(bytes.data() + off(LumpDrawVerts), size_t(len(LumpDrawVerts)) / kRavenDrawVertBytes, bsp);
    readRavenSurfaces(bytes.data() + off(LumpSurfaces), size_t(len(LumpSurfaces)) / kRavenSurfaceBytes, bsp);
    L.ravenGridLump = raw(LumpLightGrid);
    L.ravenGridArray = raw(kLumpExtra);
    readRavenGrid(L.ravenGridLump, L.ravenGridArray, bsp, L.ravenBadGridIndices);
    L.ravenGridRead = bsp.raven.grid;
}

}  // namespace

Bsp parseBsp(const std::vector<uint8_t>& bytes, const std::string& name, bool validate) {
    Bsp bsp;
    bsp.format = identify(bytes, name, bsp.version);
    BspLayout& L = bsp.layout;
    L.headerLumps = headerLumpCount(bytes, bsp.format);
    readDirectory(bytes, name, bsp.format, L);

    auto off = [&](int i) { return L.offset[size_t(i)]; };
    auto len = [&](int i) { return L.length[size_t(i)]; };
    bsp.entities.assign(reinterpret_cast<const char*>(bytes.data()) + off(LumpEntities), size_t(len(LumpEntities)));
    copyLump(bytes, off(LumpShaders), len(LumpShaders), bsp.shaders);
    copyLump(bytes, off(LumpPlanes), len(LumpPlanes), bsp.planes);
    copyLump(bytes, off(LumpNodes), len(LumpNodes), bsp.nodes);
    copyLump(bytes, off(LumpLeafs), len(LumpLeafs), bsp.leafs);
    copyLump(bytes, off(LumpLeafSurfaces), len(LumpLeafSurfaces), bsp.leafSurfaces);
    copyLump(bytes, off(LumpLeafBrushes), len(LumpLeafBrushes), bsp.leafBrushes);
    copyLump(bytes, off(LumpModels), len(LumpModels), bsp.models);
    copyLump(bytes, off(LumpBrushes), len(LumpBrushes), bsp.brushes);
    copyLump(bytes, off(LumpDrawIndexes), len(LumpDrawIndexes), bsp.drawIndexes);
    copyLump(bytes, off(LumpFogs), len(LumpFogs), bsp.fogs);
    copyLump(bytes, off(LumpLightmaps), len(LumpLightmaps), bsp.lightmaps);
    copyLump(bytes, off(LumpVisibility), len(LumpVisibility), bsp.visibility);
    readFormatLumps(bytes, bsp);

    if (!validate) return bsp;
    BspCheck check = checkBsp(bsp, name, 8);
    if (check.errorCount > 0) {
        std::string msg = check.errors.front();
        if (check.errorCount > 1)
            msg += format(" (and %zu more problem%s)", check.errorCount - 1, check.errorCount > 2 ? "s" : "");
        throw BspError(msg);
    }
    return bsp;
}

Bsp readBspFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw BspError(format("%s: is a folder, not a BSP file", path.string().c_str()));
    if (!std::filesystem::exists(path, ec)) throw BspError(format("%s: no such BSP file", path.string().c_str()));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw BspError(format("%s: cannot open for reading", path.string().c_str()));
    in.seekg(0, std::ios::end);
    std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size < 0) throw BspError(format("%s: read error", path.string().c_str()));
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    if (size > 0) in.read(reinterpret_cast<char*>(bytes.data()), size);
    if (in.bad() || in.gcount() != size) throw BspError(format("%s: read error", path.string().c_str()));
    return parseBsp(bytes, path.string());
}

std::vector<uint8_t> serializeBsp(const Bsp& bsp) {
    const std::array<std::vector<uint8_t>, kBspMaxLumps> data = lumpData(bsp);
    const BspLayout& L = bsp.layout;
    // A file keeps its header's entry count; a new Raven file has 18, a new
    // IBSP 17 (the 18th, when the BSP carries advertisements).
    const int lumps = L.valid ? std::max(L.headerLumps, isRaven(bsp.format) ? kBspMaxLumps : kBspLumpCount)
                              : (isRaven(bsp.format) || !bsp.advertisements.empty() ? kBspMaxLumps : kBspLumpCount);
    const size_t header = headerBytes(lumps);
    bool unchanged = L.valid && L.headerLumps == lumps;
    for (int i = 0; unchanged && i < lumps; ++i) unchanged = int64_t(data[size_t(i)].size()) == L.length[size_t(i)];

    size_t total = header + L.headerGap.size();
    for (int i = 0; i < lumps; ++i) total += data[size_t(i)].size() + L.gapAfter[size_t(i)].size() + 3;
    std::vector<uint8_t> out(header, 0);
    out.reserve(total);
    std::memcpy(out.data(), bspFormatName(bsp.format), 4);
    putInt(out, 4, bsp.version);
    std::array<int32_t, kBspMaxLumps> offsets{};

    if (unchanged) {
        // Rebuild the original image: same offsets, same gaps, same trailing bytes.
        append(out, L.headerGap);
        for (int i : L.order) {
            offsets[size_t(i)] = int32_t(out.size());
            append(out, data[size_t(i)]);
            append(out, L.gapAfter[size_t(i)]);
        }
        for (int i = 0; i < lumps; ++i)
            if (L.length[size_t(i)] == 0) offsets[size_t(i)] = L.offset[size_t(i)];
    } else {
        const int* defaults = isRaven(bsp.format) ? kRavenDefaultOrder : kDefaultOrder;
        const int defaultCount = isRaven(bsp.format) ? kBspMaxLumps : kBspLumpCount;
        std::vector<int> order;
        if (L.valid) order = L.order;
        for (int k = 0; k < defaultCount; ++k)
            if (std::find(order.begin(), order.end(), defaults[k]) == order.end()) order.push_back(defaults[k]);
        if (lumps > kBspLumpCount && std::find(order.begin(), order.end(), kLumpExtra) == order.end())
            order.push_back(kLumpExtra);
        if (L.valid) append(out, L.headerGap);
        for (int i : order) {
            offsets[size_t(i)] = int32_t(out.size());
            append(out, data[size_t(i)]);
            while (out.size() % 4) out.push_back(0);
        }
        // An empty 18th entry keeps the offset it had (nothing reads it).
        if (L.valid && L.headerLumps > kLumpExtra && data[kLumpExtra].empty() && L.length[kLumpExtra] == 0)
            offsets[kLumpExtra] = L.offset[kLumpExtra];
    }
    for (int i = 0; i < lumps; ++i) {
        putInt(out, 8 + size_t(i) * 8, offsets[size_t(i)]);
        putInt(out, 12 + size_t(i) * 8, int32_t(data[size_t(i)].size()));
    }
    return out;
}

}  // namespace q3
