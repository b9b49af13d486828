#include "support/light_probe.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <sstream>

#include "common/log.h"
#include "light_model.h"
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
                const std::filesystem::path& basePath, const std::vector<std::string>& gameArgs) {
    LitMap m;
    CaptureLog log;
    CommonOptions common;
    common.game.basePaths = {basePath.empty() ? bspPath.parent_path().parent_path().parent_path() : basePath};
    if (!gameArgs.empty()) common.game.basePaths.clear();
    for (size_t i = 0; i + 1 < gameArgs.size(); i += 2) {
        if (gameArgs[i] == "-fs_basepath") common.game.basePaths.emplace_back(gameArgs[i + 1]);
        else if (gameArgs[i] == "-fs_game") common.game.fsGames.push_back(gameArgs[i + 1]);
        else if (gameArgs[i] == "-shaderorder")
            common.shaderOrder = gameArgs[i + 1] == "alphabetical" ? ShaderOrder::Alphabetical
                                 : gameArgs[i + 1] == "engine"     ? ShaderOrder::Engine
                                                                   : ShaderOrder::ShaderList;
    }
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

namespace {

// Sums of one comparison: the mean relative difference and the largest
// over samples whose reference is at least 1.
struct ErrorSum {
    double diff = 0, sum = 0;
    void add(float ref, float test, GridLightError& out) {
        diff += std::fabs(test - ref);
        sum += ref;
        if (ref >= 1.0f) {
            out.largest = std::max(out.largest, double(std::fabs(test - ref) / ref));
            ++out.cells;
        }
    }
    void finish(GridLightError& out) const { out.mean = sum > 0 ? diff / sum : 0; }
};

}  // namespace

bool gridLightError(const std::vector<q3::GridSample>& ref, const std::vector<q3::GridSample>& test,
                    GridLightError& out) {
    out = GridLightError{};
    if (ref.size() != test.size()) return false;
    auto total = [](const q3::GridSample& g) {
        float t = 0;
        for (const glm::vec3& f : g.cube) t += q3::lightGray(f);
        return t;
    };
    ErrorSum e;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (ref[i].valid != test[i].valid) return false;
        if (ref[i].valid) e.add(total(ref[i]), total(test[i]), out);
    }
    e.finish(out);
    return true;
}

bool luxelLightError(const q3::LightRun& ref, const q3::LightRun& test, GridLightError& out) {
    out = GridLightError{};
    if (ref.stores.size() != test.stores.size()) return false;
    ErrorSum e;
    for (size_t r = 0; r < ref.stores.size(); ++r) {
        const std::vector<glm::vec3>& a = ref.stores[r].light;
        const std::vector<glm::vec3>& b = test.stores[r].light;
        if (a.size() != b.size()) return false;
        for (size_t i = 0; i < a.size(); ++i) e.add(q3::lightGray(a[i]), q3::lightGray(b[i]), out);
    }
    e.finish(out);
    return true;
}

}  // namespace q3test
