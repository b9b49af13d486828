#include "bsp/entities.h"

#include "common/strings.h"
#include "common/tokenizer.h"

namespace q3 {

const std::string* Entity::find(std::string_view key) const {
    for (const auto& kv : pairs)
        if (iequals(kv.first, key)) return &kv.second;
    return nullptr;
}

std::string Entity::value(std::string_view key, std::string_view fallback) const {
    const std::string* v = find(key);
    return v ? *v : std::string(fallback);
}

std::optional<double> Entity::number(std::string_view key) const {
    const std::string* v = find(key);
    if (!v) return std::nullopt;
    return parseNumber(*v);
}

std::optional<std::array<double, 3>> Entity::vector3(std::string_view key) const {
    const std::string* v = find(key);
    if (!v) return std::nullopt;
    auto parts = splitWhitespace(*v);
    if (parts.size() < 3) return std::nullopt;
    std::array<double, 3> out{};
    for (int i = 0; i < 3; ++i) {
        auto n = parseNumber(parts[size_t(i)]);
        if (!n) return std::nullopt;
        out[size_t(i)] = *n;
    }
    return out;
}

void Entity::set(std::string_view key, std::string_view value) {
    for (auto& kv : pairs)
        if (iequals(kv.first, key)) {
            kv.second = value;
            return;
        }
    pairs.emplace_back(std::string(key), std::string(value));
}

std::vector<Entity> parseEntities(std::string_view text, const std::string& source, Log& log) {
    std::vector<Entity> out;
    Tokenizer tok(text);
    std::string t;
    while (tok.next(t)) {
        if (t != "{" || tok.lastWasQuoted()) {
            log.warning(format("%s:%d: expected '{' to open an entity, found \"%s\"", source.c_str(),
                               tok.line(), t.c_str()));
            continue;
        }
        Entity e;
        bool closed = false;
        while (tok.next(t)) {
            if (!tok.lastWasQuoted() && t == "}") {
                closed = true;
                break;
            }
            if (!tok.lastWasQuoted() && t == "{") {
                // Brush or patch in a .map file.
                ++e.brushCount;
                tok.skipBlock();
                continue;
            }
            std::string key = t;
            int keyLine = tok.line();
            std::string val;
            if (!tok.next(val) || (!tok.lastWasQuoted() && (val == "}" || val == "{"))) {
                log.warning(format("%s:%d: key \"%s\" has no value", source.c_str(), keyLine,
                                   key.c_str()));
                if (val == "}") {
                    closed = true;
                    break;
                }
                if (val == "{") {
                    ++e.brushCount;
                    tok.skipBlock();
                }
                continue;
            }
            e.pairs.emplace_back(std::move(key), std::move(val));
        }
        if (!closed)
            log.warning(format("%s:%d: entity %zu is not closed with '}'", source.c_str(), tok.line(),
                               out.size()));
        out.push_back(std::move(e));
    }
    return out;
}

std::string unparseEntities(const std::vector<Entity>& entities) {
    std::string s;
    for (const Entity& e : entities) {
        s += "{\n";
        for (const auto& kv : e.pairs) s += "\"" + kv.first + "\" \"" + kv.second + "\"\n";
        s += "}\n";
    }
    return s;
}

}  // namespace q3
