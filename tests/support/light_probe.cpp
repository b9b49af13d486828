#include "support/light_probe.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <sstream>

#include "common/log.h"

namespace q3test {

using namespace q3;

std::optional<LuxelProbe> probeLuxel(const LightRun& run, const Bsp&, const glm::vec3& point, const glm::vec3& normal) {
    std::optional<LuxelProbe> best;
    float bestDist = 1e30f;
    for (size_t r = 0; r < run.layout.raws.size(); ++r) {
        const RawLightmap& raw = run.layout.raws[r];
        const LuxelStore& st = run.stores[r];
        for (size_t i = 0; i < raw.luxelCount(); ++i) {
            const SurfaceSample& s = raw.samples[i];
            if (raw.luxelTri[i] < 0 || s.cluster < 0) continue;
            if (glm::dot(s.normal, normal) < 0.9f) continue;
            float d = glm::length(s.origin - s.normal * raw.sampleOffset - point);
            if (d < bestDist) {
                bestDist = d;
                best = LuxelProbe{st.light[i], s.origin, s.normal, r, i};
            }
        }
    }
    return best;
}

LitMap lightMap(const std::filesystem::path& bspPath, const std::string& options, unsigned threads,
                const std::filesystem::path& basePath) {
    LitMap m;
    CaptureLog log;
    CommonOptions common;
    common.game.basePaths = {basePath.empty() ? bspPath.parent_path().parent_path().parent_path() : basePath};
    m.inputs = loadLightInputs(bspPath, common, log);
    std::vector<std::string> args;
    std::istringstream ss(options);
    for (std::string a; ss >> a;) args.push_back(a);
    LightParseResult parsed = parseLightOptions(args, log);
    if (!parsed.errors.empty()) throw std::runtime_error(parsed.errors.front());
    ThreadPool pool(threads);
    m.run = runLight(m.inputs, parsed.options, pool, log);
    return m;
}

}  // namespace q3test
