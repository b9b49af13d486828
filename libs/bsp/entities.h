// Entities: ordered key/value lists, parsed from a BSP entity lump or from the
// entity part of a .map file (brush and patch blocks are skipped).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/log.h"

namespace q3 {

struct Entity {
    std::vector<std::pair<std::string, std::string>> pairs;
    int brushCount = 0;  // only for .map input: brush and patch blocks seen

    // Keys compare case-insensitively, as in the engine; first match wins.
    const std::string* find(std::string_view key) const;
    std::string value(std::string_view key, std::string_view fallback = "") const;
    bool has(std::string_view key) const { return find(key) != nullptr; }
    std::optional<double> number(std::string_view key) const;
    // Parses "x y z"; nullopt when missing or malformed.
    std::optional<std::array<double, 3>> vector3(std::string_view key) const;
    void set(std::string_view key, std::string_view value);
    std::string classname() const { return value("classname"); }
};

// Parses entity text. Problems (unbalanced braces, missing values) become
// warnings naming `source` and the line; parsing goes on where it can.
std::vector<Entity> parseEntities(std::string_view text, const std::string& source, Log& log);

// q3map2's layout: {\n"key" "value"\n}\n per entity.
std::string unparseEntities(const std::vector<Entity>& entities);

}  // namespace q3
