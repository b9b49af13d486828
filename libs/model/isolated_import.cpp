#include "model/isolated_import.h"

#include <cerrno>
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

std::string readAll(int fd) {
    std::string s;
    char buf[1 << 16];
    for (;;) {
        ssize_t r = ::read(fd, buf, sizeof buf);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) return s;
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
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && (as.rlim_cur == RLIM_INFINITY || as.rlim_cur > limits.addressSpace) &&
        addressSpaceNow() < limits.addressSpace / 2) {
        as.rlim_cur = limits.addressSpace;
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
    if (::pipe(fds) != 0) throw ModelError(path + ": cannot start the model importer (" + std::strerror(errno) + ")");
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw ModelError(path + ": cannot start the model importer (" + std::strerror(errno) + ")");
    }
    if (pid == 0) {
        ::close(fds[0]);
        runChild(fds[1], path, import, limits);
    }
    ::close(fds[1]);
    const std::string out = readAll(fds[0]);
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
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
