#include "support/light_probe.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <sstream>

#include "common/log.h"
#include "luxel_locator.h"

namespace q3test {

using namespace q3;

std::optional<LuxelProbe> probeLuxel(const LightRun& run, const Bsp&, const glm::vec3& point, const glm::vec3& normal) {
    LuxelLocator locator(run.layout);
    auto ref = locator.find(point, normal, 4096.0f);
    if (!ref) return std::nullopt;
    const SurfaceSample& s = run.layout.raws[ref->raw].samples[ref->luxel];
    return LuxelProbe{run.stores[ref->raw].light[ref->luxel], s.origin, s.normal, ref->raw, ref->luxel};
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
    parsed.options.keepLightStages = true;  // tests compare the stages
    ThreadPool pool(threads);
    m.run = runLight(m.inputs, parsed.options, pool, log);
    return m;
}

}  // namespace q3test
