#include "map/map_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "common/strings.h"
#include "common/tokenizer.h"

namespace q3 {

std::string MapEntity::value(const std::string& key) const {
    for (const auto& kv : keys)
        if (iequals(kv.first, key)) return kv.second;
    return {};
}

bool MapEntity::has(const std::string& key) const {
    for (const auto& kv : keys)
        if (iequals(kv.first, key)) return true;
    return false;
}

namespace {

class Parser {
public:
    Parser(const std::string& text, const std::string& source) : tok_(text), source_(source) {}

    MapFile run() {
        MapFile out;
        std::string t;
        while (tok_.next(t)) {
            if (t != "{") fail("expected '{' to start an entity, found \"" + t + "\"");
            out.entities.push_back(entity());
        }
        if (out.entities.empty()) fail("no entities");
        if (!iequals(out.entities.front().classname(), "worldspawn"))
            throw MapError(format("%s: the first entity is \"%s\", not worldspawn", source_.c_str(),
                                  out.entities.front().classname().c_str()));
        return out;
    }

private:
    [[noreturn]] void fail(const std::string& what) {
        throw MapError(format("%s:%d: %s", source_.c_str(), tok_.line(), what.c_str()));
    }
    std::string need(const char* what) {
        std::string t;
        if (!tok_.next(t)) fail(std::string("unexpected end of file, expected ") + what);
        return t;
    }
    void expect(const char* s) {
        std::string t = need(s);
        if (t != s) fail(format("expected \"%s\", found \"%s\"", s, t.c_str()));
    }
    double number(const char* what) {
        std::string t = need(what);
        auto v = parseNumber(t);
        if (!v || !std::isfinite(*v)) fail(format("expected a number (%s), found \"%s\"", what, t.c_str()));
        return *v;
    }
    glm::dvec3 point() {
        expect("(");
        glm::dvec3 p;
        for (int i = 0; i < 3; ++i) p[i] = number("coordinate");
        expect(")");
        return p;
    }

    MapEntity entity() {
        MapEntity e;
        e.line = tok_.line();
        for (;;) {
            std::string t = need("'}' closing the entity");
            if (t == "}") break;
            if (t == "{") {
                primitive(e);
                continue;
            }
            if (!tok_.lastWasQuoted()) fail("expected a quoted key, '{' or '}', found \"" + t + "\"");
            std::string v;
            if (!tok_.nextOnLine(v)) fail("key \"" + t + "\" has no value");
            e.keys.emplace_back(t, v);
        }
        return e;
    }

    void primitive(MapEntity& e) {
        int line = tok_.line();
        std::string t = need("a brush plane or patchDef2");
        if (t == "(") {
            MapBrush b;
            b.line = line;
            do {
                b.sides.push_back(side());
                t = need("'}' closing the brush");
            } while (t == "(");
            if (t != "}") fail("expected '(' or '}' in a brush, found \"" + t + "\"");
            e.brushes.push_back(std::move(b));
        } else if (iequals(t, "patchDef2")) {
            e.patches.push_back(patch(line));
        } else if (iequals(t, "brushDef") || iequals(t, "brushDef3") || iequals(t, "patchDef3")) {
            fail(t + " is not supported by this BSP stage: save the map in the classic Quake 3 brush "
                     "format (NetRadiant: brush primitives off)");
        } else {
            fail("expected a brush plane or patchDef2, found \"" + t + "\"");
        }
    }

    // A brush side; the "(" of its first point was read by the caller.
    MapBrushSide side() {
        MapBrushSide s;
        for (int i = 0; i < 3; ++i) {
            if (i > 0) expect("(");
            for (int k = 0; k < 3; ++k) s.points[size_t(i)][k] = number("plane point");
            expect(")");
        }
        std::string name = need("texture name");
        s.shader = "textures/" + name;
        s.shift[0] = number("x shift");
        s.shift[1] = number("y shift");
        s.rotate = number("rotation");
        s.scale[0] = number("x scale");
        s.scale[1] = number("y scale");
        int* extra[3] = {&s.contents, &s.flags, &s.value};
        std::string v;
        for (int* p : extra) {
            if (!tok_.nextOnLine(v)) break;
            auto n = parseInteger(v);
            if (!n) fail("expected an integer after the texture scale, found \"" + v + "\"");
            *p = int(*n);
        }
        tok_.skipRestOfLine();
        return s;
    }

    MapPatch patch(int line) {
        MapPatch p;
        p.line = line;
        expect("{");
        p.shader = "textures/" + need("patch texture");
        expect("(");
        double dims[5];
        for (double& d : dims) d = number("patch size");
        expect(")");
        auto size = [](double d) { return d >= 0 && d <= 1000 ? int(d) : -1; };  // no cast of an absurd double
        p.width = size(dims[0]);
        p.height = size(dims[1]);
        if (p.width < 3 || p.height < 3 || p.width % 2 == 0 || p.height % 2 == 0 || p.width > 65 || p.height > 65)
            fail(format("patch size %d x %d: each must be odd, 3..65", p.width, p.height));
        // The file lists columns of the grid: one "( ... )" line per column
        // index along the first size, each with `height` points.
        p.points.resize(size_t(p.width * p.height));
        expect("(");
        for (int c = 0; c < p.width; ++c) {
            expect("(");
            for (int r = 0; r < p.height; ++r) {
                expect("(");
                MapPatchPoint& q = p.points[size_t(r * p.width + c)];
                for (int k = 0; k < 3; ++k) q.xyz[k] = number("patch point");
                q.st[0] = number("patch s");
                q.st[1] = number("patch t");
                expect(")");
            }
            expect(")");
        }
        expect(")");
        expect("}");
        expect("}");
        return p;
    }

    Tokenizer tok_;
    std::string source_;
};

}  // namespace

MapFile parseMap(const std::string& text, const std::string& source) { return Parser(text, source).run(); }

MapFile readMapFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MapError(path.string() + ": cannot open the map file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseMap(ss.str(), path.string());
}

bool sidePlane(const MapBrushSide& side, glm::dvec3& normal, double& dist) {
    glm::dvec3 n = glm::cross(side.points[0] - side.points[1], side.points[2] - side.points[1]);
    double len = glm::length(n);
    if (!(len > 1e-9)) return false;
    normal = n / len;
    dist = glm::dot(normal, side.points[0]);
    return true;
}

}  // namespace q3
