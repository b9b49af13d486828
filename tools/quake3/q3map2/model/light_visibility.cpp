#include "light_visibility.h"

namespace q3 {

void LightVisibility::visibleCounts(int cluster, std::span<const int> lightClusters, std::vector<uint32_t>& prefix) const {
    prefix.resize(lightClusters.size() + 1);
    prefix[0] = 0;
    for (size_t k = 0; k < lightClusters.size(); ++k)
        prefix[k + 1] = prefix[k] + (tree_.clusterVisible(cluster, lightClusters[k]) ? 1 : 0);
}

void LightVisibility::trace(std::span<const Ray> rays, ShadowTest test, std::span<Transmission> out,
                            std::vector<uint8_t>& scratch, int skyShader) const {
    switch (test) {
    case ShadowTest::None:
        for (size_t i = 0; i < rays.size(); ++i) out[i] = Transmission{};
        return;
    case ShadowTest::Opaque:
        scratch.resize(rays.size());
        scene_->occludedBatch(rays, scratch);
        for (size_t i = 0; i < rays.size(); ++i) {
            out[i] = Transmission{};
            if (scratch[i]) out[i].color = glm::vec3(0);
        }
        return;
    case ShadowTest::Transmission: scene_->transmissionBatch(rays, out); return;
    case ShadowTest::Sky: scene_->toSkyBatch(rays, skyShader, out); return;
    }
}

}  // namespace q3
