#include "fuzz/fuzz_target.h"

#include <fstream>
#include <system_error>
#include <unistd.h>

namespace q3fuzz {

std::filesystem::path scratchDir() {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        auto base = std::filesystem::temp_directory_path(ec);
        if (ec) base = "/tmp";
        return base / ("q3fuzz-" + std::to_string(::getpid()));
    }();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    std::filesystem::create_directories(dir, ec);
    return dir;
}

void writeFile(const std::filesystem::path& p, const std::vector<uint8_t>& bytes) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

}  // namespace q3fuzz
