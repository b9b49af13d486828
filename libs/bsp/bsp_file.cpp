#include "bsp/bsp_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "common/strings.h"

namespace q3 {

static_assert(std::endian::native == std::endian::little,
              "the BSP reader copies records directly and needs a little-endian host");

namespace {

constexpr size_t kHeaderSize = 8 + kBspLumpCount * 8;

// Lump order q3map2 writes, used when lump sizes changed and no layout applies.
constexpr int kDefaultOrder[kBspLumpCount] = {
    LumpShaders,      LumpPlanes,      LumpLeafs,     LumpNodes,      LumpBrushes,
    LumpBrushSides,   LumpLeafSurfaces, LumpLeafBrushes, LumpModels,  LumpDrawVerts,
    LumpSurfaces,     LumpVisibility,  LumpLightmaps, LumpLightGrid,  LumpEntities,
    LumpFogs,         LumpDrawIndexes,
};

size_t recordSize(int lump) {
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
    default: return 1;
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

std::vector<uint8_t> lumpData(const Bsp& bsp, int lump) {
    switch (lump) {
    case LumpEntities: return std::vector<uint8_t>(bsp.entities.begin(), bsp.entities.end());
    case LumpShaders: return lumpBytes(bsp.shaders);
    case LumpPlanes: return lumpBytes(bsp.planes);
    case LumpNodes: return lumpBytes(bsp.nodes);
    case LumpLeafs: return lumpBytes(bsp.leafs);
    case LumpLeafSurfaces: return lumpBytes(bsp.leafSurfaces);
    case LumpLeafBrushes: return lumpBytes(bsp.leafBrushes);
    case LumpModels: return lumpBytes(bsp.models);
    case LumpBrushes: return lumpBytes(bsp.brushes);
    case LumpBrushSides: return lumpBytes(bsp.brushSides);
    case LumpDrawVerts: return lumpBytes(bsp.drawVerts);
    case LumpDrawIndexes: return lumpBytes(bsp.drawIndexes);
    case LumpFogs: return lumpBytes(bsp.fogs);
    case LumpSurfaces: return lumpBytes(bsp.surfaces);
    case LumpLightmaps: return bsp.lightmaps;
    case LumpLightGrid: return bsp.lightGrid;
    case LumpVisibility: return bsp.visibility;
    default: return {};
    }
}

void putInt(std::vector<uint8_t>& out, size_t at, int32_t v) { std::memcpy(out.data() + at, &v, 4); }

void append(std::vector<uint8_t>& out, const std::vector<uint8_t>& bytes) {
    if (bytes.empty()) return;
    size_t at = out.size();
    out.resize(at + bytes.size());
    std::memcpy(out.data() + at, bytes.data(), bytes.size());
}

}  // namespace

const char* lumpName(int lump) {
    static const char* names[kBspLumpCount] = {
        "entities", "shaders",    "planes",    "nodes",     "leafs",    "leafsurfaces",
        "leafbrushes", "models",  "brushes",   "brushsides", "drawverts", "drawindexes",
        "fogs",     "surfaces",   "lightmaps", "lightgrid", "visibility"};
    return lump >= 0 && lump < kBspLumpCount ? names[lump] : "unknown";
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

Bsp parseBsp(const std::vector<uint8_t>& bytes, const std::string& name, bool validate) {
    if (bytes.size() < 8)
        throw BspError(format("%s: file is %zu bytes, too short for a BSP header", name.c_str(),
                              bytes.size()));
    if (std::memcmp(bytes.data(), "IBSP", 4) != 0) {
        std::string magic;
        for (int i = 0; i < 4; ++i) {
            char c = char(bytes[size_t(i)]);
            magic += (c >= 32 && c < 127) ? c : '?';
        }
        throw BspError(format("%s: not an IBSP file (magic \"%s\")", name.c_str(), magic.c_str()));
    }
    Bsp bsp;
    bsp.version = readInt(bytes, 4);
    if (bsp.version != kBspVersion)
        throw BspError(format("%s: IBSP version %d is not supported (only version %d, Quake 3 "
                              "and its family)",
                              name.c_str(), bsp.version, kBspVersion));
    if (bytes.size() < kHeaderSize)
        throw BspError(format("%s: file is %zu bytes, truncated inside the %zu-byte lump directory",
                              name.c_str(), bytes.size(), kHeaderSize));

    BspLayout& L = bsp.layout;
    const int64_t fileSize = int64_t(bytes.size());
    for (int i = 0; i < kBspLumpCount; ++i) {
        int32_t off = readInt(bytes, 8 + size_t(i) * 8);
        int32_t len = readInt(bytes, 12 + size_t(i) * 8);
        if (len < 0 || off < 0)
            throw BspError(format("%s: lump %s: negative offset %d or length %d", name.c_str(),
                                  lumpName(i), off, len));
        if (len > 0 && int64_t(off) + int64_t(len) > fileSize)
            throw BspError(format("%s: lump %s: bytes %d..%lld lie outside the %lld-byte file "
                                  "(truncated?)",
                                  name.c_str(), lumpName(i), off, (long long)off + len,
                                  (long long)fileSize));
        if (len > 0 && size_t(off) < kHeaderSize)
            throw BspError(format("%s: lump %s: offset %d overlaps the %zu-byte header",
                                  name.c_str(), lumpName(i), off, kHeaderSize));
        size_t rs = recordSize(i);
        if (size_t(len) % rs != 0)
            throw BspError(format("%s: lump %s: length %d is not a multiple of the %zu-byte record",
                                  name.c_str(), lumpName(i), len, rs));
        L.offset[size_t(i)] = off;
        L.length[size_t(i)] = len;
        if (len > 0) L.order.push_back(i);
    }
    std::sort(L.order.begin(), L.order.end(), [&](int a, int b) {
        return L.offset[size_t(a)] != L.offset[size_t(b)] ? L.offset[size_t(a)] < L.offset[size_t(b)]
                                                          : a < b;
    });
    for (size_t k = 0; k + 1 < L.order.size(); ++k) {
        int a = L.order[k], b = L.order[k + 1];
        if (int64_t(L.offset[size_t(a)]) + L.length[size_t(a)] > L.offset[size_t(b)])
            throw BspError(format("%s: lumps %s and %s overlap (bytes %d..%d and %d..%d)",
                                  name.c_str(), lumpName(a), lumpName(b), L.offset[size_t(a)],
                                  L.offset[size_t(a)] + L.length[size_t(a)], L.offset[size_t(b)],
                                  L.offset[size_t(b)] + L.length[size_t(b)]));
    }
    size_t firstStart = L.order.empty() ? bytes.size() : size_t(L.offset[size_t(L.order.front())]);
    L.headerGap.assign(bytes.begin() + long(kHeaderSize), bytes.begin() + long(firstStart));
    for (size_t k = 0; k < L.order.size(); ++k) {
        int a = L.order[k];
        size_t end = size_t(L.offset[size_t(a)]) + size_t(L.length[size_t(a)]);
        size_t next = k + 1 < L.order.size() ? size_t(L.offset[size_t(L.order[k + 1])]) : bytes.size();
        L.gapAfter[size_t(a)].assign(bytes.begin() + long(end), bytes.begin() + long(next));
    }
    L.valid = true;

    auto off = [&](int i) { return L.offset[size_t(i)]; };
    auto len = [&](int i) { return L.length[size_t(i)]; };
    bsp.entities.assign(reinterpret_cast<const char*>(bytes.data()) + off(LumpEntities),
                        size_t(len(LumpEntities)));
    copyLump(bytes, off(LumpShaders), len(LumpShaders), bsp.shaders);
    copyLump(bytes, off(LumpPlanes), len(LumpPlanes), bsp.planes);
    copyLump(bytes, off(LumpNodes), len(LumpNodes), bsp.nodes);
    copyLump(bytes, off(LumpLeafs), len(LumpLeafs), bsp.leafs);
    copyLump(bytes, off(LumpLeafSurfaces), len(LumpLeafSurfaces), bsp.leafSurfaces);
    copyLump(bytes, off(LumpLeafBrushes), len(LumpLeafBrushes), bsp.leafBrushes);
    copyLump(bytes, off(LumpModels), len(LumpModels), bsp.models);
    copyLump(bytes, off(LumpBrushes), len(LumpBrushes), bsp.brushes);
    copyLump(bytes, off(LumpBrushSides), len(LumpBrushSides), bsp.brushSides);
    copyLump(bytes, off(LumpDrawVerts), len(LumpDrawVerts), bsp.drawVerts);
    copyLump(bytes, off(LumpDrawIndexes), len(LumpDrawIndexes), bsp.drawIndexes);
    copyLump(bytes, off(LumpFogs), len(LumpFogs), bsp.fogs);
    copyLump(bytes, off(LumpSurfaces), len(LumpSurfaces), bsp.surfaces);
    copyLump(bytes, off(LumpLightmaps), len(LumpLightmaps), bsp.lightmaps);
    copyLump(bytes, off(LumpLightGrid), len(LumpLightGrid), bsp.lightGrid);
    copyLump(bytes, off(LumpVisibility), len(LumpVisibility), bsp.visibility);

    if (!validate) return bsp;
    BspCheck check = checkBsp(bsp, name, 8);
    if (check.errorCount > 0) {
        std::string msg = check.errors.front();
        if (check.errorCount > 1)
            msg += format(" (and %zu more problem%s)", check.errorCount - 1,
                          check.errorCount > 2 ? "s" : "");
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
    std::array<std::vector<uint8_t>, kBspLumpCount> data;
    for (int i = 0; i < kBspLumpCount; ++i) data[size_t(i)] = lumpData(bsp, i);

    const BspLayout& L = bsp.layout;
    bool unchanged = L.valid;
    for (int i = 0; unchanged && i < kBspLumpCount; ++i)
        unchanged = int64_t(data[size_t(i)].size()) == L.length[size_t(i)];

    size_t total = kHeaderSize + L.headerGap.size();
    for (int i = 0; i < kBspLumpCount; ++i) total += data[size_t(i)].size() + L.gapAfter[size_t(i)].size() + 3;
    std::vector<uint8_t> out(kHeaderSize, 0);
    out.reserve(total);
    std::memcpy(out.data(), "IBSP", 4);
    putInt(out, 4, bsp.version);
    std::array<int32_t, kBspLumpCount> offsets{};

    if (unchanged) {
        // Rebuild the original image: same offsets, same gaps, same trailing bytes.
        append(out, L.headerGap);
        for (int i : L.order) {
            offsets[size_t(i)] = int32_t(out.size());
            append(out, data[size_t(i)]);
            append(out, L.gapAfter[size_t(i)]);
        }
        for (int i = 0; i < kBspLumpCount; ++i)
            if (L.length[size_t(i)] == 0) offsets[size_t(i)] = L.offset[size_t(i)];
    } else {
        std::vector<int> order;
        if (L.valid) {
            order = L.order;
            for (int i : kDefaultOrder)
                if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
        } else {
            order.assign(std::begin(kDefaultOrder), std::end(kDefaultOrder));
        }
        if (L.valid) append(out, L.headerGap);
        for (int i : order) {
            offsets[size_t(i)] = int32_t(out.size());
            append(out, data[size_t(i)]);
            while (out.size() % 4) out.push_back(0);
        }
    }
    for (int i = 0; i < kBspLumpCount; ++i) {
        putInt(out, 8 + size_t(i) * 8, offsets[size_t(i)]);
        putInt(out, 12 + size_t(i) * 8, int32_t(data[size_t(i)].size()));
    }
    return out;
}

}  // namespace q3
