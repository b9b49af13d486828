#include "support/sample_maps.h"

#include "support/test_support.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace q3test {

namespace fs = std::filesystem;

fs::path sampleMapsDir() { return fs::path(Q3L_SOURCE_DIR) / "maps"; }

std::vector<std::string> sampleMapNames() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(sampleMapsDir()))
        if (e.path().extension() == ".map") out.push_back(e.path().stem().string());
    std::sort(out.begin(), out.end());
    return out;
}

fs::path makeSampleGame(const fs::path& root) {
    fs::path game = root / "baseq3";
    fs::create_directories(game / "maps");
    for (const char* d : {"scripts", "textures", "models"})
        fs::copy(sampleMapsDir() / d, game / d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    for (const std::string& n : sampleMapNames())
        fs::copy_file(sampleMapsDir() / (n + ".map"), game / "maps" / (n + ".map"),
                      fs::copy_options::overwrite_existing);
    return game / "maps";
}

std::vector<PointCheck> readPointChecks(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": cannot open");
    std::vector<PointCheck> out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
        std::istringstream ss(line);
        PointCheck c;
        if (!(ss >> c.name)) continue;
        if (c.name == "camera" || c.name == "game") continue;  // readPreviewView, sampleMapGame
        c.line = n;
        if (!(ss >> c.point.x >> c.point.y >> c.point.z >> c.normal.x >> c.normal.y >> c.normal.z >> c.set >>
              c.tolerance >> c.kind))
            throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": malformed check");
        for (float v; ss >> v;) c.args.push_back(v);
        size_t want = c.kind == "point" ? 4 : c.kind == "scaled" ? 5 : c.kind == "sun" ? 3 : c.kind == "zero" ? 0 : 1;
        if (c.args.size() != want)
            throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": kind " + c.kind + " takes " +
                                     std::to_string(want) + " numbers");
        out.push_back(std::move(c));
    }
    return out;
}

float expectedValue(const PointCheck& c, const glm::vec3& origin, const glm::vec3& normal) {
    auto pointLight = [&](float I, glm::vec3 l) {
        glm::vec3 d = l - origin;
        float dist = glm::length(d);
        float cosine = std::max(0.0f, glm::dot(normal, d / dist));
        return I * 7500.0f * cosine / (dist * dist);
    };
    const std::vector<float>& a = c.args;
    if (c.kind == "point") return pointLight(a[0], {a[1], a[2], a[3]});
    if (c.kind == "scaled") return a[0] * pointLight(a[1], {a[2], a[3], a[4]});
    if (c.kind == "sun") {
        float yaw = glm::radians(a[1]), el = glm::radians(a[2]);
        glm::vec3 dir(std::cos(el) * std::cos(yaw), std::cos(el) * std::sin(yaw), std::sin(el));
        return a[0] * std::max(0.0f, glm::dot(normal, dir));
    }
    if (c.kind == "zero") return 0;
    if (c.kind == "baseline" || c.kind == "above") return a[0];
    throw std::runtime_error("unknown check kind " + c.kind);
}


std::vector<std::string> sampleMapGameArgs(const std::string& name, const fs::path& gameRoot) {
    std::ifstream in(sampleMapsDir() / (name + ".points"));
    std::string line;
    while (std::getline(in, line)) {
        if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
        std::istringstream ss(line);
        std::string word, game;
        if (!(ss >> word) || word != "game") continue;
        if (!(ss >> game) || game != "openarena")
            throw std::runtime_error(name + ".points: game " + game + ": only openarena is known");
        return {"-fs_basepath", gameRoot.string(), "-fs_basepath", openArenaBasePath().string(), "-fs_game", "baseoa"};
    }
    return {};
}

std::optional<PreviewView> readPreviewView(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": cannot open");
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
        std::istringstream ss(line);
        std::string word;
        if (!(ss >> word) || word != "camera") continue;
        PreviewView v;
        if (!(ss >> v.camera[0] >> v.camera[1] >> v.camera[2] >> v.camera[3] >> v.camera[4]))
            throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": camera x y z yaw pitch [options]");
        for (std::string w; ss >> w;) v.options.push_back(w);
        return v;
    }
    return std::nullopt;
}

}  // namespace q3test
