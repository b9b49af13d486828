#include "bsp/srf_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/strings.h"
#include "common/tokenizer.h"

namespace q3 {

namespace {
constexpr long long kMaxSrfSurfaces = 1 << 20;
}  // namespace

namespace {

bool readVector(Tokenizer& tok, Vec3f& out) {
    std::string t;
    if (!tok.nextOnLine(t) || t != "(") return false;
    for (int i = 0; i < 3; ++i) {
        if (!tok.nextOnLine(t)) return false;
        auto v = parseNumber(t);
        if (!v) return false;
        out[i] = float(*v);
    }
    return tok.nextOnLine(t) && t == ")";
}

}  // namespace

SurfaceExtras parseSrf(const std::string& text, const std::string& source, Log& log) {
    SurfaceExtras out;
    Tokenizer tok(text);
    std::string t;
    while (tok.next(t)) {
        SurfaceExtra* se = nullptr;
        if (iequals(t, "default")) {
            se = &out.defaults;
        } else {
            auto n = parseInteger(t);
            // No BSP has more drawn surfaces than this (q3map2's own limit is 131,072).
            if (!n || *n < 0 || *n >= kMaxSrfSurfaces) {
                log.warning(format("%s:%d: \"%s\" is not a surface number; skipping the block",
                                   source.c_str(), tok.line(), t.c_str()));
                if (tok.next(t) && t == "{") tok.skipBlock();
                continue;
            }
            if (size_t(*n) >= out.surfaces.size()) out.surfaces.resize(size_t(*n) + 1, out.defaults);
            se = &out.surfaces[size_t(*n)];
        }
        if (!tok.next(t) || t != "{") {
            log.warning(format("%s:%d: expected '{'", source.c_str(), tok.line()));
            continue;
        }
        while (tok.next(t) && t != "}") {
            std::string v;
            int line = tok.line();
            auto bad = [&](const char* what) {
                log.warning(format("%s:%d: bad %s value", source.c_str(), line, what));
            };
            if (iequals(t, "shader")) {
                // A shader name is one word: a quoted value with white space,
                // quotes, braces, parentheses or a comment opener in it is not
                // one (and would not write back).
                auto word = [](const std::string& s) {
                    for (unsigned char c : s)
                        if (c <= ' ' || c == '"' || c == '{' || c == '}' || c == '(' || c == ')' || c == 127)
                            return false;
                    return s.find("//") == std::string::npos && s.find("/*") == std::string::npos;
                };
                if (tok.nextOnLine(v)) {
                    if (word(v))
                        se->shader = v;
                    else
                        bad("shader");
                }
            } else if (iequals(t, "parent") || iequals(t, "entity") || iequals(t, "castShadows") ||
                       iequals(t, "receiveShadows") || iequals(t, "sampleSize")) {
                auto n = tok.nextOnLine(v) ? parseInteger(v) : std::nullopt;
                if (!n) {
                    bad(t.c_str());
                } else if (iequals(t, "parent")) {
                    se->parentSurface = int(*n);
                } else if (iequals(t, "entity")) {
                    se->entity = int(*n);
                } else if (iequals(t, "castShadows")) {
                    se->castShadows = int(*n);
                } else if (iequals(t, "receiveShadows")) {
                    se->receiveShadows = int(*n);
                } else {
                    se->sampleSize = int(*n);
                }
            } else if (iequals(t, "longestCurve")) {
                auto n = tok.nextOnLine(v) ? parseNumber(v) : std::nullopt;
                if (n) se->longestCurve = float(*n);
                else bad("longestCurve");
            } else if (iequals(t, "lightmapAxis")) {
                if (!readVector(tok, se->lightmapAxis)) bad("lightmapAxis");
            } else if (iequals(t, "ambientColor")) {
                if (!readVector(tok, se->ambientColor)) bad("ambientColor");
            }
            tok.skipRestOfLine();
        }
    }
    return out;
}

std::string formatSrf(const SurfaceExtras& extras, const std::string& comment) {
    std::string out = "// " + comment + "\n\n";
    auto vec = [](const Vec3f& v) { return format("( %g %g %g )", v.x, v.y, v.z); };
    auto block = [&](const std::string& name, const SurfaceExtra& e, const SurfaceExtra* base) {
        out += name;
        if (e.type >= 0) {
            static const char* const kinds[] = {"bad", "planar", "patch", "triangles", "flare", "foliage"};
            out += format(" // %s V: %d I: %d%s", e.type <= 5 ? kinds[e.type] : "unknown", e.vertexCount, e.indexCount,
                          e.planar ? " planar" : "");
        }
        out += "\n{\n";
        if (!e.shader.empty()) out += "\tshader " + e.shader + "\n";
        auto differs = [&](auto SurfaceExtra::*m) { return !base || !(e.*m == base->*m); };
        auto vdiffers = [&](Vec3f SurfaceExtra::*m) {
            const Vec3f& a = e.*m;
            return !base || a.x != (base->*m).x || a.y != (base->*m).y || a.z != (base->*m).z;
        };
        if (e.parentSurface >= 0 && differs(&SurfaceExtra::parentSurface))
            out += format("\tparent %d\n", e.parentSurface);
        if (differs(&SurfaceExtra::entity)) out += format("\tentity %d\n", e.entity);
        if (differs(&SurfaceExtra::castShadows)) out += format("\tcastShadows %d\n", e.castShadows);
        if (differs(&SurfaceExtra::receiveShadows)) out += format("\treceiveShadows %d\n", e.receiveShadows);
        if (differs(&SurfaceExtra::sampleSize)) out += format("\tsampleSize %d\n", e.sampleSize);
        if (differs(&SurfaceExtra::longestCurve)) out += format("\tlongestCurve %g\n", e.longestCurve);
        if (vdiffers(&SurfaceExtra::lightmapAxis)) out += "\tlightmapAxis " + vec(e.lightmapAxis) + "\n";
        if (vdiffers(&SurfaceExtra::ambientColor)) out += "\tambientColor " + vec(e.ambientColor) + "\n";
        out += "}\n\n";
    };
    block("default", extras.defaults, nullptr);
    for (size_t i = 0; i < extras.surfaces.size(); ++i) block(std::to_string(i), extras.surfaces[i], &extras.defaults);
    return out;
}

Vec3f srfPlaneAxis(const Vec3f& n) {
    float ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    if (ax == 0 && ay == 0 && az == 0) return {0, 0, 0};
    const float e = 0.0001f;
    if (az > ax - e && az > ay - e) return {0, 0, n.z > 0 ? 1.0f : -1.0f};
    if (ax > ay - e && ax > az - e) return {n.x > 0 ? 1.0f : -1.0f, 0, 0};
    return {0, n.y > 0 ? 1.0f : -1.0f, 0};
}

Vec3f srfCurvedPatchAxis(const BspDrawVert* verts, size_t count) {
    static const Vec3f axes[6] = {{0, 0, -1}, {0, 0, 1}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}};
    for (const Vec3f& a : axes) {
        bool all = true;
        for (size_t i = 0; i < count && all; ++i)
            if (verts[i].normal.x * a.x + verts[i].normal.y * a.y + verts[i].normal.z * a.z < 0.25f) all = false;
        if (all) return a;
    }
    return {0, 0, 0};
}

std::optional<SurfaceExtras> readSrfFile(const std::filesystem::path& path, Log& log) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::stringstream ss;
    ss << in.rdbuf();
    return parseSrf(ss.str(), path.string(), log);
}

}  // namespace q3
