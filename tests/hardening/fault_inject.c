/* LD_PRELOAD shim for the fault-injection test: makes the k-th write() to a regular file, fsync(),
 * fdatasync(), close() of a regular file, or rename() fail, as a full disk or a failing device
 * would. Only in processes whose executable's name is listed in SLERPVIZ_FAULT_EXE (so that a
 * child such as ffmpeg or the shell is untouched).
 *   SLERPVIZ_FAULT=write:3:ENOSPC    the third write to a regular file fails with ENOSPC
 *   SLERPVIZ_FAULT_FIRED=/path       created when the fault fired (the test's "did it happen")
 *   SLERPVIZ_FAULT_DIR=/dir          only files under /dir count (Mesa's shader cache, written by
 *                                    the same process, would take the faults meant for the output)
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int enabled = -1; /* -1: not decided yet */
static char op[16];
static long at;
static int err = ENOSPC;
static atomic_long calls;

static void decide(void) {
    if (enabled >= 0) return;
    enabled = 0;
    const char* spec = getenv("SLERPVIZ_FAULT");
    const char* exes = getenv("SLERPVIZ_FAULT_EXE");
    if (!spec || !exes) return;
    char exe[4096];
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) return;
    exe[n] = '\0';
    const char* base = strrchr(exe, '/');
    base = base ? base + 1 : exe;
    char list[512];
    snprintf(list, sizeof list, ",%s,", exes);
    char me[300];
    snprintf(me, sizeof me, ",%s,", base);
    if (!strstr(list, me)) return;
    char e[32] = "";
    if (sscanf(spec, "%15[^:]:%ld:%31s", op, &at, e) < 2) return;
    if (strcmp(e, "EIO") == 0) err = EIO;
    else if (strcmp(e, "EDQUOT") == 0) err = EDQUOT;
    enabled = 1;
}

static const char* faultDir(void) {
    const char* d = getenv("SLERPVIZ_FAULT_DIR");
    return d && *d ? d : NULL;
}

static int under(const char* path) {
    const char* d = faultDir();
    return !d || (path && strncmp(path, d, strlen(d)) == 0);
}

/* A regular file (under SLERPVIZ_FAULT_DIR when set). */
static int regular(int fd) {
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
    if (!faultDir()) return 1;
    char link[64], path[4096];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n <= 0) return 0;
    path[n] = '\0';
    return under(path);
}

/* True when this call is the one that fails. */
static int fires(const char* name) {
    decide();
    if (enabled != 1 || strcmp(op, name) != 0) return 0;
    if (atomic_fetch_add(&calls, 1) + 1 != at) return 0;
    const char* fired = getenv("SLERPVIZ_FAULT_FIRED");
    if (fired) {
        int (*real_open)(const char*, int, ...) = (int (*)(const char*, int, ...))dlsym(RTLD_NEXT, "open");
        int (*real_close)(int) = (int (*)(int))dlsym(RTLD_NEXT, "close");
        const int fd = real_open(fired, O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
        if (fd >= 0) real_close(fd);
    }
    return 1;
}

ssize_t write(int fd, const void* buf, size_t n) {
    static ssize_t (*real)(int, const void*, size_t);
    if (!real) real = (ssize_t (*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
    if (regular(fd) && fires("write")) {
        errno = err;
        return -1;
    }
    return real(fd, buf, n);
}

int fsync(int fd) {
    static int (*real)(int);
    if (!real) real = (int (*)(int))dlsym(RTLD_NEXT, "fsync");
    if (regular(fd) && fires("fsync")) {
        errno = err;
        return -1;
    }
    return real(fd);
}

int close(int fd) {
    static int (*real)(int);
    if (!real) real = (int (*)(int))dlsym(RTLD_NEXT, "close");
    if (regular(fd) && fires("close")) {
        real(fd); /* the descriptor is gone either way, as with a real failing close */
        errno = err;
        return -1;
    }
    return real(fd);
}

int rename(const char* from, const char* to) {
    static int (*real)(const char*, const char*);
    if (!real) real = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
    if ((under(from) || under(to)) && fires("rename")) {
        errno = err;
        return -1;
    }
    return real(from, to);
}
