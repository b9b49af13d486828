// One fuzz harness: a reader handed arbitrary bytes. The same source builds
// two ways: with clang's libFuzzer (scripts/fuzz.sh, -DQ3L_FUZZ=ON), which
// calls the entry point with mutated inputs, and with replay_main.cpp, which
// feeds it the files of a folder (tests/fuzz_regressions, the seed corpora)
// as a unit test. A harness accepts or refuses its input; it must never
// crash, leak or read out of bounds, whatever the bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace q3fuzz {

// The input split as a harness needs it: a selector byte, then the rest.
struct Input {
    const uint8_t* data;
    size_t size;
    uint8_t takeByte() {
        if (size == 0) return 0;
        --size;
        return *data++;
    }
    std::vector<uint8_t> rest() const { return {data, data + size}; }
    std::string text() const { return {reinterpret_cast<const char*>(data), size}; }
};

// A private scratch folder for harnesses whose reader takes paths, emptied
// on each call (one per process: libFuzzer runs inputs one at a time).
std::filesystem::path scratchDir();
void writeFile(const std::filesystem::path& p, const std::vector<uint8_t>& bytes);

}  // namespace q3fuzz
