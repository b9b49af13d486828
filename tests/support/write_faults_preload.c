/* Test-only LD_PRELOAD library: a disk that fills up, or is slow, under
 * one folder, for tests that run the q3map2 binary. The product has no test
 * hook of its own; this library stands between it and the C library.
 *
 *   Q3TEST_FAULT_DIR         only writes to files whose path starts with this
 *                            are touched (nothing happens without it)
 *   Q3TEST_FAIL_AFTER_BYTES  the disk is full once this many bytes have been
 *                            written to those files in all: the write that
 *                            crosses the line writes what fits, the next fails
 *                            with ENOSPC
 *   Q3TEST_WRITE_DELAY_MS    sleep after each write to those files
 *   Q3TEST_WRITE_STARTED     a file made at the first write to those files,
 *                            so a test knows a write is under way
 *
 * write, pwrite, writev and fwrite are interposed: write is what the
 * product's safe file writing calls, the others are there so a product that
 * wrote another way would still meet the same disk. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

static const char* faultDir;
static size_t faultDirLength;
static long long limit = -1; /* bytes; -1: no limit */
static long long used;
static long delayMs;
static const char* startedMarker;
static int started;

__attribute__((constructor)) static void readSettings(void) {
    const char* v;
    faultDir = getenv("Q3TEST_FAULT_DIR");
    if (faultDir && !*faultDir) faultDir = NULL;
    faultDirLength = faultDir ? strlen(faultDir) : 0;
    if ((v = getenv("Q3TEST_FAIL_AFTER_BYTES")) && *v) limit = atoll(v);
    if ((v = getenv("Q3TEST_WRITE_DELAY_MS")) && *v) delayMs = atol(v);
    if ((v = getenv("Q3TEST_WRITE_STARTED")) && *v) startedMarker = v;
}

/* The C library's own `name`, stored through `slot` (POSIX's way of turning
 * dlsym's object pointer into a function pointer). */
static void realFunction(const char* name, void* slot) {
    void* f = dlsym(RTLD_NEXT, name);
    if (!f) abort();
    memcpy(slot, &f, sizeof f);
}

/* Whether `fd` is a file under the fault folder. */
static int affected(int fd) {
    char link[64], target[4096];
    ssize_t n;
    if (!faultDir || fd < 0) return 0;
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    n = readlink(link, target, sizeof target - 1);
    if (n <= 0) return 0;
    target[n] = 0;
    return strncmp(target, faultDir, faultDirLength) == 0;
}

/* Takes up to `want` bytes of the space left; returns how many fit. */
static size_t take(size_t want) {
    long long now, fit;
    if (limit < 0) return want;
    now = __atomic_load_n(&used, __ATOMIC_SEQ_CST);
    do {
        fit = limit - now;
        if (fit <= 0) return 0;
        if ((unsigned long long)fit > want) fit = (long long)want;
    } while (!__atomic_compare_exchange_n(&used, &now, now + fit, 0, __ATOMIC_SEQ_CST, __ATOMIC_SEQ_CST));
    return (size_t)fit;
}

static void giveBack(size_t bytes) {
    if (limit >= 0 && bytes) __atomic_sub_fetch(&used, (long long)bytes, __ATOMIC_SEQ_CST);
}

static void noteWrite(void) {
    const int savedErrno = errno; /* the caller reads the write's own errno */
    if (startedMarker && !__atomic_exchange_n(&started, 1, __ATOMIC_SEQ_CST)) {
        int fd = open(startedMarker, O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
        if (fd >= 0) close(fd);
    }
    if (delayMs > 0) {
        struct timespec t = {delayMs / 1000, (delayMs % 1000) * 1000000L};
        while (nanosleep(&t, &t) != 0 && errno == EINTR) {
        }
    }
    errno = savedErrno;
}

ssize_t write(int fd, const void* buf, size_t n) {
    static ssize_t (*real)(int, const void*, size_t);
    size_t fit;
    ssize_t w;
    if (!real) realFunction("write", &real);
    if (n == 0 || !affected(fd)) return real(fd, buf, n);
    fit = take(n);
    if (fit == 0) {
        errno = ENOSPC;
        return -1;
    }
    w = real(fd, buf, fit);
    giveBack(fit - (w > 0 ? (size_t)w : 0));
    noteWrite();
    return w;
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t offset) {
    static ssize_t (*real)(int, const void*, size_t, off_t);
    size_t fit;
    ssize_t w;
    if (!real) realFunction("pwrite", &real);
    if (n == 0 || !affected(fd)) return real(fd, buf, n, offset);
    fit = take(n);
    if (fit == 0) {
        errno = ENOSPC;
        return -1;
    }
    w = real(fd, buf, fit, offset);
    giveBack(fit - (w > 0 ? (size_t)w : 0));
    noteWrite();
    return w;
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t offset) { return pwrite(fd, buf, n, offset); }

ssize_t writev(int fd, const struct iovec* iov, int count) {
    static ssize_t (*real)(int, const struct iovec*, int);
    struct iovec* cut;
    size_t total = 0, fit, left;
    ssize_t w;
    int i, kept = 0;
    if (!real) realFunction("writev", &real);
    if (!affected(fd)) return real(fd, iov, count);
    for (i = 0; i < count; ++i) total += iov[i].iov_len;
    if (total == 0) return real(fd, iov, count);
    fit = take(total);
    if (fit == 0) {
        errno = ENOSPC;
        return -1;
    }
    cut = malloc(sizeof *cut * (size_t)(count > 0 ? count : 1));
    if (!cut) {
        giveBack(fit);
        errno = ENOMEM;
        return -1;
    }
    for (left = fit, i = 0; i < count && left > 0; ++i) {
        cut[kept] = iov[i];
        if (cut[kept].iov_len > left) cut[kept].iov_len = left;
        left -= cut[kept].iov_len;
        ++kept;
    }
    w = real(fd, cut, kept);
    free(cut);
    giveBack(fit - (w > 0 ? (size_t)w : 0));
    noteWrite();
    return w;
}

size_t fwrite(const void* ptr, size_t size, size_t items, FILE* stream) {
    static size_t (*real)(const void*, size_t, size_t, FILE*);
    size_t fit, whole, done;
    if (!real) realFunction("fwrite", &real);
    if (size == 0 || items == 0 || !affected(fileno(stream))) return real(ptr, size, items, stream);
    fit = take(size * items);
    whole = fit / size;
    giveBack(fit - whole * size);
    done = whole ? real(ptr, size, whole, stream) : 0;
    giveBack((whole - done) * size);
    noteWrite();
    if (done < items) errno = ENOSPC;
    return done;
}
