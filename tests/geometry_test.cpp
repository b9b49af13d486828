// Brush face windings and patch tessellation.
#include <gtest/gtest.h>

#include <cmath>

#include "bsp/brush_winding.h"
#include "bsp/patch_mesh.h"
#include "common/fast_math.h"
#include "form_factor.h"

#include <cstring>
#include <random>
#include <glm/geometric.hpp>
#include "support/test_support.h"

using namespace q3;

TEST(BrushWinding, BoxSidesAreSquaresOnTheirPlanes) {
    Bsp b = q3test::makeSyntheticBsp();  // a box brush from -128 to 128
    for (int k = 0; k < 6; ++k) {
        Winding w = brushSideWinding(b, b.brushes[0], k);
        ASSERT_EQ(w.size(), 4u) << k;
        const BspPlane& p = b.planes[size_t(k)];
        double area = 0;
        for (size_t i = 1; i + 1 < w.size(); ++i) {
            Vec3f a = w[0], c = w[i], d = w[i + 1];
            double ux = c.x - a.x, uy = c.y - a.y, uz = c.z - a.z, vx = d.x - a.x, vy = d.y - a.y, vz = d.z - a.z;
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            area += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
        }
        EXPECT_NEAR(area, 256.0 * 256.0, 1.0) << k;
        for (const Vec3f& v : w) {
            EXPECT_NEAR(v.x * p.normal.x + v.y * p.normal.y + v.z * p.normal.z, p.dist, 1e-3);
            EXPECT_LE(std::fabs(v.x), 128.01f);
            EXPECT_LE(std::fabs(v.y), 128.01f);
            EXPECT_LE(std::fabs(v.z), 128.01f);
        }
    }
}

TEST(BrushWinding, BevelPlaneHasNoFace) {
    Bsp b = q3test::makeSyntheticBsp();
    // A bevel touching the box along the edge x = 128, z = 128.
    float s = std::sqrt(0.5f);
    b.planes.push_back({{s, 0, s}, 256 * s});
    b.brushSides.push_back({6, 0});
    b.brushes[0].numSides = 7;
    EXPECT_TRUE(brushSideWinding(b, b.brushes[0], 6).empty());
}

TEST(PatchMesh, FlatPatchStaysFlatAndCurvedPatchFollowsTheCurve) {
    BspDrawVert ctrl[9] = {};
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            BspDrawVert& v = ctrl[y * 3 + x];
            v.xyz = {float(x * 64), float(y * 64), 0};
            v.normal = {0, 0, 1};
            v.st[0] = float(x) / 2;
        }
    PatchMesh flat = tessellatePatch(ctrl, 3, 3, 4.0f);
    EXPECT_EQ(flat.width, 2);  // straight: no subdivision needed
    EXPECT_EQ(flat.height, 2);
    EXPECT_EQ(flat.indexes.size(), 6u);
    // Arch: the middle row raised by 64 units.
    for (int x = 0; x < 3; ++x) ctrl[3 + x].xyz.z = 64;
    PatchMesh arch = tessellatePatch(ctrl, 3, 3, 1.0f);
    EXPECT_EQ(arch.width, 2);
    EXPECT_GE(arch.height, 5);
    // Bezier: z(t) = 2 t (1 - t) * 64; every tessellated vertex lies on it.
    for (int r = 0; r < arch.height; ++r) {
        const BspDrawVert& v = arch.verts[size_t(r * arch.width)];
        float t = v.xyz.y / 128.0f;
        EXPECT_NEAR(v.xyz.z, 2 * t * (1 - t) * 64, 1e-3);
    }
    EXPECT_NEAR(arch.verts[1].st[0], 1.0f, 1e-6);  // attributes interpolated
    EXPECT_TRUE(tessellatePatch(ctrl, 2, 3).verts.empty());

    // q3map2's light mesh, halved once: 5 points along the curve, each on
    // it, the straight direction's middle points dropped; the quads'
    // diagonals alternate.
    PatchMesh light = q3map2PatchMesh(ctrl, 3, 3, 1);
    ASSERT_EQ(light.width, 2);
    ASSERT_EQ(light.height, 5);
    ASSERT_EQ(light.indexes.size(), 1u * 4u * 6u);
    for (const BspDrawVert& v : light.verts) {
        float t = v.xyz.y / 128.0f;
        EXPECT_NEAR(v.xyz.z, 2 * t * (1 - t) * 64, 1e-3);
    }
    // Quad (0, 0) splits along vertex (0, 0) to (1, 1); quad (0, 1) along
    // the other diagonal, (0, 2) to (1, 1).
    auto corner = [&](size_t k) { return light.indexes[k]; };
    EXPECT_EQ(corner(0), 0u);
    EXPECT_EQ(corner(2), uint32_t(light.width + 1));
    EXPECT_EQ(corner(6), uint32_t(2 * light.width));
    EXPECT_EQ(corner(8), uint32_t(light.width + 1));
    EXPECT_TRUE(q3map2PatchMesh(ctrl, 2, 3, 1).verts.empty());
}

TEST(FastMath, AtanPolynomialMatchesLibmOnTheUnitInterval) {
    double worst = 0;
    for (int i = 1; i <= 100000; ++i) {
        float t = float(i) / 100000.0f;
        double want = std::atan(double(t));
        double got = double(q3::atanUnitPolynomial(t * t)) * double(t);
        worst = std::max(worst, std::fabs(got - want) / want);
    }
    EXPECT_LT(worst, 1e-6);
    // atan(t) / t tends to 1 as t goes to 0.
    EXPECT_NEAR(q3::atanUnitPolynomial(0), 1.0f, 1e-6f);
}

TEST(FormFactor, FourLaneVersionMatchesTheReferenceAndTheSquareFormula) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    double worst = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        int n = 3 + trial % 6;
        float radius = 8 + 120 * (u(rng) + 1);
        glm::vec3 c(400 * u(rng), 400 * u(rng), 400 * u(rng));
        std::vector<glm::vec3> w;
        for (int k = 0; k < n; ++k) {  // a regular polygon in the z = c.z plane, normal +z
            float a = 6.2831853f * float(k) / float(n);
            w.push_back(c + radius * glm::vec3(std::cos(a), std::sin(a), 0));
        }
        glm::vec3 p(500 * u(rng), 500 * u(rng), 500 * u(rng));
        glm::vec3 nrm = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 1e-3f));
        float ref = q3::pointToPolygonFormFactorReference(p, nrm, w);
        float fast = q3::pointToPolygonFormFactor(p, nrm, w);
        // Both are single precision; far away the edge terms cancel, so allow
        // a tiny absolute part (1e-7 of a hemisphere) besides 1e-4 relative.
        worst = std::max(worst, double(std::fabs(fast - ref)) / (1e-4 * std::fabs(ref) + 1e-7));
    }
    EXPECT_LT(worst, 1.0);
    // The four-lane batch gives exactly the single-element bits.
    std::vector<glm::vec3> quad = {{0, 0, 0}, {64, 0, 0}, {64, 64, 0}, {0, 64, 0}}, pts, nrms;
    for (int i = 0; i < 1001; ++i) {
        pts.push_back({300 * u(rng), 300 * u(rng), 300 * u(rng)});
        nrms.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 1e-3f)));
    }
    pts[7] = quad[2];  // on a corner: 0
    std::vector<float> batch(pts.size());
    q3::pointToPolygonFormFactors(pts, nrms, quad, batch);
    for (size_t i = 0; i < pts.size(); ++i) {
        float one = q3::pointToPolygonFormFactor(pts[i], nrms[i], quad);
        EXPECT_EQ(std::memcmp(&one, &batch[i], sizeof(float)), 0) << i;
    }
    EXPECT_EQ(batch[7], 0.0f);
    // A 128-unit square 239 units above the element, facing it: the
    // rectangle formula gives (4/pi) X/sqrt(1+X^2) atan(X/sqrt(1+X^2)), X = 64/239.
    std::vector<glm::vec3> sq = {{-64, -64, 239}, {-64, 64, 239}, {64, 64, 239}, {64, -64, 239}};
    double X = 64.0 / 239.0, r = X / std::sqrt(1 + X * X);
    double want = 4.0 / 3.14159265358979 * r * std::atan(r);
    float got = q3::pointToPolygonFormFactor({0, 0, 0}, {0, 0, 1}, sq);
    float gotRef = q3::pointToPolygonFormFactorReference({0, 0, 0}, {0, 0, 1}, sq);
    EXPECT_NEAR(std::fabs(got), want, 1e-5 * want);
    EXPECT_FLOAT_EQ(got, gotRef);
}

TEST(FormFactor, AFarSliverGetsItsSmallFormFactorNotAnOpenContoursError) {
    // A 24 x 0.15 unit triangle 2200 units away: its short edge's sine is
    // under 1e-4 there. Facing the element, the far-field value
    // area / (pi d^2) holds within a fraction of a percent.
    const float d = 2200;
    std::vector<glm::vec3> facing = {{0, 0, d}, {0.15f, 0, d}, {0, 24, d}};
    const double area = 0.5 * 0.15 * 24;
    const double farField = area / (3.14159265358979 * double(d) * d);
    for (auto* f : {&q3::pointToPolygonFormFactor, &q3::pointToPolygonFormFactorReference}) {
        const float got = std::fabs((*f)({0, 0, 0}, {0, 0, 1}, facing));
        EXPECT_NEAR(got, farField, 0.02 * farField);
    }
    // A ceiling light strip's sliver seen from a floor 2270 units off and 18
    // below (both cosines under 0.01; its 0.25-unit edge points almost at
    // the element): the true factor is about 1e-11; the contour's float
    // rounding may leave 1e-9, where dropping the short edge left 5e-6.
    const glm::vec3 p(4592, -256, -55);
    std::vector<glm::vec3> ceiling = {{2437.12f, 465.781f, -37}, {2437.12f, 489.875f, -37}, {2437.37f, 465.781f, -37}};
    for (auto* f : {&q3::pointToPolygonFormFactor, &q3::pointToPolygonFormFactorReference})
        EXPECT_LT(std::fabs((*f)(p, {0, 0, 1}, ceiling)), 1e-8f);
    // The four-lane batch gives the single-element bits here too.
    std::vector<glm::vec3> pts, nrms;
    for (int i = 0; i < 8; ++i) {
        pts.push_back(p + glm::vec3(float(i) * 100.0f, float(i) * 10.0f, 0));
        nrms.push_back(glm::vec3(0, 0, 1));
    }
    std::vector<float> batch(pts.size());
    q3::pointToPolygonFormFactors(pts, nrms, ceiling, batch);
    for (size_t i = 0; i < pts.size(); ++i) {
        float one = q3::pointToPolygonFormFactor(pts[i], nrms[i], ceiling);
        EXPECT_EQ(std::memcmp(&one, &batch[i], sizeof(float)), 0) << i;
    }
}
