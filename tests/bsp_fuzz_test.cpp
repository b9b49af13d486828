// Randomised mutation of BSP images: whatever the bytes, the reader either
// returns a BSP that validates or throws BspError; it never crashes or hangs.
// The corpus variant mutates real OpenArena maps.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <random>

#include "bsp/bsp_file.h"
#include "bsp/bsp_info.h"
#include "support/test_support.h"

using namespace q3;
using q3test::makeSyntheticBsp;

namespace {

// Follows every index a consumer would, so an accepted BSP that is not
// really consistent shows up as a sanitizer or range failure here.
size_t walk(const Bsp& b) {
    size_t touched = 0;
    for (const BspSurface& s : b.surfaces) {
        for (int i = 0; i < s.numVerts; ++i) touched += size_t(b.drawVerts.at(size_t(s.firstVert + i)).color[0]);
        if (s.surfaceType == SurfacePlanar || s.surfaceType == SurfaceTriangles)
            for (int i = 0; i < s.numIndexes; ++i) {
                int32_t idx = b.drawIndexes.at(size_t(s.firstIndex + i));
                touched += size_t(b.drawVerts.at(size_t(s.firstVert + idx)).color[1]);
            }
        touched += size_t(b.shaders.at(size_t(s.shaderNum)).name[0]);
    }
    for (const BspNode& n : b.nodes) {
        touched += size_t(b.planes.at(size_t(n.planeNum)).dist != 0);
        for (int c : n.children) touched += c >= 0 ? size_t(b.nodes.at(size_t(c)).planeNum) : size_t(b.leafs.at(size_t(-c - 1)).area);
    }
    for (const BspLeaf& l : b.leafs)
        for (int i = 0; i < l.numLeafSurfaces; ++i)
            touched += size_t(b.surfaces.at(size_t(b.leafSurfaces.at(size_t(l.firstLeafSurface + i)))).surfaceType);
    touched += describeBsp(b, "fuzz").size();
    return touched;
}

struct FuzzStats {
    size_t accepted = 0, rejected = 0;
};

void mutateOnce(std::vector<uint8_t>& b, std::mt19937& rng) {
    std::uniform_int_distribution<int> kind(0, 5);
    auto pos = [&](size_t limit) { return std::uniform_int_distribution<size_t>(0, limit - 1)(rng); };
    switch (kind(rng)) {
    case 0:  // flip random bytes anywhere
        for (int i = 0; i < 8; ++i) b[pos(b.size())] ^= uint8_t(1u << (rng() % 8));
        break;
    case 1: {  // scribble on the lump directory
        uint32_t v = uint32_t(rng());
        if (b.size() >= 144) std::memcpy(&b[8 + pos(136) / 4 * 4], &v, 4);
        break;
    }
    case 2:  // truncate
        b.resize(pos(b.size()));
        break;
    case 3: {  // a random int32 inside a record area
        size_t at = pos(b.size() - 4) / 4 * 4;
        int32_t v = int32_t(rng() % 3 == 0 ? -1 - int32_t(rng() % 1000) : int32_t(rng() % 100000));
        std::memcpy(&b[at], &v, 4);
        break;
    }
    case 4: {  // NaN or huge float somewhere
        size_t at = pos(b.size() - 4) / 4 * 4;
        float v = rng() % 2 ? std::nanf("") : 3e30f;
        std::memcpy(&b[at], &v, 4);
        break;
    }
    default:  // grow with junk
        for (int i = 0; i < 64; ++i) b.push_back(uint8_t(rng()));
        break;
    }
}

FuzzStats fuzz(const std::vector<uint8_t>& original, uint32_t seed, int rounds) {
    FuzzStats st;
    std::mt19937 rng(seed);
    for (int r = 0; r < rounds; ++r) {
        std::vector<uint8_t> b = original;
        int n = 1 + int(rng() % 3);
        for (int k = 0; k < n && b.size() > 8; ++k) mutateOnce(b, rng);
        try {
            Bsp bsp = parseBsp(b, "fuzz.bsp");
            walk(bsp);
            EXPECT_EQ(serializeBsp(bsp), b) << "accepted input must round trip (seed " << seed << " round " << r << ")";
            ++st.accepted;
        } catch (const BspError& e) {
            EXPECT_NE(std::string(e.what()).find("fuzz.bsp"), std::string::npos) << e.what();
            ++st.rejected;
        }
    }
    return st;
}

}  // namespace

TEST(BspFuzz, SyntheticMutationsNeverCrash) {
    FuzzStats st = fuzz(serializeBsp(makeSyntheticBsp()), 12345, 20000);
    EXPECT_GT(st.rejected, 10000u);
    EXPECT_GT(st.accepted, 100u);  // some mutations only touch payload bytes
}

TEST(BspFuzzCorpus, RealMapMutationsNeverCrash) {
    SKIP_WITHOUT_CORPUS();
    auto entries = q3test::corpusBspEntries();
    ASSERT_GE(entries.size(), 90u);
    size_t total = 0;
    auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < entries.size(); i += 9) {
        std::vector<uint8_t> bytes = q3test::readPk3Entry(entries[i].pk3, entries[i].entry);
        FuzzStats st = fuzz(bytes, uint32_t(1000 + i), 150);
        total += st.accepted + st.rejected;
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("mutated %zu real-map images in %.1f s\n", total, s);
    EXPECT_GE(total, 1500u);
}
