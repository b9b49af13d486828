// The VFS over what a game folder may hold. Selector byte: even, the rest
// is one pk3 archive; odd, the rest describes a folder tree: records of
// [name length][name][size lo][size hi][bytes], names kept inside the
// scratch folder, any file may itself be a .pk3. The tree is mounted and
// every file it lists is read.
#include "fuzz/fuzz_target.h"

#include "vfs/vfs.h"

namespace {

std::string safeName(const uint8_t* p, size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i) {
        char c = char(p[i]);
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                  c == '/' || c == '.' || c == ' ' || c == '-';
        s.push_back(ok ? c : '_');
    }
    while (s.find("..") != std::string::npos) s.replace(s.find(".."), 2, "_.");
    while (!s.empty() && s.front() == '/') s.erase(s.begin());
    while (!s.empty() && s.back() == '/') s.pop_back();
    return s.empty() ? "x" : s;
}

void writeTree(q3fuzz::Input in, const std::filesystem::path& root) {
    for (int files = 0; in.size > 0 && files < 16; ++files) {
        size_t nameLen = in.takeByte() % 48;
        if (nameLen > in.size) return;
        std::string name = safeName(in.data, nameLen);
        in.data += nameLen;
        in.size -= nameLen;
        size_t len = in.takeByte();
        len |= size_t(in.takeByte()) << 8;
        len = std::min(len, in.size);
        std::error_code ec;
        std::filesystem::path p = root / name;
        if (std::filesystem::is_directory(p, ec)) continue;
        q3fuzz::writeFile(p, std::vector<uint8_t>(in.data, in.data + len));
        in.data += len;
        in.size -= len;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    q3fuzz::Input in{data, size};
    const bool tree = in.takeByte() & 1;
    const std::filesystem::path base = q3fuzz::scratchDir();
    if (tree)
        writeTree(in, base / "baseq3");
    else
        q3fuzz::writeFile(base / "baseq3" / "zz_fuzz.pk3", in.rest());
    q3::Log quiet(false, nullptr, nullptr);
    q3::VfsConfig config;
    config.basePaths = {base};
    config.gameDirs = {"baseq3"};
    q3::Vfs vfs = q3::Vfs::mount(config, quiet);
    size_t bytes = 0;
    for (const std::string& f : vfs.list("", "", true)) {
        if (auto b = vfs.read(f)) bytes += b->size();
        bytes += vfs.origin(f).size() + vfs.exists(f);
    }
    for (const std::string& f : vfs.list("scripts", ".shader")) bytes += f.size();
    return int(bytes & 0);
}
