// Every BSP shipped in the OpenArena Debian packages reads, validates and
// writes back byte for byte.
#include <gtest/gtest.h>

#include "bsp/bsp_file.h"
#include "bsp/bsp_info.h"
#include <cstring>
#include "support/test_support.h"

using namespace q3;
using q3test::makeSyntheticBsp;

TEST(BspCorpus, EveryOpenArenaMapRoundTripsByteExact) {
    SKIP_WITHOUT_CORPUS();
    auto entries = q3test::corpusBspEntries();
    // openarena-081-maps, -085-data and -088-data ship 100 map files.
    ASSERT_GE(entries.size(), 95u);
    size_t bytesTotal = 0, surfaces = 0, pages = 0;
    for (const auto& e : entries) {
        std::vector<uint8_t> bytes = q3test::readPk3Entry(e.pk3, e.entry);
        std::string name = e.pk3.filename().string() + ":" + e.entry;
        Bsp bsp;
        ASSERT_NO_THROW(bsp = parseBsp(bytes, name)) << name;
        EXPECT_TRUE(validateBsp(bsp, name).empty()) << name;
        std::vector<uint8_t> out = serializeBsp(bsp);
        ASSERT_EQ(out.size(), bytes.size()) << name;
        EXPECT_TRUE(out == bytes) << name << " differs after the round trip";
        bytesTotal += bytes.size();
        surfaces += bsp.surfaces.size();
        pages += bsp.lightmapPageCount();
    }
    std::printf("round-tripped %zu BSPs, %.1f MB, %zu surfaces, %zu lightmap pages\n", entries.size(),
                double(bytesTotal) / 1e6, surfaces, pages);
}

TEST(BspCorpus, RelaidOutputStillReadsTheSame) {
    // Forcing the relayout path (as after relighting) must keep every record.
    SKIP_WITHOUT_CORPUS();
    auto entries = q3test::corpusBspEntries();
    for (size_t i = 0; i < entries.size(); i += 7) {
        std::vector<uint8_t> bytes = q3test::readPk3Entry(entries[i].pk3, entries[i].entry);
        Bsp bsp = parseBsp(bytes, entries[i].entry);
        bsp.layout.valid = false;
        Bsp again = parseBsp(serializeBsp(bsp), entries[i].entry + " (relaid)");
        EXPECT_EQ(again.entities, bsp.entities);
        EXPECT_EQ(again.surfaces.size(), bsp.surfaces.size());
        EXPECT_EQ(again.lightmaps, bsp.lightmaps);
        EXPECT_EQ(again.visibility, bsp.visibility);
        EXPECT_EQ(std::memcmp(again.drawVerts.data(), bsp.drawVerts.data(), bsp.drawVerts.size() * sizeof(BspDrawVert)), 0);
    }
}
