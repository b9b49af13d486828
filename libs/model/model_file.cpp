#include "model/model_file.h"

#include "model/isolated_import.h"
#include "model/md3_check.h"

#include <algorithm>
#include <cstring>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace q3 {

namespace {

std::string lowerExtension(const std::string& path) {
    auto dot = path.find_last_of('.');
    if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
    std::string e = path.substr(dot + 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

template <class T>
bool readAt(const std::vector<uint8_t>& b, size_t at, T& out) {
    if (at + sizeof(T) > b.size()) return false;
    std::memcpy(&out, &b[at], sizeof(T));
    return true;
}

std::string fixedString(const std::vector<uint8_t>& b, size_t at, size_t len) {
    std::string s;
    for (size_t i = 0; i < len && at + i < b.size() && b[at + i]; ++i) s.push_back(char(b[at + i]));
    return s;
}

// An md3's surfaces by name, each with its first shader's name: Assimp keeps
// only the shader's file name, the game needs its path.
std::map<std::string, std::string> md3Shaders(const std::vector<uint8_t>& b) {
    std::map<std::string, std::string> out;
    int32_t surfaces = 0, offset = 0;
    if (b.size() < 108 || std::memcmp(b.data(), "IDP3", 4) != 0) return out;
    if (!readAt(b, 84, surfaces) || !readAt(b, 100, offset)) return out;
    size_t at = size_t(std::max(0, offset));
    for (int32_t s = 0; s < surfaces && s < 4096; ++s) {
        int32_t shaders = 0, ofsShaders = 0, ofsEnd = 0;
        if (!readAt(b, at + 76, shaders) || !readAt(b, at + 92, ofsShaders) || !readAt(b, at + 104, ofsEnd)) break;
        std::string name = fixedString(b, at + 4, 64);
        if (shaders > 0 && ofsShaders > 0) out[name] = fixedString(b, at + size_t(ofsShaders), 64);
        if (ofsEnd <= 0) break;
        at += size_t(ofsEnd);
    }
    return out;
}

std::string withoutExtension(std::string p) {
    auto dot = p.find_last_of('.');
    if (dot != std::string::npos && p.find('/', dot) == std::string::npos) p.resize(dot);
    return p;
}

// Assimp's reading of the file, triangles grouped by shader.
Model importWithAssimp(const std::vector<uint8_t>& bytes, const std::string& path, const std::string& ext) {
    Assimp::Importer importer;
    // Keep every vertex and the file's own frame; only polygons become triangles.
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                       aiProcess_Triangulate | aiProcess_SortByPType, ext.c_str());
    if (!scene || !scene->mRootNode)
        throw ModelError(path + ": not a model this tool reads (" + importer.GetErrorString() + ")");
    const std::map<std::string, std::string> md3 = ext == "md3" ? md3Shaders(bytes) : std::map<std::string, std::string>{};

    auto shaderOf = [&](const aiMesh* mesh) {
        const aiMaterial* mat = scene->mMaterials[mesh->mMaterialIndex];
        aiString name;
        mat->Get(AI_MATKEY_NAME, name);
        std::string n = name.C_Str();
        if (ext == "md3") {
            // Assimp names an md3 surface's material MD3_[skin][surface].
            auto open = n.rfind('['), close = n.rfind(']');
            std::string surface = open != std::string::npos && close > open ? n.substr(open + 1, close - open - 1) : "";
            auto it = md3.find(surface);
            if (it != md3.end()) return withoutExtension(it->second);
        }
        if (ext == "obj") return n == AI_DEFAULT_MATERIAL_NAME ? std::string() : n;
        aiString tex;
        if (mat->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS && tex.length > 0)
            return withoutExtension(tex.C_Str());
        return n == AI_DEFAULT_MATERIAL_NAME ? std::string() : n;
    };

    Model model;
    std::map<std::string, size_t> byShader;
    // Node transforms below the root; the root's own transform is the
    // importer's change of axes (md3: z up to y up), which Quake does not want.
    auto visit = [&](auto& self, const aiNode* node, const aiMatrix4x4& parent, bool root) -> void {
        const aiMatrix4x4 xf = root ? parent : parent * node->mTransformation;
        aiMatrix3x3 normalXf(xf);
        normalXf.Inverse().Transpose();
        for (unsigned m = 0; m < node->mNumMeshes; ++m) {
            const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
            if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
            std::string shader = shaderOf(mesh);
            auto [it, fresh] = byShader.emplace(shader, model.surfaces.size());
            if (fresh) {
                model.surfaces.emplace_back();
                model.surfaces.back().material = shader;
            }
            ModelSurface& s = model.surfaces[it->second];
            const uint32_t base = uint32_t(s.verts.size());
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
                ModelVertex mv;
                aiVector3D p = xf * mesh->mVertices[v];
                mv.xyz = glm::vec3(p.x, p.y, p.z);
                if (mesh->HasNormals()) {
                    aiVector3D n = normalXf * mesh->mNormals[v];
                    mv.normal = glm::vec3(n.x, n.y, n.z);
                }
                if (mesh->HasTextureCoords(0)) mv.st = glm::vec2(mesh->mTextureCoords[0][v].x, 1.0f - mesh->mTextureCoords[0][v].y);
                s.verts.push_back(mv);
            }
            for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
                const aiFace& face = mesh->mFaces[f];
                if (face.mNumIndices != 3) continue;
                for (int k = 0; k < 3; ++k) s.indexes.push_back(base + face.mIndices[k]);
            }
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c) self(self, node->mChildren[c], xf, false);
    };
    visit(visit, scene->mRootNode, aiMatrix4x4(), true);
    size_t triangles = 0;
    for (const ModelSurface& s : model.surfaces) triangles += s.indexes.size() / 3;
    if (triangles == 0) throw ModelError(path + ": no triangles");
    return model;
}

}  // namespace

Model loadModel(const std::vector<uint8_t>& bytes, const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (bytes.empty()) throw ModelError(path + ": empty file");
    // A damaged md3 is refused with what is wrong with it; whatever else the
    // importer trips over, it does so in a child process.
    if (ext == "md3")
        if (std::string problem = md3Problem(bytes); !problem.empty())
            throw ModelError(path + ": not a sound md3: " + problem);
    return importIsolated(path, [&] { return importWithAssimp(bytes, path, ext); });
}

}  // namespace q3
