// Embree and the native BVH give the same answers on real maps: several
// hundred thousand rays through OpenArena maps must agree on hit or miss and
// on the hit distance (|t_embree - t_native| <= 1e-3 * max(1, t)). Rays that
// graze an edge can legitimately fall either way in float; at most one in
// 10,000 may disagree, and every disagreement is printed.
#include <gtest/gtest.h>

#include <cmath>

#include "common/log.h"
#include "light_inputs.h"
#include "light_trace.h"
#include "support/test_support.h"
#include "support/ray_sets.h"

using namespace q3;

TEST(TraceAgreement, EmbreeAndNativeAgreeOnOpenArenaMaps) {
    SKIP_WITHOUT_CORPUS();
    if (!embreeAvailable()) GTEST_SKIP() << "built without Embree";
    q3test::TempDir t;
    size_t total = 0, mismatches = 0, hits = 0;
    for (const char* name : {"oa_dm1", "oa_ctf2", "aggressor", "oa_minia"}) {
        std::filesystem::path bsp = q3test::extractCorpusMap(name, t.path());
        CaptureLog log;
        CommonOptions common;
        common.game.basePaths = {q3test::openArenaBasePath()};
        LightInputs in = loadLightInputs(bsp, common, log);
        LightOptions opt;
        opt.patchShadows = true;
        auto geom = buildTraceGeometry(in, opt, nullptr, log);
        auto embree = buildTraceScene(geom, TraceBackendKind::Embree);
        auto native = buildTraceScene(geom, TraceBackendKind::Native);
        std::vector<Ray> rays = incoherentRays(*geom, 60000, 17, 8192);
        std::vector<Ray> shadow = coherentShadowRays(*geom, 40000, 23);
        rays.insert(rays.end(), shadow.begin(), shadow.end());
        for (const Ray& r : rays) {
            bool oe = embree->occluded(r), on = native->occluded(r);
            Hit he = embree->closestHitAll(r), hn = native->closestHitAll(r);
            bool same = oe == on && he.hit == hn.hit &&
                        (!he.hit || std::fabs(he.t - hn.t) <= 1e-3f * std::max(1.0f, he.t));
            ++total;
            hits += he.hit;
            if (!same) {
                ++mismatches;
                if (mismatches <= 20)
                    std::printf("%s: ray (%.3f %.3f %.3f) dir (%.6f %.6f %.6f) tmax %.1f: embree occ %d hit %d t %.4f, "
                                "native occ %d hit %d t %.4f\n",
                                name, double(r.origin.x), double(r.origin.y), double(r.origin.z), double(r.dir.x),
                                double(r.dir.y), double(r.dir.z), double(r.tmax), oe, he.hit, double(he.t), on, hn.hit,
                                double(hn.t));
            }
        }
    }
    std::printf("%zu rays, %zu hits, %zu disagreements\n", total, hits, mismatches);
    EXPECT_GE(total, 400000u);
    EXPECT_LE(double(mismatches), double(total) * 1e-4);
}
