// readInputFile, sameFile, the umask and the interrupt clean-up table.
#include "files.hpp"

#include "quote.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>

namespace slerpviz {

namespace {

const char* kindOf(mode_t m) {
    if (S_ISDIR(m)) return "a directory";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

} // namespace

InputFile readInputFile(const std::string& path, size_t maxBytes) {
    InputFile r;
    r.exitCode = 66;
    const std::string name = shownPath(path);
    // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever (it is refused
    // below), and it stays on for the reads: a "regular" file that blocks (/proc/kmsg, a tracing
    // pipe) answers EAGAIN instead of holding the program.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        r.error = name + ": cannot open (" + std::strerror(errno) + ")";
        return r;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        r.error = name + ": cannot read (" + std::strerror(errno) + ")";
        ::close(fd);
        return r;
    }
    if (!S_ISREG(st.st_mode)) {
        r.error = name + ": is " + std::string(kindOf(st.st_mode)) + ", not a regular file";
        ::close(fd);
        return r;
    }
    if (size_t(st.st_size) > maxBytes) {
        r.error = name + ": too large (" + std::to_string(st.st_size) + " bytes; at most " +
                  std::to_string(maxBytes) + ")";
        r.exitCode = 65;
        ::close(fd);
        return r;
    }
    // Read to the end even if the size changed since fstat, but never past the cap, and for at
    // most kReadSeconds (a file that trickles, such as a kernel log with a writer).
    std::string bytes(size_t(st.st_size), '\0');
    size_t got = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kReadSeconds);
    for (;;) {
        if (got == bytes.size()) {
            if (bytes.size() > maxBytes) break;
            bytes.resize(std::min(maxBytes + 1, bytes.size() + 65536));
        }
        const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            r.error = name + ": reading it would wait for data (a kernel or device file, not a "
                             "file with contents)";
            ::close(fd);
            return r;
        }
        if (n < 0) {
            r.error = name + ": read error (" + std::strerror(errno) + ")";
            ::close(fd);
            return r;
        }
        if (n == 0) break;
        got += size_t(n);
        if (std::chrono::steady_clock::now() > deadline) {
            r.error = name + ": still reading after " + std::to_string(kReadSeconds) +
                      " s; given up";
            ::close(fd);
            return r;
        }
    }
    ::close(fd);
    if (got > maxBytes) {
        r.error = name + ": too large (more than " + std::to_string(maxBytes) + " bytes)";
        r.exitCode = 65;
        return r;
    }
    bytes.resize(got);
    r.ok = true;
    r.exitCode = 0;
    r.bytes = std::move(bytes);
    return r;
}

bool sameFile(const std::string& a, const std::string& b) {
    struct stat sa {}, sb {};
    if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string outputClobbersInput(const std::string& output, const std::vector<std::string>& inputs) {
    if (output == "-") return {};
    for (const std::string& in : inputs)
        if (!in.empty() && sameFile(output, in))
            return "the output " + quotedValue(output) + " is the input file " + quotedValue(in) +
                   ": writing it would destroy the input (choose another --out)";
    return {};
}

mode_t processUmask() {
#ifdef __EMSCRIPTEN__
    // The web build's file system has no users: emscripten 3.1.6's umask() answers 0777, and a
    // file made with 0666 & ~0777 could not be read back (seen: a screenshot of mode 0).
    return 022;
#endif
    static const mode_t mask = [] {
        const mode_t m = ::umask(0);
        ::umask(m);
        return m;
    }();
    return mask;
}

// ---- interrupt clean-up ----------------------------------------------------------------------

namespace {

constexpr int kSlots = 128;
struct TempSlot {
    std::atomic<int> state{0}; // 0 free, 1 being claimed, 2 holds a path (or one mkostemp is making)
    char path[PATH_MAX];
};
TempSlot tempSlots[kSlots];
std::atomic<pid_t> childSlots[16];

void onInterrupt(int sig) {
    // Only async-signal-safe calls: kill, waitpid, unlink, signal, raise.
    for (auto& c : childSlots) {
        const pid_t pid = c.load();
        if (pid > 0) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
    }
    for (auto& s : tempSlots)
        if (s.state.load() == 2) ::unlink(s.path);
    std::signal(sig, SIG_DFL);
    ::raise(sig);
}

} // namespace

void installInterruptCleanup() {
    processUmask();
    // A reader that goes away (EPIPE) and the file size limit (EFBIG, ulimit -f) become write
    // errors, reported with 73 and cleaned up as any other, instead of a silent death that
    // leaves a temporary. Children get the default back (ProgramPipe).
    std::signal(SIGPIPE, SIG_IGN);
    std::signal(SIGXFSZ, SIG_IGN);
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        // A signal ignored by the parent (nohup, `cmd &` in some shells) stays ignored.
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &sa, nullptr);
    }
    // A crash (an assertion's abort, a bad access) removes the temporaries too before the process
    // dies of it, on a stack of its own so that a stack overflow can be cleaned up after. Under
    // AddressSanitizer the bad accesses stay its own, for its report. (A browser has no signals.)
#if defined(__SANITIZE_ADDRESS__)
    // ASan has its own alternate stack and handlers: the abort only, on the stack it is on.
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(SIGABRT, &sa, nullptr);
#elif !defined(__EMSCRIPTEN__)
    static char altStack[1 << 16];
    stack_t ss {};
    ss.ss_sp = altStack;
    ss.ss_size = sizeof altStack;
    ::sigaltstack(&ss, nullptr);
    sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
    for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::sigaction(sig, &sa, nullptr);
#endif
}

int createRegisteredTemporary(std::string& tmpl, int flags, int* slot) {
    *slot = -1;
    if (tmpl.size() < PATH_MAX) {
        for (int i = 0; i < kSlots; ++i) {
            int expected = 0;
            if (!tempSlots[i].state.compare_exchange_strong(expected, 1)) continue;
            std::memcpy(tempSlots[i].path, tmpl.c_str(), tmpl.size() + 1);
            // From here a signal unlinks whatever name the buffer holds: the template itself (no
            // such file) or, once mkostemp has made it, the new file.
            tempSlots[i].state.store(2);
            const int fd = ::mkostemp(tempSlots[i].path, flags);
            if (fd < 0) {
                const int e = errno;
                tempSlots[i].state.store(0);
                errno = e;
                return -1;
            }
            tmpl = tempSlots[i].path;
            *slot = i;
            return fd;
        }
    }
    return ::mkostemp(tmpl.data(), flags); // no free slot: made, just not cleaned up on a signal
}

void unregisterTemporary(int slot) {
    if (slot >= 0 && slot < kSlots) tempSlots[slot].state.store(0);
}

int registerChild(pid_t pid) {
    for (int i = 0; i < int(std::size(childSlots)); ++i) {
        pid_t expected = 0;
        if (childSlots[i].compare_exchange_strong(expected, pid)) return i;
    }
    return -1;
}

void unregisterChild(int slot) {
    if (slot >= 0 && slot < int(std::size(childSlots))) childSlots[slot].store(0);
}

} // namespace slerpviz
