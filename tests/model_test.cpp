// misc_model models from the game: an md3 from OpenArena's pk3 loads with
// its own vertex positions, triangles and shader paths (checked against the
// md3's bytes read here), and the BSP stage places it by origin, angle and
// modelscale as q3map2 does (ModelCorpus: needs the OpenArena packages). A
// missing or broken model is named and the compile goes on (Model: the
// sample maps' own files only).
#include <gtest/gtest.h>

#include <cmath>
#include <atomic>
#include <csignal>
#include <functional>
#include <cstring>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "bsp/bsp_file.h"
#include "common/log.h"
#include "common/strings.h"
#include "model/isolated_import.h"
#include "model/model_file.h"
#include "support/sample_maps.h"
#include "support/test_support.h"
#include "vfs/vfs.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

const char* kGargoyle = "models/mapobjects/czest2ctf/gargoyle.md3";

// The first frame of an md3, read straight from its bytes: per surface its
// shader, vertex positions (1/64 unit steps) and triangle count.
struct Md3Surface {
    std::string shader;
    std::vector<glm::vec3> xyz;
    size_t triangles = 0;
};

std::vector<Md3Surface> readMd3(const std::vector<uint8_t>& b) {
    auto i32 = [&](size_t at) {
        int32_t v;
        if (at + 4 > b.size()) throw std::runtime_error("md3 too short");
        std::memcpy(&v, &b[at], 4);
        return v;
    };
    std::vector<Md3Surface> out;
    size_t at = size_t(i32(100));
    for (int32_t s = 0; s < i32(84); ++s) {
        Md3Surface m;
        m.shader = std::string(reinterpret_cast<const char*>(&b[at + size_t(i32(at + 92))]));
        const int32_t verts = i32(at + 80), tris = i32(at + 84), ofsXyz = i32(at + 100);
        m.triangles = size_t(tris);
        for (int32_t v = 0; v < verts; ++v) {
            int16_t p[3];
            std::memcpy(p, &b.at(at + size_t(ofsXyz) + size_t(v) * 8), 6);
            m.xyz.emplace_back(float(p[0]) / 64, float(p[1]) / 64, float(p[2]) / 64);
        }
        out.push_back(std::move(m));
        at += size_t(i32(at + 104));
    }
    return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
    return s;
}

float nearest(const std::vector<glm::vec3>& set, const glm::vec3& p) {
    float best = 1e30f;
    for (const glm::vec3& q : set) best = std::min(best, glm::length(q - p));
    return best;
}

}  // namespace

TEST(ModelCorpus, AnMd3FromAPk3LoadsWithItsOwnPositionsTrianglesAndShaders) {
    SKIP_WITHOUT_CORPUS();
    CaptureLog log;
    Vfs vfs = Vfs::mount({{q3test::openArenaBasePath()}, {"baseoa"}, {}}, log);
    auto bytes = vfs.read(kGargoyle);
    ASSERT_TRUE(bytes.has_value());
    std::vector<Md3Surface> raw = readMd3(*bytes);
    ASSERT_EQ(raw.size(), 2u);
    Model m = loadModel(*bytes, kGargoyle);
    // Both surfaces name the same shader: one model surface, all the triangles.
    ASSERT_EQ(m.surfaces.size(), 1u);
    EXPECT_EQ(m.surfaces[0].material, "models/mapobjects/czest2ctf/gargoyle");
    EXPECT_EQ(m.surfaces[0].indexes.size() / 3, raw[0].triangles + raw[1].triangles);
    std::vector<glm::vec3> all;
    for (const Md3Surface& s : raw) all.insert(all.end(), s.xyz.begin(), s.xyz.end());
    for (const ModelVertex& v : m.surfaces[0].verts) EXPECT_LT(nearest(all, v.xyz), 1e-4f);
    // And every md3 vertex is there (nothing dropped or moved).
    std::vector<glm::vec3> loaded;
    for (const ModelVertex& v : m.surfaces[0].verts) loaded.push_back(v.xyz);
    for (const glm::vec3& p : all) EXPECT_LT(nearest(loaded, p), 1e-4f);
    // Normals are unit vectors; texture coordinates lie on the texture.
    for (const ModelVertex& v : m.surfaces[0].verts) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
        EXPECT_GE(v.st.x, -0.01f);
        EXPECT_LE(v.st.x, 1.01f);
    }
}

TEST(ModelCorpus, TheBspStagePlacesAnMd3ByOriginAngleAndScale) {
    SKIP_WITHOUT_CORPUS();
    q3test::TempDir t;
    fs::path maps = q3test::makeSampleGame(t.path());
    // trisoup_room with the gargoyle in place of its crates.
    std::ifstream in(q3test::sampleMapsDir() / "trisoup_room.map");
    std::stringstream text;
    text << in.rdbuf();
    std::string map = text.str();
    size_t first = map.find("\"classname\" \"misc_model\"");
    ASSERT_NE(first, std::string::npos);
    size_t open = map.rfind('{', first), close = map.find('}', first);
    map.replace(open, close - open + 1,
                "{\n\"classname\" \"misc_model\"\n\"origin\" \"100 50 20\"\n\"angle\" \"90\"\n\"modelscale\" \"2\"\n"
                "\"model\" \"" + std::string(kGargoyle) + "\"\n}");
    size_t second = map.find("\"classname\" \"misc_model\"", map.find(kGargoyle));
    ASSERT_NE(second, std::string::npos);
    open = map.rfind('{', second);
    close = map.find('}', second);
    map.erase(open, close - open + 1);
    q3test::writeFile(maps / "gargoyle.map", std::vector<uint8_t>(map.begin(), map.end()));
    auto r = q3test::runCommand({Q3MAP2_BINARY, "-fs_basepath", q3test::openArenaBasePath().string(), "-fs_game",
                                 "baseoa", "-bsp", (maps / "gargoyle.map").string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("gargoyle.md3 not found"), std::string::npos) << r.output;
    Bsp bsp = readBspFile(maps / "gargoyle.bsp");
    CaptureLog log;
    Vfs vfs = Vfs::mount({{q3test::openArenaBasePath()}, {"baseoa"}, {}}, log);
    std::vector<glm::vec3> expected;
    size_t triangles = 0;
    for (const Md3Surface& s : readMd3(*vfs.read(kGargoyle))) {
        triangles += s.triangles;
        for (const glm::vec3& v : s.xyz) expected.push_back(glm::vec3(-v.y, v.x, v.z) * 2.0f + glm::vec3(100, 50, 20));
    }
    size_t placed = 0, soupTriangles = 0;
    for (const BspSurface& s : bsp.surfaces) {
        if (bsp.shaders[size_t(s.shaderNum)].nameString() != "models/mapobjects/czest2ctf/gargoyle") continue;
        EXPECT_EQ(s.surfaceType, SurfaceTriangles);
        soupTriangles += size_t(s.numIndexes / 3);
        for (int k = 0; k < s.numVerts; ++k) {
            const Vec3f& p = bsp.drawVerts[size_t(s.firstVert + k)].xyz;
            EXPECT_LT(nearest(expected, glm::vec3(p.x, p.y, p.z)), 0.01f);
            ++placed;
        }
    }
    EXPECT_GT(placed, 100u);
    EXPECT_EQ(soupTriangles, triangles);  // every triangle, none lost to degenerate culling
}

TEST(Model, AMissingOrBrokenModelIsNamedAndTheCompileGoesOn) {
    q3test::TempDir t;
    fs::path maps = q3test::makeSampleGame(t.path());
    std::ifstream in(q3test::sampleMapsDir() / "trisoup_room.map");
    std::stringstream text;
    text << in.rdbuf();
    std::string map = text.str();
    map = replaceAll(map, "models/samples/crate.obj", "models/samples/broken.md3");
    q3test::writeFile(t / "baseq3" / "models" / "samples" / "broken.md3", std::vector<uint8_t>{'I', 'D', 'P', '3', 1, 2});
    q3test::writeFile(maps / "broken.map", std::vector<uint8_t>(map.begin(), map.end()));
    auto r = q3test::runCommand({Q3MAP2_BINARY, "-bsp", (maps / "broken.map").string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("models/samples/broken.md3"), std::string::npos) << r.output;
    EXPECT_NE(toLower(r.output).find("warning"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(maps / "broken.bsp"));
    map = replaceAll(map, "models/samples/broken.md3", "models/samples/missing.md3");
    q3test::writeFile(maps / "missing.map", std::vector<uint8_t>(map.begin(), map.end()));
    r = q3test::runCommand({Q3MAP2_BINARY, "-bsp", (maps / "missing.map").string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("models/samples/missing.md3 not found"), std::string::npos) << r.output;
}

// Damaged md3s never reach the importer: the file found crashing it (a
// surface's vertex offset made negative, tests/fuzz_regressions) and every
// 32-bit field of a real md3's header and first surface header set to
// values that break it are each refused with a message naming the file, or
// read when the change is harmless; none crashes.
TEST(Model, DamagedMd3sAreRefusedBeforeTheImporterReadsThem) {
    const std::vector<uint8_t> crash =
        q3test::readFile(std::filesystem::path(Q3L_SOURCE_DIR) / "tests" / "fuzz_regressions" / "crash_md3_1.md3");
    ASSERT_EQ(crash.size(), 1404u);
    try {
        loadModel(crash, "models/fuzz/m.md3");
        ADD_FAILURE() << "the damaged md3 was read";
    } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("models/fuzz/m.md3: not a sound md3: surface 0's vertices lie outside it"),
                  std::string::npos)
            << e.what();
    }
    if (q3test::openArenaBasePath().empty()) GTEST_SKIP() << "the mutations of menhir1.md3 need the OpenArena packages";
    const std::vector<uint8_t> good = q3test::readPk3Entry(q3test::openArenaBasePath() / "baseoa" / "pak6-patch085.pk3",
                                                          "models/mapobjects/cosmoflash/menhir1.md3");
    ASSERT_EQ(good.size(), 1404u);
    EXPECT_FALSE(loadModel(good, "menhir1.md3").surfaces.empty());
    int32_t ofsSurfaces = 0;
    std::memcpy(&ofsSurfaces, &good[100], 4);
    std::vector<size_t> fields;
    for (size_t at = 4; at < 108; at += 4) fields.push_back(at);
    for (size_t at = 68; at < 108; at += 4) fields.push_back(size_t(ofsSurfaces) + at);
    size_t refused = 0, read = 0;
    const int32_t values[] = {-1, 0, 1, 0x7fffffff, int32_t(good.size()), -int32_t(good.size()), 100000};
    for (size_t at : fields)
        for (int32_t v : values) {
            std::vector<uint8_t> bad = good;
            std::memcpy(&bad[at], &v, 4);
            try {
                loadModel(bad, "models/fuzz/m.md3");
                ++read;
            } catch (const ModelError& e) {
                EXPECT_NE(std::string(e.what()).find("models/fuzz/m.md3"), std::string::npos);
                ++refused;
            }
        }
    // A triangle naming a vertex the surface does not have.
    std::vector<uint8_t> bad = good;
    int32_t ofsTris = 0, big = 5000;
    std::memcpy(&ofsTris, &good[size_t(ofsSurfaces) + 88], 4);
    std::memcpy(&bad[size_t(ofsSurfaces + ofsTris)], &big, 4);
    EXPECT_THROW(loadModel(bad, "models/fuzz/m.md3"), ModelError);
    std::printf("menhir1.md3 with one field changed: %zu refused, %zu read, none crashed\n", refused, read);
    EXPECT_GT(refused, fields.size());
}

// What the importer trips over stays in the child process it reads in: a
// crash, an endless loop and a refusal each come back as a ModelError
// naming the file; a model comes back whole.
TEST(Model, ImportInAChildProcessTurnsCrashesAndHangsIntoRefusals) {
    auto refusal = [](const std::function<Model()>& f, IsolationLimits limits = {}) {
        try {
            importIsolated("models/fuzz/x.ase", f, limits);
        } catch (const ModelError& e) {
            return std::string(e.what());
        }
        return std::string("(read)");
    };
    EXPECT_NE(refusal([]() -> Model {
                  std::raise(SIGSEGV);
                  return {};
              }).find("models/fuzz/x.ase: the model importer crashed on it"),
              std::string::npos);
    IsolationLimits oneSecond;
    oneSecond.seconds = 1;
    EXPECT_NE(refusal(
                  []() -> Model {
                      std::atomic<uint64_t> spin{0};
                      for (;;) spin.fetch_add(1, std::memory_order_relaxed);
                  },
                  oneSecond)
                  .find("did not finish within 1 s"),
              std::string::npos);
    EXPECT_EQ(refusal([]() -> Model { throw ModelError("models/fuzz/x.ase: no triangles"); }),
              "models/fuzz/x.ase: no triangles");
    Model m;
    m.surfaces.resize(2);
    m.surfaces[1].material = "textures/a/b";
    m.surfaces[1].verts.resize(3);
    m.surfaces[1].verts[2].st = {0.25f, 0.5f};
    m.surfaces[1].indexes = {0, 1, 2};
    const Model back = importIsolated("m.ase", [&] { return m; });
    ASSERT_EQ(back.surfaces.size(), 2u);
    EXPECT_EQ(back.surfaces[1].material, "textures/a/b");
    EXPECT_EQ(back.surfaces[1].verts[2].st.y, 0.5f);
    EXPECT_EQ(back.surfaces[1].indexes, (std::vector<uint32_t>{0, 1, 2}));
}

// The ase files the fuzzer found crashing Assimp's importer are refused
// (or, with an importer that no longer trips over them, read); neither
// ends the process.
TEST(Model, AseFilesThatCrashedTheImporterDoNotCrashTheCompiler) {
    const std::filesystem::path dir = std::filesystem::path(Q3L_SOURCE_DIR) / "tests" / "fuzz_regressions" / "model";
    for (const char* name : {"ase_assimp_segv", "ase_assimp_segv_2"}) {
        std::vector<uint8_t> bad = q3test::readFile(dir / name);
        ASSERT_FALSE(bad.empty());
        bad.erase(bad.begin());  // the harness's format selector
        try {
            loadModel(bad, "models/fuzz/bridge.ase");
        } catch (const ModelError& e) {
            EXPECT_NE(std::string(e.what()).find("models/fuzz/bridge.ase: "), std::string::npos) << e.what();
        }
    }
}
