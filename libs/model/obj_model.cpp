#include "model/obj_model.h"

#include <map>
#include <sstream>

#include "common/strings.h"

namespace q3 {

namespace {

// Resolves an OBJ index (1-based, or negative from the end).
int objIndex(const std::string& s, size_t count, const std::string& where) {
    auto v = parseInteger(s);
    if (!v || *v == 0) throw ModelError(where + ": bad index \"" + s + "\"");
    long long i = *v > 0 ? *v - 1 : (long long)count + *v;
    if (i < 0 || size_t(i) >= count) throw ModelError(where + ": index " + s + " out of range");
    return int(i);
}

}  // namespace

Model parseObj(const std::string& text, const std::string& source) {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    Model model;
    std::map<std::string, size_t> byMaterial;
    ModelSurface* current = nullptr;
    auto surfaceFor = [&](const std::string& m) {
        auto it = byMaterial.find(m);
        if (it == byMaterial.end()) {
            it = byMaterial.emplace(m, model.surfaces.size()).first;
            model.surfaces.push_back({m, {}, {}});
        }
        return &model.surfaces[it->second];
    };
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (auto c = line.find('#'); c != std::string::npos) line.resize(c);
        std::vector<std::string> w = splitWhitespace(line);
        if (w.empty()) continue;
        std::string where = format("%s:%d", source.c_str(), lineNo);
        auto num = [&](size_t i) {
            if (i >= w.size()) throw ModelError(where + ": missing number");
            auto v = parseNumber(w[i]);
            if (!v) throw ModelError(where + ": bad number \"" + w[i] + "\"");
            return float(*v);
        };
        if (w[0] == "v") positions.push_back({num(1), num(2), num(3)});
        else if (w[0] == "vn") normals.push_back({num(1), num(2), num(3)});
        else if (w[0] == "vt") texcoords.push_back({num(1), w.size() > 2 ? 1.0f - num(2) : 1.0f});
        else if (w[0] == "usemtl") current = surfaceFor(w.size() > 1 ? w[1] : "");
        else if (w[0] == "f") {
            if (w.size() < 4) throw ModelError(where + ": a face needs three corners");
            if (!current) current = surfaceFor("");
            std::vector<uint32_t> corners;
            for (size_t i = 1; i < w.size(); ++i) {
                std::vector<std::string> parts;
                std::string part;
                std::istringstream ps(w[i]);
                while (std::getline(ps, part, '/')) parts.push_back(part);
                if (parts.empty()) throw ModelError(where + ": empty corner");
                ModelVertex v;
                v.xyz = positions[size_t(objIndex(parts[0], positions.size(), where))];
                if (parts.size() > 1 && !parts[1].empty())
                    v.st = texcoords[size_t(objIndex(parts[1], texcoords.size(), where))];
                if (parts.size() > 2 && !parts[2].empty())
                    v.normal = normals[size_t(objIndex(parts[2], normals.size(), where))];
                corners.push_back(uint32_t(current->verts.size()));
                current->verts.push_back(v);
            }
            for (size_t i = 1; i + 1 < corners.size(); ++i)
                current->indexes.insert(current->indexes.end(), {corners[0], corners[i], corners[i + 1]});
        }
        // mtllib, o, g, s and the rest do not change the geometry.
    }
    if (model.surfaces.empty()) throw ModelError(source + ": the model has no faces");
    return model;
}

}  // namespace q3
