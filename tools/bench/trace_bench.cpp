// Trace benchmark (not a test): loads real maps, builds each backend's
// scene, and reports build time, memory and rays per second for coherent
// (luxel-to-light) and incoherent (random hemisphere) shadow and
// closest-hit rays, with one thread and with every thread.
//
//   trace_bench [-rays N] [-threads N] map.bsp [more.bsp ...]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <glm/geometric.hpp>
#include <random>
#include <thread>

#include "common/log.h"
#include "common/strings.h"
#include "light_inputs.h"
#include "light_trace.h"
#include "threads/thread_pool.h"
#include "support/ray_sets.h"

using namespace q3;

namespace {

struct RaySets {
    std::vector<Ray> coherent, incoherent;
};

RaySets makeRays(const TraceGeometry& g, size_t count) {
    return {coherentShadowRays(g, count, 7), incoherentRays(g, count, 11)};
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Rate {
    double raysPerSecond;
    size_t hits;
};

Rate measure(const TraceScene& scene, const std::vector<Ray>& rays, bool shadow, ThreadPool& pool) {
    std::vector<uint8_t> occ(rays.size());
    std::vector<Hit> hits(rays.size());
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
        double t0 = now();
        pool.parallelFor(rays.size(), 1024, [&](size_t b, size_t e, unsigned) {
            std::span<const Ray> span(rays.data() + b, e - b);
            if (shadow) scene.occludedBatch(span, std::span<uint8_t>(occ.data() + b, e - b));
            else scene.closestHitBatch(span, TraceSet::Opaque, std::span<Hit>(hits.data() + b, e - b));
        });
        best = std::min(best, now() - t0);
    }
    size_t n = 0;
    for (size_t i = 0; i < rays.size(); ++i) n += shadow ? occ[i] : hits[i].hit;
    return {double(rays.size()) / best, n};
}

long peakRssKb() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

}  // namespace

int main(int argc, char** argv) {
    size_t rayCount = 400000;
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::string> maps;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "-rays" && i + 1 < argc) rayCount = size_t(std::atol(argv[++i]));
        else if (a == "-threads" && i + 1 < argc) threads = unsigned(std::atoi(argv[++i]));
        else maps.push_back(a);
    }
    if (maps.empty()) {
        std::fprintf(stderr, "usage: trace_bench [-rays N] [-threads N] map.bsp ...\n");
        return 2;
    }
    Log log(false);
    CommonOptions common;
    std::printf("%-12s %-7s %9s %9s %10s | %-22s %9s %9s\n", "map", "backend", "tris", "build s", "memory MB",
                "ray set", "1 thread", std::to_string(threads).append(" threads").c_str());
    for (const std::string& m : maps) {
        LightInputs in = loadLightInputs(m, common, log);
        LightOptions opt;
        opt.patchShadows = true;
        auto geom = buildTraceGeometry(in, opt, nullptr, log);
        RaySets rays = makeRays(*geom, rayCount);
        for (TraceBackendKind kind : {TraceBackendKind::Embree, TraceBackendKind::Native}) {
            if (kind == TraceBackendKind::Embree && !embreeAvailable()) continue;
            double t0 = now();
            auto scene = buildTraceScene(geom, kind);
            double build = now() - t0;
            ThreadPool one(1), all(threads);
            struct Set {
                const char* name;
                const std::vector<Ray>* rays;
                bool shadow;
            } sets[] = {{"shadow coherent", &rays.coherent, true},
                        {"shadow incoherent", &rays.incoherent, true},
                        {"closest coherent", &rays.coherent, false},
                        {"closest incoherent", &rays.incoherent, false}};
            bool first = true;
            for (const Set& s : sets) {
                Rate r1 = measure(*scene, *s.rays, s.shadow, one);
                Rate rn = measure(*scene, *s.rays, s.shadow, all);
                std::string name = std::filesystem::path(m).stem().string();
                if (first)
                    std::printf("%-12s %-7s %9zu %9.3f %10.1f | ", name.c_str(), scene->backendName(), geom->triangles.size(),
                                build, double(scene->memoryBytes()) / 1e6);
                else
                    std::printf("%-12s %-7s %9s %9s %10s | ", "", "", "", "", "");
                std::printf("%-22s %8.2fM %8.2fM   (%zu hit)\n", s.name, r1.raysPerSecond / 1e6, rn.raysPerSecond / 1e6,
                            r1.hits);
                first = false;
            }
        }
    }
    std::printf("peak RSS %.0f MB\n", double(peakRssKb()) / 1024);
    return 0;
}
