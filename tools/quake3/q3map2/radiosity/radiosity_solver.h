// The radiosity solution: bounce by bounce, each receiving patch gathers
// what the patches it sees send (their exitance, reflectivity times the
// light they received in the bounce before, times the transfer), until the
// energy sent in a bounce is below a fraction of the first bounce's or the
// bounce limit is reached. Light values are in the stores' units; energy is
// area times the luminance of the exitance.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "common/log.h"
#include "radiosity_transfers.h"
#include "threads/thread_pool.h"

namespace q3 {

struct BounceLog {
    std::vector<double> energy;  // energy sent in each bounce, first = reflected direct light
    int bounces = 0;             // bounces gathered
    bool converged = false;      // stopped by the threshold rather than the limit
};

// The indirect light each patch receives, summed over the bounces.
std::vector<glm::vec3> solveRadiosity(const PatchSet& set, const Transfers& t, int maxBounces, double threshold,
                                      ThreadPool& pool, Log& log, BounceLog* out);

}  // namespace q3
