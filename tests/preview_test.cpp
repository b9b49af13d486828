// The preview renderer against values worked out by hand: the engine's
// overbright chain (lightmap byte << 1, clamped by hue, times the texture,
// doubled by the gamma ramp), the camera's projection (where a quad's edges
// fall in the picture), the HDR exposure and tone curve, thread-count
// determinism, and the stage's option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "image/tga_write.h"
#include "preview.h"
#include "preview_lighting.h"
#include "preview_materials.h"
#include "preview_render.h"
#include "preview_scene.h"
#include "rnm_basis.h"
#include "support/test_support.h"
#include "vfs/vfs.h"

using namespace q3;
namespace fs = std::filesystem;

namespace {

// One 100 x 100 quad facing -x at x = 100, centred on the x axis, with a
// uniform lightmap page of `byte` and vertex colours of `byte`.
Bsp quadBsp(uint8_t byte, bool lightmapped = true) {
    Bsp bsp;
    BspShader sh{};
    std::strcpy(sh.name, "textures/test/grey");
    bsp.shaders.push_back(sh);
    const float ys[4] = {-50, 50, 50, -50}, zs[4] = {-50, -50, 50, 50};
    for (int k = 0; k < 4; ++k) {
        BspDrawVert v{};
        v.xyz = {100, ys[k], zs[k]};
        v.st[0] = ys[k] / 64;
        v.st[1] = -zs[k] / 64;
        v.lightmap[0] = v.lightmap[1] = 0.5f;
        v.normal = {-1, 0, 0};
        v.color[0] = v.color[1] = v.color[2] = byte;
        v.color[3] = 255;
        bsp.drawVerts.push_back(v);
    }
    bsp.drawIndexes = {0, 1, 2, 0, 2, 3};
    BspSurface s{};
    s.surfaceType = SurfacePlanar;
    s.numVerts = 4;
    s.numIndexes = 6;
    s.lightmapNum = lightmapped ? 0 : kLightmapByVertex;
    bsp.surfaces.push_back(s);
    BspModel m{};
    m.mins = {100, -50, -50};
    m.maxs = {100, 50, 50};
    m.numSurfaces = 1;
    bsp.models.push_back(m);
    if (lightmapped) bsp.lightmaps.assign(128 * 128 * 3, byte);
    return bsp;
}

struct Rig {
    q3test::TempDir dir;
    CaptureLog log;
    Vfs vfs;
    std::unique_ptr<ImageCache> images;
    explicit Rig(uint8_t grey) {
        fs::create_directories(dir / "b" / "baseq3" / "textures" / "test");
        std::vector<uint8_t> rgb(16 * 16 * 3, grey);
        q3test::writeFile(dir / "b" / "baseq3" / "textures" / "test" / "grey.tga", encodeTga24(rgb, 16, 16));
        vfs = Vfs::mount({{dir / "b"}, {"baseq3"}, {}}, log);
        images = std::make_unique<ImageCache>(vfs);
    }
};

struct Render {
    PreviewFrame frame;
    int at(int x, int y, int c = 0) const { return frame.rgb[(size_t(y) * size_t(frame.width) + size_t(x)) * 3 + size_t(c)]; }
};

Render render(const Bsp& bsp, Rig& rig, PreviewCamera cam, PreviewSettings st = {}, const PreviewLighting* given = nullptr,
              unsigned threads = 2, bool white = false, const std::string& ssbump = "") {
    PreviewMaterials mats(*rig.images, 0, 1.0f / float(1 << st.overBrightBits));
    mats.setWhiteImages(white);
    if (given && given->rnm()) mats.enableBumps(rig.vfs);
    ShaderInfo si;
    si.name = bsp.shaders[0].nameString();
    si.ssbumpImage = ssbump;
    std::vector<const PreviewMaterial*> materials = {&mats.get(si, bsp.surfaces[0].lightmapNum >= 0)};
    PreviewLighting lighting = given ? *given : ldrLighting(bsp, st.mapOverBrightBits - st.overBrightBits);
    PreviewScene scene = buildPreviewScene(bsp, {true}, lighting.vertexLight, TraceBackendKind::Native);
    ThreadPool pool(threads);
    return {renderPreview(bsp, scene, materials, lighting, cam, st, pool)};
}

}  // namespace

TEST(PreviewLighting, TheEngineShiftKeepsTheHueWhenAChannelPasses255) {
    const uint8_t c[3] = {200, 100, 50};
    glm::vec3 v = shiftLightingBytes(c, 1);  // 400 200 100, scaled by 255/400 with integer steps
    EXPECT_EQ(std::lround(v.x * 255), 255);
    EXPECT_EQ(std::lround(v.y * 255), 127);
    EXPECT_EQ(std::lround(v.z * 255), 63);
    const uint8_t d[3] = {100, 60, 7};
    v = shiftLightingBytes(d, 1);
    EXPECT_EQ(std::lround(v.x * 255), 200);
    EXPECT_EQ(std::lround(v.y * 255), 120);
    EXPECT_EQ(std::lround(v.z * 255), 14);
    v = shiftLightingBytes(d, -1);  // r_overBrightBits above r_mapOverBrightBits darkens
    EXPECT_EQ(std::lround(v.x * 255), 50);
    EXPECT_EQ(std::lround(v.z * 255), 3);
}

TEST(PreviewLighting, TheFilmicShoulderIsTheIdentityBelowItsKneeAndStaysUnderOne) {
    for (float x : {0.0f, 0.1f, 0.3f, 0.59f, 0.6f}) EXPECT_FLOAT_EQ(toneMapFilmic(x), x);
    // Continuous slope at the knee, then monotonic towards 1.
    EXPECT_NEAR((toneMapFilmic(0.6001f) - toneMapFilmic(0.6f)) / 0.0001f, 1.0f, 1e-2f);
    float prev = toneMapFilmic(0.6f);
    for (float x = 0.7f; x < 6; x *= 1.3f) {  // (beyond, 1 - e^-x rounds to 1 in floats)
        float y = toneMapFilmic(x);
        EXPECT_GT(y, prev);
        EXPECT_LT(y, 1.0f);
        prev = y;
    }
    EXPECT_NEAR(toneMapFilmic(1.0f), 0.6f + 0.4f * (1 - std::exp(-1.0f)), 1e-6f);
}

TEST(PreviewRender, ALightmapByteIsShiftedTimesTheTextureAndDoubledByTheRamp) {
    Rig rig(128);
    PreviewCamera cam;  // at the origin looking along +x
    // 50 << 1 = 100; times 128/255; doubled: 100 * 128 / 255 * 2 = 100.4.
    EXPECT_EQ(render(quadBsp(50), rig, cam).at(320, 180), 100);
    // 200 << 1 = 400 clamps to 255: the framebuffer holds the texture, doubled: 256 -> 255.
    EXPECT_EQ(render(quadBsp(200), rig, cam).at(320, 180), 255);
    // White images (-lightmaponly): 100 / 255 doubled = 200.
    EXPECT_EQ(render(quadBsp(50), rig, cam, {}, nullptr, 2, true).at(320, 180), 200);
    // Vertex-lit: the texture times the exact (shifted) vertex colour.
    EXPECT_EQ(render(quadBsp(50, false), rig, cam).at(320, 180), 100);
    // r_overBrightBits 0 with r_mapOverBrightBits 2: shifted twice, no ramp: 200 * 128 / 255 = 100.4.
    PreviewSettings noRamp;
    noRamp.overBrightBits = 0;
    EXPECT_EQ(render(quadBsp(50), rig, cam, noRamp).at(320, 180), 100);
    // ... and 100 << 2 = 400 clamps where the default chain does not.
    EXPECT_EQ(render(quadBsp(100), rig, cam, noRamp).at(320, 180), 128);
    EXPECT_EQ(render(quadBsp(100), rig, cam).at(320, 180), 201);  // 200 * 128/255 * 2 = 200.8
}

TEST(PreviewRender, TheCameraProjectsAsTheGameDoes) {
    Rig rig(255);
    PreviewCamera cam;
    Render r = render(quadBsp(50), rig, cam);
    // fov 90: the quad (half width 50 at distance 100) covers the middle half
    // of 640 columns, 160..480; vertically tan = 0.5625 gives rows 20..340.
    EXPECT_EQ(r.at(158, 180), 0);
    EXPECT_GT(r.at(162, 180), 150);
    EXPECT_GT(r.at(477, 180), 150);
    EXPECT_EQ(r.at(482, 180), 0);
    EXPECT_EQ(r.at(320, 18), 0);
    EXPECT_GT(r.at(320, 22), 150);
    EXPECT_GT(r.at(320, 337), 150);
    EXPECT_EQ(r.at(320, 342), 0);
    // Yaw 90 looks along +y: nothing there.
    cam.yawDegrees = 90;
    EXPECT_EQ(render(quadBsp(50), rig, cam).at(320, 180), 0);
    // From (0, 75, 0), turned right by atan(75 / 100) = 36.87 degrees, the
    // centre column looks at the quad's centre; the quad's edge y = 50 is
    // then 22.83 degrees to the left: column 320 - 320 tan(22.83) = 185.3.
    cam.origin = glm::vec3(0, 75, 0);
    cam.yawDegrees = -36.8699f;
    r = render(quadBsp(50), rig, cam);
    EXPECT_GT(r.at(320, 180), 150);
    EXPECT_EQ(r.at(183, 180), 0);
    EXPECT_GT(r.at(188, 180), 150);
    // Pitch 45 (looking down) from the origin: the quad's bottom edge z = -50
    // at 26.57 degrees below the axis is 18.43 above the view centre:
    // row 180 - 320 * tan(18.43) = 73.3.
    cam = PreviewCamera{};
    cam.pitchDegrees = 45;
    r = render(quadBsp(50), rig, cam);
    EXPECT_GT(r.at(320, 71), 150);
    EXPECT_EQ(r.at(320, 76), 0);
    // A narrower fov magnifies: fov 45 puts the left edge (tan 0.5) at
    // 320 - 320 * 0.5 / tan(22.5) = -66: the quad fills the row.
    cam = PreviewCamera{};
    cam.fovXDegrees = 45;
    r = render(quadBsp(50), rig, cam);
    EXPECT_GT(r.at(1, 180), 150);
    EXPECT_GT(r.at(638, 180), 150);
}

TEST(PreviewRender, HdrLightIsExposedAndToneMappedWithoutTheByteClamp) {
    Rig rig(255);
    PreviewCamera cam;
    Bsp bsp = quadBsp(0);
    PreviewLighting hdr;
    hdr.hdr = true;
    hdr.pageCount = 1;
    hdr.pages.assign(128 * 128, glm::vec3(0.25f));  // framebuffer units, after the shift
    hdr.vertexLight.assign(4, glm::vec3(0));
    // 0.25 doubled: 0.5, under the knee: 127.5.
    int v = render(bsp, rig, cam, {}, &hdr).at(320, 180);
    EXPECT_GE(v, 127);
    EXPECT_LE(v, 128);
    PreviewSettings st;
    st.exposure = 1;  // 1.0 -> 0.6 + 0.4 (1 - e^-1) = 0.8528 -> 217.5
    v = render(bsp, rig, cam, st, &hdr).at(320, 180);
    EXPECT_GE(v, 217);
    EXPECT_LE(v, 218);
    // 0.75 doubled is 1.5, which the LDR chain clips to 255; one stop down:
    // 0.75 -> 0.6 + 0.4 (1 - e^-0.375) = 0.7251 -> 184.9.
    hdr.pages.assign(128 * 128, glm::vec3(0.75f));
    st.exposure = -1;
    v = render(bsp, rig, cam, st, &hdr).at(320, 180);
    EXPECT_GE(v, 184);
    EXPECT_LE(v, 185);
}

TEST(PreviewRender, TheFrameIsTheSameAtAnyThreadCount) {
    Rig rig(128);
    PreviewCamera cam;
    cam.yawDegrees = 10;
    cam.pitchDegrees = -5;
    PreviewSettings st;
    st.samples = 3;
    Render one = render(quadBsp(90), rig, cam, st, nullptr, 1);
    Render two = render(quadBsp(90), rig, cam, st, nullptr, 2);
    EXPECT_EQ(one.frame.rgb, two.frame.rgb);
    EXPECT_EQ(one.frame.rays, two.frame.rays);
    EXPECT_EQ(one.frame.rays, 640u * 360u * 9u);
}

TEST(PreviewOptions, BadWordsAreNamed) {
    auto errorsOf = [](std::vector<std::string> args) {
        std::vector<std::string> e;
        parsePreviewOptions(args, e);
        std::string all;
        for (auto& s : e) all += s + "\n";
        return all;
    };
    EXPECT_EQ(errorsOf({"-camera", "1", "2", "3", "90", "10", "m.bsp", "o.png"}), "");
    EXPECT_NE(errorsOf({"-camera", "1", "2", "m.bsp", "o.png"}).find("-camera"), std::string::npos);
    EXPECT_NE(errorsOf({"-size", "0x5", "m.bsp", "o.png"}).find("-size"), std::string::npos);
    EXPECT_NE(errorsOf({"-fov", "200", "m.bsp", "o.png"}).find("-fov"), std::string::npos);
    EXPECT_NE(errorsOf({"-source", "rgb", "m.bsp", "o.png"}).find("-source rgb"), std::string::npos);
    EXPECT_NE(errorsOf({"-frobnicate", "m.bsp", "o.png"}).find("-frobnicate"), std::string::npos);
    EXPECT_NE(errorsOf({"m.bsp"}).find("needs the map and the picture"), std::string::npos);
    EXPECT_EQ(errorsOf({"-lightpages", "m.bsp"}), "");
    std::vector<std::string> e;
    PreviewOptions o = parsePreviewOptions({"-size", "320x200", "-samples", "2", "-source", "HDR", "-exposure", "-2.5",
                                            "-camera", "intermission", "m.bsp", "o.png"},
                                           e);
    EXPECT_TRUE(e.empty());
    EXPECT_EQ(o.settings.width, 320);
    EXPECT_EQ(o.settings.height, 200);
    EXPECT_EQ(o.settings.samples, 2);
    EXPECT_EQ(o.source, PreviewSource::Hdr);
    EXPECT_FLOAT_EQ(o.settings.exposure, -2.5f);
    EXPECT_TRUE(o.intermission);
    EXPECT_EQ(o.map, "m.bsp");
    EXPECT_EQ(o.output, "o.png");
}

TEST(PreviewRender, TheRnmViewBlendsTheBasisPagesByTheNormalMap) {
    // Basis light 0.3, 0.1, 0.05 (framebuffer units); the wall's texture
    // has a companion normal map grey_n, written per case.
    auto withNormal = [](Rig& rig, glm::vec3 n, const std::string& name) {
        std::vector<uint8_t> rgb(16 * 16 * 3);
        for (size_t i = 0; i < 256; ++i)
            for (int c = 0; c < 3; ++c) rgb[i * 3 + size_t(c)] = uint8_t(std::lround((n[c] * 0.5f + 0.5f) * 255));
        q3test::writeFile(rig.dir / "b" / "baseq3" / "textures" / "test" / (name + ".tga"), encodeTga24(rgb, 16, 16));
        rig.vfs = Vfs::mount({{rig.dir / "b"}, {"baseq3"}, {}}, rig.log);
        rig.images = std::make_unique<ImageCache>(rig.vfs);
    };
    PreviewLighting rnm;
    rnm.hdr = true;
    rnm.pageCount = 1;
    rnm.pages.assign(128 * 128, glm::vec3(0.15f));
    rnm.basisPages[0].assign(128 * 128, glm::vec3(0.3f));
    rnm.basisPages[1].assign(128 * 128, glm::vec3(0.1f));
    rnm.basisPages[2].assign(128 * 128, glm::vec3(0.05f));
    rnm.vertexLight.assign(4, glm::vec3(0));
    PreviewCamera cam;
    Bsp bsp = quadBsp(0);
    // A flat normal: equal weights, the mean 0.15, doubled: 0.3 -> 76.5.
    {
        Rig rig(255);
        withNormal(rig, {0, 0, 1}, "grey_n");
        int v = render(bsp, rig, cam, {}, &rnm).at(320, 180);
        EXPECT_GE(v, 76);
        EXPECT_LE(v, 77);
    }
    // A normal along b0: w = (1, 0, 0): 0.3 doubled -> 153 (within the texel's rounding).
    {
        Rig rig(255);
        withNormal(rig, rnmTangentBasis()[0], "grey_n");
        int v = render(bsp, rig, cam, {}, &rnm).at(320, 180);
        EXPECT_NEAR(v, 153, 3);
    }
    // Without a normal map the surface shows the flat page: 0.15 doubled -> 76.5.
    {
        Rig rig(255);
        int v = render(bsp, rig, cam, {}, &rnm).at(320, 180);
        EXPECT_GE(v, 76);
        EXPECT_LE(v, 77);
    }
    // An SSBump texel (1, 0.5, 0): w = (1/3, 1/6, 0): 0.1 + 0.0167 doubled -> 59.5.
    {
        Rig rig(255);
        std::vector<uint8_t> rgb(16 * 16 * 3);
        for (size_t i = 0; i < 256; ++i) {
            rgb[i * 3] = 255;
            rgb[i * 3 + 1] = 128;
            rgb[i * 3 + 2] = 0;
        }
        q3test::writeFile(rig.dir / "b" / "baseq3" / "textures" / "test" / "ss.tga", encodeTga24(rgb, 16, 16));
        rig.vfs = Vfs::mount({{rig.dir / "b"}, {"baseq3"}, {}}, rig.log);
        rig.images = std::make_unique<ImageCache>(rig.vfs);
        int v = render(bsp, rig, cam, {}, &rnm, 2, false, "textures/test/ss").at(320, 180);
        EXPECT_NEAR(v, 59.6, 1.0);
    }
}
