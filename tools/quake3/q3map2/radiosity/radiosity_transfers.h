// Radiosity transfers: for each receiving patch, the share of its view (the
// cosine-weighted hemisphere above it) that each other patch fills: the form
// factor from the receiver to that patch, with occlusion. Found once by
// casting rays from the receiver's centre over its hemisphere (stratified,
// cosine-weighted, the same pattern turned by a per-patch angle) into the
// trace scene; near pairs whose sender lies wholly in front of the receiver
// take the exact polygon form factor instead of the ray count, and the
// receiver's weights are scaled back to the total its rays saw. Stored sparse:
// per receiver the senders it sees and their weights (4 + 4 bytes each).
#pragma once

#include <cstdint>
#include <vector>

#include "common/log.h"
#include "radiosity_patches.h"
#include "threads/thread_pool.h"

namespace q3 {

struct Transfers {
    std::vector<uint64_t> first;  // per receiver, its first entry; size patches + 1
    std::vector<uint32_t> sender;
    std::vector<float> weight;
    uint64_t rays = 0;
    double seconds = 0;
    size_t bytes() const { return first.size() * 8 + sender.size() * 4 + weight.size() * 4; }
};

Transfers computeTransfers(const PatchSet& set, const LightmapLayout& layout, const Bsp& bsp, const TraceScene& scene,
                           int raysPerPatch, ThreadPool& pool, Log& log);

// One receiver's senders and weights (what computeTransfers stores for it).
void receiverTransfers(const PatchSet& set, const LightmapLayout& layout, const Bsp& bsp, const TraceScene& scene,
                       const std::vector<glm::vec3>& hemisphere, size_t receiver, std::vector<uint32_t>& senders,
                       std::vector<float>& weights);

}  // namespace q3
