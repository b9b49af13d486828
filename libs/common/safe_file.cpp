#include "common/safe_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "common/strings.h"

namespace fs = std::filesystem;

namespace q3 {

namespace {

fs::path tempPathFor(const fs::path& dest) {
    return dest.parent_path() / (dest.filename().string() + format(".%d.tmp", int(getpid())));
}

// The file a write to `dest` lands in: the final target of a symbolic link
// (which may not exist yet), else `dest`.
fs::path realDestination(const fs::path& dest) {
    std::error_code ec;
    fs::path p = dest;
    for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {
        fs::path target = fs::read_symlink(p, ec);
        if (ec) break;
        p = target.is_absolute() ? target : p.parent_path() / target;
    }
    return p.lexically_normal();
}

void writeTemp(const fs::path& temp, const fs::path& dest, const std::vector<uint8_t>& bytes,
               const WriteFaults& faults) {
    int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
        throw WriteError(format("%s: cannot create temporary file %s: %s", dest.string().c_str(),
                                temp.string().c_str(), std::strerror(errno)));
    // A replaced file keeps its mode, owner and group.
    struct stat old {};
    if (::stat(dest.c_str(), &old) == 0) {
        ::fchmod(fd, old.st_mode & 07777);
        if (::fchown(fd, old.st_uid, old.st_gid) != 0) {
            // Not permitted to give the file away: it is ours, as any new file.
        }
    }
    const size_t chunk = 1 << 16;
    size_t done = 0;
    auto fail = [&](const char* what, int err) {
        ::close(fd);
        ::unlink(temp.c_str());
        throw WriteError(format("%s: %s failed after %zu of %zu bytes: %s (the existing file is "
                                "unchanged)",
                                dest.string().c_str(), what, done, bytes.size(), std::strerror(err)));
    };
    while (done < bytes.size()) {
        size_t n = std::min(chunk, bytes.size() - done);
        if (faults.failAfterBytes >= 0 && int64_t(done + n) > faults.failAfterBytes) fail("write", ENOSPC);
        ssize_t w = ::write(fd, bytes.data() + done, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            fail("write", errno);
        }
        done += size_t(w);
        if (faults.delayPerChunkMs > 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(faults.delayPerChunkMs));
    }
    if (::fsync(fd) != 0) fail("fsync", errno);
    if (::close(fd) != 0) {
        ::unlink(temp.c_str());
        throw WriteError(format("%s: closing the temporary file failed: %s", dest.string().c_str(),
                                std::strerror(errno)));
    }
}

}  // namespace

void writeFileAtomic(const fs::path& dest, const std::vector<uint8_t>& bytes, const WriteFaults& faults) {
    AtomicFileSet set(faults);
    set.add(dest, bytes);
    set.commit();
}

AtomicFileSet::~AtomicFileSet() {
    if (!committed_)
        for (const Pending& p : pending_) ::unlink(p.temp.c_str());
}

void checkWritable(const fs::path& destIn, bool replaceReadOnly) {
    fs::path dest = realDestination(destIn);
    std::error_code ec;
    fs::path dir = dest.parent_path().empty() ? fs::path(".") : dest.parent_path();
    // Up to the nearest folder that exists; a relative path ends at the
    // working folder ("sub/file" with no "sub" yet is checked in ".").
    while (!fs::exists(dir, ec) && dir.parent_path() != dir)
        dir = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
    if (!fs::is_directory(dir, ec))
        throw WriteError(format("%s: cannot be written: %s is not a folder", destIn.string().c_str(),
                                dir.string().c_str()));
    // A real probe: permissions, read-only mounts and ACLs all show.
    fs::path probe = dir / format(".q3map2-write-check.%d", int(getpid()));
    int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        throw WriteError(format("%s: cannot be written: the folder %s does not take new files (%s)",
                                destIn.string().c_str(), dir.string().c_str(), std::strerror(errno)));
    ::close(fd);
    ::unlink(probe.c_str());
    // Read-only by its mode (no write bit for anyone) or to this process.
    struct stat st {};
    bool readOnly = ::stat(dest.c_str(), &st) == 0 && ((st.st_mode & 0222) == 0 || ::access(dest.c_str(), W_OK) != 0);
    if (readOnly && !replaceReadOnly)
        throw WriteError(format("%s is read-only: not replaced (make it writable, or give -force to replace it)",
                                destIn.string().c_str()));
}

void AtomicFileSet::add(const fs::path& destIn, const std::vector<uint8_t>& bytes) {
    fs::path dest = realDestination(destIn);
    std::error_code ec;
    if (!dest.parent_path().empty() && !fs::exists(dest.parent_path(), ec)) {
        fs::create_directories(dest.parent_path(), ec);
        if (ec)
            throw WriteError(format("%s: cannot make the folder %s: %s", destIn.string().c_str(),
                                    dest.parent_path().string().c_str(), ec.message().c_str()));
    }
    fs::path temp = tempPathFor(dest);
    writeTemp(temp, dest, bytes, faults_);
    pending_.push_back({dest, temp});
}

void AtomicFileSet::commit() {
    for (const Pending& p : pending_) {
        if (::rename(p.temp.c_str(), p.dest.c_str()) != 0)
            throw WriteError(format("%s: renaming %s into place failed: %s", p.dest.string().c_str(),
                                    p.temp.string().c_str(), std::strerror(errno)));
    }
    // Make the renames durable.
    if (!pending_.empty()) {
        fs::path dir = pending_.front().dest.parent_path();
        int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
    }
    committed_ = true;
}

}  // namespace q3
