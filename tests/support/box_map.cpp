#include "support/box_map.h"

#include <cstring>
#include <glm/geometric.hpp>
#include <map>

#include "bsp/bsp_file.h"
#include "image/tga_write.h"
#include "support/test_support.h"

namespace q3test {

using namespace q3;

namespace {

class Builder {
public:
    Bsp b;
    int shader(const std::string& name) {
        auto it = shaders_.find(name);
        if (it != shaders_.end()) return it->second;
        BspShader s{};
        std::strncpy(s.name, name.c_str(), sizeof(s.name) - 1);
        s.contentFlags = 1;
        b.shaders.push_back(s);
        return shaders_[name] = int(b.shaders.size() - 1);
    }
    int plane(glm::vec3 n, float d) {
        b.planes.push_back({{n.x, n.y, n.z}, d});
        return int(b.planes.size() - 1);
    }
    void brush(glm::vec3 mins, glm::vec3 maxs, const std::string& sh) {
        BspBrush br{int(b.brushSides.size()), 6, shader(sh)};
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec3 n(0);
            n[axis] = -1;
            b.brushSides.push_back({plane(n, -mins[axis]), br.shaderNum});
            n[axis] = 1;
            b.brushSides.push_back({plane(n, maxs[axis]), br.shaderNum});
        }
        b.brushes.push_back(br);
    }
    // A quad v0..v3 (any winding) facing `normal`.
    void quad(const glm::vec3 v[4], glm::vec3 normal, const std::string& sh) {
        BspSurface s{};
        s.shaderNum = shader(sh);
        s.fogNum = -1;
        s.surfaceType = SurfacePlanar;
        s.firstVert = int(b.drawVerts.size());
        s.numVerts = 4;
        s.firstIndex = int(b.drawIndexes.size());
        s.numIndexes = 6;
        s.lightmapNum = 0;
        s.lightmapVecs[2] = {normal.x, normal.y, normal.z};
        for (int i = 0; i < 4; ++i) {
            BspDrawVert dv{};
            dv.xyz = {v[i].x, v[i].y, v[i].z};
            dv.normal = {normal.x, normal.y, normal.z};
            // Planar texture projection, 64 units a repeat.
            int ax = std::fabs(normal.x) > 0.5f ? 0 : std::fabs(normal.y) > 0.5f ? 1 : 2;
            int sa = ax == 0 ? 1 : 0, ta = ax == 2 ? 1 : 2;
            dv.st[0] = v[i][sa] / 64.0f;
            dv.st[1] = v[i][ta] / 64.0f;
            for (int c = 0; c < 4; ++c) dv.color[c] = 255;
            b.drawVerts.push_back(dv);
        }
        glm::vec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
        if (glm::dot(n, normal) >= 0) b.drawIndexes.insert(b.drawIndexes.end(), {0, 1, 2, 0, 2, 3});
        else b.drawIndexes.insert(b.drawIndexes.end(), {0, 2, 1, 0, 3, 2});
        b.surfaces.push_back(s);
    }
    void polygon(const std::vector<glm::vec3>& v, glm::vec3 normal, const std::string& sh) {
        BspSurface s{};
        s.shaderNum = shader(sh);
        s.fogNum = -1;
        s.surfaceType = SurfacePlanar;
        s.firstVert = int(b.drawVerts.size());
        s.numVerts = int(v.size());
        s.firstIndex = int(b.drawIndexes.size());
        s.lightmapNum = 0;
        s.lightmapVecs[2] = {normal.x, normal.y, normal.z};
        for (const glm::vec3& p : v) {
            BspDrawVert dv{};
            dv.xyz = {p.x, p.y, p.z};
            dv.normal = {normal.x, normal.y, normal.z};
            dv.st[0] = p.x / 64.0f;
            dv.st[1] = p.y / 64.0f;
            for (int c = 0; c < 4; ++c) dv.color[c] = 255;
            b.drawVerts.push_back(dv);
        }
        bool flip = glm::dot(glm::cross(v[1] - v[0], v[2] - v[0]), normal) < 0;
        for (size_t i = 1; i + 1 < v.size(); ++i) {
            b.drawIndexes.push_back(0);
            b.drawIndexes.push_back(int32_t(flip ? i + 1 : i));
            b.drawIndexes.push_back(int32_t(flip ? i : i + 1));
        }
        s.numIndexes = int(b.drawIndexes.size()) - s.firstIndex;
        b.surfaces.push_back(s);
    }
    // Face `f` of an axis box (0..5: -x +x -y +y -z +z), facing `sign` along its axis.
    void boxFace(glm::vec3 mins, glm::vec3 maxs, int f, bool inward, const std::string& sh) {
        int axis = f / 2;
        bool maxSide = f % 2;
        float c = maxSide ? maxs[axis] : mins[axis];
        int u = (axis + 1) % 3, w = (axis + 2) % 3;
        glm::vec3 v[4];
        float us[4] = {mins[u], maxs[u], maxs[u], mins[u]}, ws[4] = {mins[w], mins[w], maxs[w], maxs[w]};
        for (int i = 0; i < 4; ++i) {
            v[i][axis] = c;
            v[i][u] = us[i];
            v[i][w] = ws[i];
        }
        glm::vec3 n(0);
        n[axis] = (maxSide ? 1.0f : -1.0f) * (inward ? -1.0f : 1.0f);
        quad(v, n, sh);
    }

private:
    std::map<std::string, int> shaders_;
};

}  // namespace

Bsp BoxMap::build() const {
    Builder bd;
    Bsp& b = bd.b;
    std::string ceiling = ceilingShader.empty() ? wallShader : ceilingShader;
    // Drawn surfaces: the room's inner faces, then the solids' faces, then quads.
    for (int f = 0; f < 6; ++f) bd.boxFace(mins, maxs, f, true, f == 5 ? ceiling : wallShader);
    for (const BoxSolid& s : solids)
        if (s.drawn)
            for (int f = 0; f < 6; ++f)
                if (f != s.skipFace) bd.boxFace(s.mins, s.maxs, f, false, s.shader);
    for (const Quad& q : quads) {
        glm::vec3 n = glm::normalize(glm::cross(q.v[1] - q.v[0], q.v[2] - q.v[0]));
        bd.quad(q.v, n, q.shader);
    }
    for (const Polygon& p : polygons) bd.polygon(p.v, p.normal, p.shader);
    // Brushes: six walls, then the solids.
    glm::vec3 om = mins - glm::vec3(wall), oM = maxs + glm::vec3(wall);
    for (int f = 0; f < 6; ++f) {
        int axis = f / 2;
        glm::vec3 bm = om, bM = oM;
        if (f % 2) bm[axis] = maxs[axis];
        else bM[axis] = mins[axis];
        bd.brush(bm, bM, f == 5 ? ceiling : wallShader);
    }
    for (const BoxSolid& s : solids) bd.brush(s.mins, s.maxs, s.shader);
    // Tree: one node per inner face; the back of each is solid (leaf 1), the
    // front of the last is the room (leaf 2).
    b.leafs.push_back({-1, -1, {0, 0, 0}, {0, 0, 0}, 0, 0, 0, 0});
    b.leafs.push_back({-1, -1, {int(om.x), int(om.y), int(om.z)}, {int(oM.x), int(oM.y), int(oM.z)}, 0, 0, 0, 0});
    BspLeaf room{0, 0, {int(mins.x), int(mins.y), int(mins.z)}, {int(maxs.x), int(maxs.y), int(maxs.z)}, 0, 0, 0, 0};
    room.numLeafSurfaces = int(b.surfaces.size());
    for (int i = 0; i < room.numLeafSurfaces; ++i) b.leafSurfaces.push_back(i);
    room.numLeafBrushes = int(b.brushes.size());
    for (int i = 0; i < room.numLeafBrushes; ++i) b.leafBrushes.push_back(i);
    b.leafs.push_back(room);
    // The solid leaf holds the walls and the structural solids, as a BSP
    // stage files brushes that fill opaque leaves.
    BspLeaf& solid = b.leafs[1];
    solid.firstLeafBrush = int(b.leafBrushes.size());
    for (int i = 0; i < 6; ++i) b.leafBrushes.push_back(i);
    for (size_t i = 0; i < solids.size(); ++i)
        if (solids[i].structural) b.leafBrushes.push_back(int32_t(6 + i));
    solid.numLeafBrushes = int(b.leafBrushes.size()) - solid.firstLeafBrush;
    for (int f = 0; f < 6; ++f) {
        int axis = f / 2;
        glm::vec3 n(0);
        n[axis] = f % 2 ? -1.0f : 1.0f;  // pointing into the room
        float d = f % 2 ? -maxs[axis] : mins[axis];
        BspNode node{bd.plane(n, d), {f < 5 ? f + 1 : -3, -2}, {int(om.x), int(om.y), int(om.z)},
                     {int(oM.x), int(oM.y), int(oM.z)}};
        b.nodes.push_back(node);
    }
    b.models.push_back({{om.x, om.y, om.z}, {oM.x, oM.y, oM.z}, 0, int(b.surfaces.size()), 0, int(b.brushes.size())});
    b.setEntityText("{\n\"classname\" \"worldspawn\"\n" + worldspawnKeys + "}\n" + entities);
    return b;
}

std::filesystem::path BoxMap::write(const std::filesystem::path& dir, const std::string& name) const {
    std::filesystem::path p = dir / "baseq3" / "maps" / (name + ".bsp");
    writeFile(p, serializeBsp(build()));
    return p;
}

size_t addRoomSurface(Bsp& b, const BspSurface& s) {
    b.surfaces.push_back(s);
    b.models[0].numSurfaces += 1;
    const size_t index = b.surfaces.size() - 1;
    for (BspLeaf& l : b.leafs)
        if (l.cluster >= 0) {
            b.leafSurfaces.push_back(int32_t(index));
            l.numLeafSurfaces += 1;
            break;
        }
    return index;
}

size_t addRoomTriangles(Bsp& b, int surfaceType, int lightmapNum, const std::vector<glm::vec3>& points,
                        const std::vector<glm::vec3>& normals, const std::vector<int32_t>& indexes) {
    BspSurface s{};
    s.shaderNum = b.surfaces[0].shaderNum;
    s.fogNum = -1;
    s.surfaceType = surfaceType;
    s.firstVert = int(b.drawVerts.size());
    s.firstIndex = int(b.drawIndexes.size());
    s.lightmapNum = lightmapNum;
    for (size_t k = 0; k < points.size(); ++k) {
        BspDrawVert dv{};
        const glm::vec3& n = normals[normals.size() == 1 ? 0 : k];
        dv.xyz = {points[k].x, points[k].y, points[k].z};
        dv.normal = {n.x, n.y, n.z};
        for (int c = 0; c < 4; ++c) dv.color[c] = 255;
        b.drawVerts.push_back(dv);
    }
    b.drawIndexes.insert(b.drawIndexes.end(), indexes.begin(), indexes.end());
    s.numVerts = int(points.size());
    s.numIndexes = int(indexes.size());
    return addRoomSurface(b, s);
}

std::filesystem::path writeMap(const std::filesystem::path& dir, const std::string& name, const Bsp& b) {
    std::filesystem::path p = dir / "baseq3" / "maps" / (name + ".bsp");
    writeFile(p, serializeBsp(b));
    return p;
}

void writeShaders(const std::filesystem::path& dir, const std::string& text) {
    writeFile(dir / "baseq3" / "scripts" / "test.shader", text);
}

BoxMap furnaceBox(const std::filesystem::path& dir, uint8_t grey) {
    writeFile(dir / "baseq3" / "textures" / "test" / "glow.tga", q3::encodeTga24(std::vector<uint8_t>(8 * 8 * 3, grey), 8, 8));
    writeShaders(dir, "textures/test/glow\n{\n\tq3map_surfacelight 100\n\tq3map_lightRGB 1 1 1\n"
                      "\tq3map_lightSubdivide 4096\n\tq3map_backsplash 0 0\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    BoxMap m;
    m.mins = {-256, -256, 0};
    m.maxs = {256, 256, 512};
    m.wallShader = "textures/test/glow";
    m.entities = "{\n\"classname\" \"info_player_deathmatch\"\n\"origin\" \"0 0 64\"\n}\n";
    return m;
}

}  // namespace q3test
