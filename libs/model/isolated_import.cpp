#include "model/isolated_import.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <poll.h>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace q3 {

namespace {

template <class T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
bool take(const std::string& in, size_t& at, T& v) {
    if (at + sizeof(T) > in.size()) return false;
    std::memcpy(&v, in.data() + at, sizeof(T));
    at += sizeof(T);
    return true;
}

template <class T>
bool takeArray(const std::string& in, size_t& at, std::vector<T>& v) {
    uint64_t n = 0;
    if (!take(in, at, n) || n > (in.size() - at) / sizeof(T)) return false;
    v.resize(size_t(n));
    if (n) std::memcpy(v.data(), in.data() + at, size_t(n) * sizeof(T));
    at += size_t(n) * sizeof(T);
    return true;
}

void writeAll(int fd, const std::string& s) {
    size_t at = 0;
    while (at < s.size()) {
        ssize_t w = ::write(fd, s.data() + at, s.size() - at);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return;
        at += size_t(w);
    }
}

// Everything the child writes, until it closes the pipe or `seconds` pass
// (false then: the child is stuck without using CPU, say on a lock).
bool readAll(int fd, unsigned seconds, std::string& s) {
    char buf[1 << 16];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return false;
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, int(std::min<long long>(left.count(), 1000)));
        if (ready < 0 && errno == EINTR) continue;
        if (ready < 0) return true;
        if (ready == 0) continue;
        ssize_t r = ::read(fd, buf, sizeof buf);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) return true;
        s.append(buf, size_t(r));
    }
}

// The process's address space now (ASan's shadow makes it terabytes; a
// limit below that would refuse every allocation).
unsigned long long addressSpaceNow() {
    unsigned long long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
        std::fclose(f);
    }
    return pages * (unsigned long long)sysconf(_SC_PAGE_SIZE);
}

// In the child: the default action for the signals a crash raises (no
// sanitizer or fuzzer report from a library's fault), limits, then the import.
[[noreturn]] void runChild(int fd, const std::string& path, const std::function<Model()>& import,
                           const IsolationLimits& limits) {
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU}) std::signal(sig, SIG_DFL);
    rlimit cpu{limits.seconds, limits.seconds + 1};
    setrlimit(RLIMIT_CPU, &cpu);
    // The child may grow by limits.addressSpace beyond what it inherited.
    rlimit as{};
    const unsigned long long cap = addressSpaceNow() + limits.addressSpace;
    if (getrlimit(RLIMIT_AS, &as) == 0 && (as.rlim_cur == RLIM_INFINITY || as.rlim_cur > cap)) {
        as.rlim_cur = cap;
        setrlimit(RLIMIT_AS, &as);
    }
    std::string out(1, 'M');
    try {
        out += serializeModel(import());
    } catch (const std::bad_alloc&) {
        out.assign(1, 'E');
        out += path;
        out += ": the model importer ran out of memory on it: refused";
    } catch (const std::exception& e) {
        out.assign(1, 'E');
        out += e.what();
    }
    writeAll(fd, out);
    ::close(fd);
    ::_exit(0);
}

// In a sanitizer build an ASan or UBSan report in the child (exit 1) is a
// defect of this project's code run there, not a damaged file: stop.
void checkSanitizerExit(int status) {
#ifdef Q3L_SANITIZED_BUILD
    if (WIFEXITED(status) && WEXITSTATUS(status) == 1) {
        std::fprintf(stderr, "model import child: sanitizer report (above); stopping\n");
        std::abort();
    }
#else
    (void)status;
#endif
}

}  // namespace

std::string serializeModel(const Model& m) {
    std::string out;
    put(out, uint64_t(m.surfaces.size()));
    for (const ModelSurface& s : m.surfaces) {
        put(out, uint64_t(s.material.size()));
        out += s.material;
        put(out, uint64_t(s.verts.size()));
        out.append(reinterpret_cast<const char*>(s.verts.data()), s.verts.size() * sizeof(ModelVertex));
        put(out, uint64_t(s.indexes.size()));
        out.append(reinterpret_cast<const char*>(s.indexes.data()), s.indexes.size() * sizeof(uint32_t));
    }
    return out;
}

Model deserializeModel(const std::string& in) {
    Model m;
    size_t at = 0;
    uint64_t n = 0;
    if (!take(in, at, n) || n > in.size()) throw ModelError("model import: truncated result");
    m.surfaces.resize(size_t(n));
    for (ModelSurface& s : m.surfaces) {
        std::vector<char> name;
        if (!takeArray(in, at, name) || !takeArray(in, at, s.verts) || !takeArray(in, at, s.indexes))
            throw ModelError("model import: truncated result");
        s.material.assign(name.begin(), name.end());
    }
    return m;
}

Model importIsolated(const std::string& path, const std::function<Model()>& import, const IsolationLimits& limits) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw ModelError(path + ": cannot start the model importer (" + std::strerror(errno) + ")");
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw ModelError(path + ": cannot start the model importer (" + std::strerror(errno) + ")");
    }
    if (pid == 0) {
        // Only the pipe's write end stays open in the child.
        ::close(fds[0]);
        if (fds[1] > 3) ::close_range(3, unsigned(fds[1]) - 1, 0);
        ::close_range(unsigned(fds[1]) + 1, ~0u, 0);
        runChild(fds[1], path, import, limits);
    }
    ::close(fds[1]);
    std::string out;
    const bool finished = readAll(fds[0], limits.seconds * 2 + 5, out);
    ::close(fds[0]);
    if (!finished) ::kill(pid, SIGKILL);
    int status = 0;
    pid_t waited = -1;
    while ((waited = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
    }
    if (waited != pid) throw ModelError(path + ": the model importer's process was lost: refused");
    checkSanitizerExit(status);
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        if (sig == SIGXCPU || sig == SIGKILL)
            throw ModelError(path + ": the model importer did not finish within " + std::to_string(limits.seconds) +
                             " s on it: refused");
        throw ModelError(path + ": the model importer crashed on it (" + strsignal(sig) + "): a damaged file, refused");
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || out.empty())
        throw ModelError(path + ": the model importer failed on it (exit " +
                         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "): refused");
    if (out[0] == 'E') throw ModelError(out.substr(1));
    return deserializeModel(out.substr(1));
}

}  // namespace q3
