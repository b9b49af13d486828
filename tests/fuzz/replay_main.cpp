// Replays fuzz inputs through a harness without libFuzzer: every regular
// file named on the command line, or found below a named folder, in sorted
// order. A crash ends the process (the test fails); otherwise it prints how
// many inputs ran and exits 0. A folder that does not exist counts as empty
// (a harness with no regressions yet); with no input at all it exits 1, so
// a test whose seeds went missing cannot pass silently.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "fuzz/fuzz_target.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        fs::path p = argv[i];
        if (fs::is_directory(p)) {
            for (const auto& e : fs::recursive_directory_iterator(p))
                if (e.is_regular_file()) files.push_back(e.path());
        } else if (fs::is_regular_file(p)) {
            files.push_back(p);
        } else if (fs::exists(p)) {
            std::fprintf(stderr, "%s: not a file or folder\n", argv[i]);
            return 1;
        }
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    }
    std::printf("%zu inputs replayed\n", files.size());
    return files.empty() ? 1 : 0;
}
