#include "light_cache.h"

#include <cstring>
#include <fstream>

#include "common/stable_hash.h"

namespace q3 {

namespace {

constexpr char kMagic[8] = {'Q', '3', 'L', 'C', 'A', 'C', 'H', 'E'};

void put(std::vector<uint8_t>& out, const void* p, size_t n) {
    if (n == 0) return;
    const size_t at = out.size();
    out.resize(at + n);
    std::memcpy(out.data() + at, p, n);
}
template <class T>
void put(std::vector<uint8_t>& out, T v) {
    put(out, &v, sizeof v);
}

class Reader {
public:
    explicit Reader(const std::vector<uint8_t>& b, size_t end) : b_(b), end_(end) {}
    template <class T>
    bool get(T& v) {
        if (end_ - at_ < sizeof v) return false;
        std::memcpy(&v, b_.data() + at_, sizeof v);
        at_ += sizeof v;
        return true;
    }
    bool floats(std::vector<float>& v, uint64_t n) {
        if (n > (end_ - at_) / sizeof(float)) return false;
        v.resize(size_t(n));
        if (n > 0) std::memcpy(v.data(), b_.data() + at_, size_t(n) * sizeof(float));
        at_ += size_t(n) * sizeof(float);
        return true;
    }
    bool done() const { return at_ == end_; }

private:
    const std::vector<uint8_t>& b_;
    size_t end_, at_ = 0;
};

}  // namespace

std::optional<LightCache> LightCache::read(const std::filesystem::path& path, uint64_t build, uint64_t inputs,
                                           std::string& why) {
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        why = "no cache yet";
        return std::nullopt;
    }
    f.seekg(0, std::ios::end);
    const std::streamoff length = f.tellg();
    f.seekg(0, std::ios::beg);
    std::vector<uint8_t> b(length > 0 ? size_t(length) : 0);
    if (!b.empty() && !f.read(reinterpret_cast<char*>(b.data()), std::streamsize(b.size()))) {
        why = "could not be read";
        return std::nullopt;
    }
    if (b.size() < sizeof kMagic + 8 || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0) {
        why = "not a light cache";
        return std::nullopt;
    }
    uint64_t sum;
    std::memcpy(&sum, b.data() + b.size() - 8, 8);
    if (StableHash().bytes(b.data(), b.size() - 8).get() != sum) {
        why = "truncated or corrupt (its checksum does not match)";
        return std::nullopt;
    }
    Reader r(b, b.size() - 8);
    char magic[8];
    uint32_t version = 0, reserved = 0;
    uint64_t fileBuild = 0, fileInputs = 0, count = 0;
    if (!r.get(magic) || !r.get(version) || !r.get(reserved) || !r.get(fileBuild) || !r.get(fileInputs) ||
        !r.get(count)) {
        why = "truncated";
        return std::nullopt;
    }
    if (version != kFormatVersion) {
        why = "written in another format version";
        return std::nullopt;
    }
    if (fileBuild != build) {
        why = "written by another build of the light stage";
        return std::nullopt;
    }
    if (fileInputs != inputs) {
        why = "made for other geometry, shaders, game files or options";
        return std::nullopt;
    }
    LightCache c(build, inputs);
    for (uint64_t i = 0; i < count; ++i) {
        CacheEntry e;
        uint32_t kind = 0, pad = 0;
        uint64_t n = 0;
        if (!r.get(e.key) || !r.get(kind) || !r.get(e.index) || !r.get(e.width) || !r.get(e.height) ||
            !r.get(e.parts) || !r.get(pad) || !r.get(n) || !r.floats(e.data, n)) {
            why = "truncated";
            return std::nullopt;
        }
        e.kind = CachedWork(kind);
        c.add(std::move(e));
    }
    if (!r.done()) {
        why = "corrupt (bytes after its last entry)";
        return std::nullopt;
    }
    return c;
}

std::vector<uint8_t> LightCache::bytes() const {
    std::vector<uint8_t> out;
    size_t size = 64;
    for (const auto& [where, e] : entries_) size += 48 + e.data.size() * sizeof(float);
    out.reserve(size);
    put(out, kMagic, sizeof kMagic);
    put(out, kFormatVersion);
    put(out, uint32_t(0));
    put(out, build_);
    put(out, inputs_);
    put(out, uint64_t(entries_.size()));
    for (const auto& [where, e] : entries_) {
        put(out, e.key);
        put(out, uint32_t(e.kind));
        put(out, e.index);
        put(out, e.width);
        put(out, e.height);
        put(out, e.parts);
        put(out, uint32_t(0));
        put(out, uint64_t(e.data.size()));
        put(out, e.data.data(), e.data.size() * sizeof(float));
    }
    put(out, StableHash().bytes(out.data(), out.size()).get());
    return out;
}

std::optional<CacheEntry> LightCache::take(CachedWork kind, uint32_t index, uint64_t key) {
    auto it = entries_.find({uint32_t(kind), index});
    if (it == entries_.end() || it->second.key != key) return std::nullopt;
    // The map's node stays (it is not erased), so other threads' lookups
    // see a stable tree; only this piece's data moves.
    CacheEntry e = std::move(it->second);
    it->second.key = ~e.key;
    return e;
}

void LightCache::add(CacheEntry e) {
    const std::pair<uint32_t, uint32_t> where{uint32_t(e.kind), e.index};
    entries_[where] = std::move(e);
}

uint64_t buildIdentity() {
    std::ifstream f("/proc/self/exe", std::ios::binary);
    StableHash h;
    h.text(__DATE__ " " __TIME__);
    if (f) {
        std::vector<char> chunk(1 << 16);
        while (f.read(chunk.data(), std::streamsize(chunk.size())) || f.gcount() > 0) {
            h.bytes(chunk.data(), size_t(f.gcount()));
            if (!f) break;
        }
    }
    return h.get();
}

}  // namespace q3
