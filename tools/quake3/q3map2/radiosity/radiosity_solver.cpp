#include "radiosity_solver.h"

#include "common/strings.h"

namespace q3 {

namespace {

double energyOf(const PatchSet& set, const std::vector<glm::vec3>& exitance) {
    double e = 0;
    for (size_t i = 0; i < exitance.size(); ++i) {
        const glm::vec3& b = exitance[i];
        e += double(set.patches[i].area) * (0.2126 * b.x + 0.7152 * b.y + 0.0722 * b.z);
    }
    return e;
}

}  // namespace

std::vector<glm::vec3> solveRadiosity(const PatchSet& set, const Transfers& t, int maxBounces, double threshold,
                                      ThreadPool& pool, Log& log, BounceLog* out) {
    const size_t n = set.patches.size();
    std::vector<glm::vec3> indirect(n, glm::vec3(0)), sending(n), gathered(n);
    for (size_t i = 0; i < n; ++i) sending[i] = set.patches[i].reflectivity * set.patches[i].direct;
    BounceLog logOut;
    const double first = energyOf(set, sending);
    logOut.energy.push_back(first);
    log.verbose(format("radiosity: %zu patches, reflected direct light %.4g", n, first));
    for (int bounce = 1; bounce <= maxBounces && first > 0; ++bounce) {
        pool.parallelFor(n, 256, [&](size_t begin, size_t end, unsigned) {
            for (size_t j = begin; j < end; ++j) {
                glm::vec3 g(0);
                for (uint64_t k = t.first[j]; k < t.first[j + 1]; ++k) g += sending[t.sender[k]] * t.weight[k];
                gathered[j] = g;
            }
        });
        for (size_t j = 0; j < n; ++j) {
            indirect[j] += gathered[j];
            sending[j] = set.patches[j].reflectivity * gathered[j];
        }
        double e = energyOf(set, sending);
        logOut.energy.push_back(e);
        logOut.bounces = bounce;
        log.verbose(format("radiosity: bounce %d sends %.4g (%.3f%% of the first)", bounce, e, 100.0 * e / first));
        if (e < threshold * first) {
            logOut.converged = true;
            break;
        }
    }
    if (out) *out = logOut;
    return indirect;
}

}  // namespace q3
