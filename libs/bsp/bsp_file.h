// Reading, writing and validating BSP files: IBSP 46 and 47, RBSP 1, FBSP 1.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

// Every malformed-input problem is reported with this type. The message
// names the file, and where it applies the lump and the record.
class BspError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parses a whole file image. `name` is used in messages only.
// Throws BspError on structural problems (magic, version, lump bounds,
// record sizes) and then on the first semantic problem validateBsp finds.
// With `validate` false only the structure is checked (for -force and for
// tools that report every problem themselves).
Bsp parseBsp(const std::vector<uint8_t>& bytes, const std::string& name, bool validate = true);
Bsp readBspFile(const std::filesystem::path& path);

// Serialises a BSP. When the lumps keep the lengths they were read with, the
// original layout (order, gaps) is reproduced, so unchanged input round trips
// byte for byte; otherwise lumps are written in the same order, 4-byte aligned.
std::vector<uint8_t> serializeBsp(const Bsp& bsp);

// Semantic checks: index ranges, surface vertex/index ranges, finite and sane
// coordinates. Errors make a BSP unusable; warnings are quirks that shipped
// q3map2 output really has (a fog number with no fog lump, NaN texture
// coordinates on degenerate faces) which engines tolerate, so the light
// stage tolerates them too. At most `maxMessages` of each are kept;
// the counts are complete.
struct BspCheck {
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
    size_t errorCount = 0;
    size_t warningCount = 0;
};
BspCheck checkBsp(const Bsp& bsp, const std::string& name, size_t maxMessages = 20);
// The error messages of checkBsp.
std::vector<std::string> validateBsp(const Bsp& bsp, const std::string& name,
                                     size_t maxErrors = 20);

// Largest coordinate magnitude accepted in planes, vertices and models.
inline constexpr float kMaxWorldCoord = 1.0e6f;

}  // namespace q3
