#include "shaders/shader_parser.h"

#include <algorithm>

#include "common/strings.h"
#include "common/tokenizer.h"
#include "shaders/shader_directives.h"

namespace q3 {

namespace {

struct ParmName {
    const char* name;
    uint32_t flag;
};

const ParmName kParms[] = {
    {"sky", ParmSky},           {"nolightmap", ParmNoLightmap},   {"pointlight", ParmPointLight},
    {"trans", ParmTrans},       {"nodraw", ParmNoDraw},           {"nonsolid", ParmNonSolid},
    {"alphashadow", ParmAlphaShadow}, {"lightfilter", ParmLightFilter}, {"fog", ParmFog},
    {"water", ParmWater},       {"lava", ParmLava},               {"slime", ParmSlime},
    {"playerclip", ParmPlayerClip}, {"structural", ParmStructural}, {"detail", ParmDetail},
    {"areaportal", ParmAreaPortal}, {"hint", ParmHint},           {"origin", ParmOrigin},
    {"nodlight", ParmNoDlight}, {"noimpact", ParmNoImpact},       {"nomarks", ParmNoMarks},
    {"lightgrid", ParmLightGrid}, {"antiportal", ParmAntiPortal}, {"skip", ParmSkip},
    {"clusterportal", ParmClusterPortal}, {"donotenter", ParmDoNotEnter}, {"botclip", ParmBotClip},
    {"metalsteps", ParmMetalSteps}, {"fleshsteps", ParmFleshSteps}, {"nosteps", ParmNoSteps},
    {"slick", ParmSlick},       {"dust", ParmDust},
};

// Two readers of one script. q3map2's (whose light directives, surface
// parameters and stages the light stage follows) ignores every token after a
// directive's arguments or after a stage's closing brace up to the end of the
// line; the engine's (whose stages are what gets drawn) reads on. They see
// different shaders only in scripts with several stages or directives on a
// line, such as "}\r{" between two stages (a lone CR is not a line end).
enum class Dialect { Q3map2, Engine };

}  // namespace

std::string collectShaderText(std::string_view body) {
    // Braces on lines of their own, indented a tab per level; the other
    // tokens of one script line joined by a space, each new line indented.
    std::string out = "\n{";
    int depth = 1;
    int lastLine = -1;
    Tokenizer tok(body);
    std::string t;
    while (tok.next(t)) {
        if (t.empty()) continue;
        const bool brace = t == "{" || t == "}";
        if (t == "}") --depth;
        if (brace || tok.line() != lastLine) {
            out += '\n';
            out.append(size_t(std::max(0, depth)), '\t');
            lastLine = brace ? -1 : tok.line();
        } else {
            out += ' ';
        }
        out += t;
        if (t == "{") ++depth;
    }
    out += '\n';
    return out;
}

namespace {

class Parser {
public:
    Parser(const std::string& text, const std::string& file, const std::string& where, Log& log, Dialect dialect)
        : text_(text), tok_(text), file_(file), where_(where.empty() ? file : where), log_(log), dialect_(dialect) {}

    std::vector<ShaderInfo> run();

private:
    void warn(const std::string& msg) {
        log_.warning(format("%s:%d: %s", where_.c_str(), tok_.line(), msg.c_str()));
    }
    // Reads the rest of the line as arguments; with `stopAtBrace` only up to
    // an unquoted brace, which is left to be read next.
    std::vector<std::string> args(bool stopAtBrace) {
        std::vector<std::string> out;
        std::string t;
        for (Tokenizer::Mark m = tok_.mark(); tok_.nextOnLine(t); m = tok_.mark()) {
            if (stopAtBrace && !tok_.lastWasQuoted() && (t == "{" || t == "}")) {
                tok_.reset(m);
                break;
            }
            out.push_back(t);
        }
        return out;
    }
    // A stage keyword's arguments: both readers take a fixed number of
    // tokens after most keywords (the rest of the line after tcMod, animMap
    // and unknown ones), so "map $lightmap\r blendfunc filter" on one line is
    // two keywords.
    std::vector<std::string> stageArgs(const std::string& key);
    bool parseBody(ShaderInfo& si);  // after '{'; false when the text ended inside
    bool parseStage(ShaderInfo& si);
    void directive(ShaderInfo& si, const std::string& key);

    std::string_view text_;
    Tokenizer tok_;
    const std::string& file_;
    std::string where_;
    Log& log_;
    Dialect dialect_;
};

std::vector<ShaderInfo> Parser::run() {
    std::vector<ShaderInfo> out;
    std::string name;
    bool pending = false;  // `name` already holds the next shader name
    while (pending || tok_.next(name)) {
        pending = false;
        if (!tok_.lastWasQuoted() && (name == "{" || name == "}")) {
            warn(format("unexpected '%s' outside a shader; skipped", name.c_str()));
            if (name == "{") tok_.skipBlock();
            continue;
        }
        std::string brace;
        if (!tok_.next(brace)) {
            warn(format("shader \"%s\" has no body", name.c_str()));
            break;
        }
        if (brace != "{") {
            // Resynchronise: the unexpected token may be the next shader's name.
            warn(format("expected '{' after shader name \"%s\", found \"%s\"", name.c_str(),
                        brace.c_str()));
            name = brace;
            pending = brace != "}";
            continue;
        }
        ShaderInfo si;
        si.name = normalizeGamePath(name);
        si.file = file_;
        si.line = tok_.line();
        si.fromScript = true;
        const size_t bodyStart = tok_.mark().pos;
        bool complete = parseBody(si);
        if (dialect_ == Dialect::Q3map2 && complete)
            si.q3map2Text = collectShaderText(text_.substr(bodyStart, tok_.mark().pos - bodyStart));
        out.push_back(std::move(si));
        if (!complete) {
            warn(format("shader \"%s\" is not closed before the end of the file",
                        out.back().name.c_str()));
            break;
        }
    }
    return out;
}

bool Parser::parseBody(ShaderInfo& si) {
    std::string t;
    while (tok_.next(t)) {
        if (!tok_.lastWasQuoted() && t == "}") return true;
        if (!tok_.lastWasQuoted() && t == "{") {
            if (!parseStage(si)) return false;
            if (dialect_ == Dialect::Q3map2) tok_.skipRestOfLine();
            continue;
        }
        directive(si, toLower(t));
    }
    return false;
}

std::vector<std::string> Parser::stageArgs(const std::string& key) {
    constexpr size_t kRest = size_t(-1);
    std::vector<std::string> out;
    std::string t;
    // One token on this line that is not a brace, or none.
    auto take = [&]() {
        Tokenizer::Mark m = tok_.mark();
        if (!tok_.nextOnLine(t)) return false;
        if (!tok_.lastWasQuoted() && (t == "{" || t == "}")) {
            tok_.reset(m);
            return false;
        }
        out.push_back(t);
        return true;
    };
    size_t count = kRest;
    if (key == "detail" || key == "depthwrite") return out;
    if (key == "map" || key == "clampmap" || key == "videomap" || key == "alphafunc" || key == "depthfunc" ||
        key == "normalmap" || key == "bumpmap" || key == "stage") {
        count = 1;
    } else if (key == "blendfunc" || key == "rgbgen" || key == "alphagen" || key == "tcgen" || key == "texgen") {
        if (!take()) return out;
        const std::string first = toLower(out[0]);
        if (key == "blendfunc") count = first == "add" || first == "filter" || first == "blend" ? 1 : 2;
        else if (key == "tcgen" || key == "texgen") count = first == "vector" ? 11 : 1;  // vector ( x y z ) ( x y z )
        else if (first == "wave") count = 6;                                           // wave func base amp phase freq
        else if (first == "const") count = key == "rgbgen" ? 6 : 2;                    // const ( r g b ) | const a
        else if (first == "portal") count = 2;
        else count = 1;
    }
    while (out.size() < count && take()) {
    }
    return out;
}

bool Parser::parseStage(ShaderInfo& si) {
    ShaderStage st;
    std::string t;
    while (tok_.next(t)) {
        if (!tok_.lastWasQuoted() && t == "}") {
            si.stages.push_back(std::move(st));
            return true;
        }
        if (!tok_.lastWasQuoted() && t == "{") {
            warn("'{' inside a stage; skipping the nested block");
            tok_.skipBlock();
            continue;
        }
        std::string key = toLower(t);
        std::vector<std::string> a = stageArgs(key);
        if ((key == "map" || key == "clampmap") && !a.empty()) {
            if (st.map.empty()) {
                st.map = a[0];
                st.clampMap = key == "clampmap";
            }
            if (iequals(a[0], "$lightmap")) st.lightmapStage = true;
        } else if (key == "animmap" && a.size() >= 2) {
            if (st.map.empty()) st.map = a[1];
        } else if ((key == "normalmap" || key == "bumpmap") && !a.empty()) {
            st.map = a[0];
            st.normalMap = true;
        } else if (key == "stage" && !a.empty()) {
            if (iequals(a[0], "normalmap") || iequals(a[0], "bumpmap")) st.normalMap = true;
        } else if (key == "blendfunc") {
            st.blendFunc.clear();
            for (const auto& s : a) {
                if (!st.blendFunc.empty()) st.blendFunc += ' ';
                st.blendFunc += toLower(s);
            }
        } else if (key == "rgbgen") {
            st.rgbGen.clear();
            for (const auto& s : a) st.rgbGen.push_back(toLower(s));
        } else if (key == "alphafunc" && !a.empty()) {
            st.alphaFunc = toLower(a[0]);
        } else if (key == "tcgen" && !a.empty()) {
            st.tcGen = toLower(a[0]);
        }
    }
    si.stages.push_back(std::move(st));
    return false;
}

void Parser::directive(ShaderInfo& si, const std::string& key) {
    std::vector<std::string> a = args(dialect_ == Dialect::Engine);
    if (istartsWith(key, "q3map_") || istartsWith(key, "qer_")) si.keys.emplace(key, a);
    if (const ShaderDirective* d = findShaderDirective(key)) {
        const std::function<void(const std::string&)> warnHere = [this](const std::string& m) { warn(m); };
        d->apply(si, DirectiveArgs{a, key, warnHere});
    }
}

}  // namespace

uint32_t surfaceParmFlag(const std::string& name) {
    for (const ParmName& p : kParms)
        if (iequals(name, p.name)) return p.flag;
    return 0;
}

std::vector<std::string> ShaderInfo::colorImageCandidates() const {
    std::vector<std::string> out;
    auto add = [&](const std::string& p) {
        if (p.empty() || p[0] == '$' || p[0] == '*') return;
        std::string n = normalizeGamePath(p);
        for (const auto& o : out)
            if (o == n) return;
        out.push_back(n);
    };
    add(lightImage);
    add(implicitImage);
    add(editorImage);
    for (const ShaderStage& s : stages)
        if (!s.normalMap && !s.lightmapStage) add(s.map);
    add(name);
    return out;
}

std::string ShaderInfo::normalMapPath() const {
    if (!normalImage.empty()) return normalImage;
    for (const ShaderStage& s : stages)
        if (s.normalMap && !s.map.empty()) return normalizeGamePath(s.map);
    return {};
}

std::vector<ShaderInfo> parseShaderScript(const std::string& text, const std::string& file, Log& log,
                                          const std::string& where) {
    std::vector<ShaderInfo> shaders = Parser(text, file, where, log, Dialect::Q3map2).run();
    // The stages the engine draws, where its reading of the file gives the
    // same shaders; q3map2's otherwise.
    Log quiet(false, nullptr, nullptr);
    std::vector<ShaderInfo> drawn = Parser(text, file, where, quiet, Dialect::Engine).run();
    bool same = drawn.size() == shaders.size();
    for (size_t i = 0; same && i < shaders.size(); ++i) same = drawn[i].name == shaders[i].name;
    if (same)
        for (size_t i = 0; i < shaders.size(); ++i) shaders[i].stages = std::move(drawn[i].stages);
    return shaders;
}

}  // namespace q3
