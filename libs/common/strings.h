// Small string helpers shared by the parsers (case-insensitive, path-like).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace q3 {

std::string toLower(std::string_view s);
bool iequals(std::string_view a, std::string_view b);
bool istartsWith(std::string_view s, std::string_view prefix);
bool iendsWith(std::string_view s, std::string_view suffix);

// Quake paths: forward slashes, lower case, no leading "./" or "/".
std::string normalizeGamePath(std::string_view path);
// "textures/base/wall.tga" -> "textures/base/wall"
std::string stripExtension(std::string_view path);
// "textures/base/wall.tga" -> ".tga" (lower case), "" when none.
std::string extensionOf(std::string_view path);

// The number at the start of `s` (strtod), nullopt when there is none or it
// is not finite.
std::optional<double> parseNumber(std::string_view s);
std::optional<long long> parseInteger(std::string_view s);
std::vector<std::string> splitWhitespace(std::string_view s);

// printf-style formatting into a std::string.
// Levenshtein distance, letters compared case-insensitively.
size_t editDistance(std::string_view a, std::string_view b);

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace q3
