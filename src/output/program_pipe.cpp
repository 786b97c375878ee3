// fork + pipe + execvp; SIGPIPE ignored while writing, so that a child that dies early is a
// failed write (EPIPE) rather than the end of slerpviz. The child's stderr goes to a memfd.
#include "program_pipe.hpp"

#include "io/files.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace slerpviz {

namespace {

constexpr size_t kKeptOutput = 64 * 1024;

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string readAll(int fd, size_t max) {
    std::string s;
    if (fd < 0 || ::lseek(fd, 0, SEEK_SET) < 0) return s;
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        s.append(buf, size_t(n));
        if (s.size() >= max) break;
    }
    if (s.size() > max) s.resize(max);
    return s;
}

} // namespace

double ProgramPipe::stallSeconds() {
    if (const char* e = std::getenv("SLERPVIZ_CHILD_STALL_S"); e && *e) {
        const double v = std::atof(e);
        if (v > 0) return v;
    }
    return 60.0;
}

ProgramPipe::~ProgramPipe() {
    if (pid_ > 0) finish();
    if (errFd_ >= 0) ::close(errFd_);
}

std::string ProgramPipe::start(const std::vector<std::string>& args, int stdoutFd, int fd3) {
    if (args.empty()) return "no program to start";
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return std::string("cannot make a pipe: ") + std::strerror(errno);
    errFd_ = ::memfd_create("slerpviz-child-stderr", MFD_CLOEXEC);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
        const std::string err = std::string("cannot start ") + args[0] + ": " + std::strerror(errno);
        ::close(fds[0]);
        ::close(fds[1]);
        return err;
    }
    if (pid == 0) {
        ::dup2(fds[0], STDIN_FILENO);
        if (errFd_ >= 0) ::dup2(errFd_, STDERR_FILENO);
        if (stdoutFd >= 0) ::dup2(stdoutFd, STDOUT_FILENO);
        if (fd3 >= 0) {
            if (fd3 != 3) ::dup2(fd3, 3);
            ::fcntl(3, F_SETFD, 0); // kept across exec
        }
        // Dies with slerpviz, whatever kills it (a signal between fork and registerChild too).
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        // The interrupt clean-up is the parent's: the child dies of SIGINT/SIGTERM as usual, and
        // gets SIGPIPE and SIGXFSZ back (slerpviz ignores them, and ignoring is inherited).
        for (int sig : {SIGPIPE, SIGXFSZ, SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
        ::execvp(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(fds[0]);
    pid_ = pid;
    fd_ = fds[1];
    slot_ = registerChild(pid);
#ifdef F_SETPIPE_SZ
    // A frame is megabytes: a 1 MiB pipe (Linux's default cap for unprivileged users) instead of
    // 64 KiB means 16x fewer wake-ups of the reader. Best effort: a smaller pipe still works.
    ::fcntl(fd_, F_SETPIPE_SZ, 1 << 20);
#endif
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
    oldSigpipe_ = std::signal(SIGPIPE, SIG_IGN);
    return {};
}

double ProgramPipe::childCpuSeconds() const {
    // Fields 14 and 15 of /proc/PID/stat: user and system time in clock ticks.
    std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t paren = text.rfind(')');
    if (paren == std::string::npos) return -1;
    std::istringstream fields(text.substr(paren + 2));
    std::string f;
    unsigned long long ut = 0, st = 0;
    for (int i = 3; i <= 15 && fields >> f; ++i) {
        if (i == 14) ut = std::strtoull(f.c_str(), nullptr, 10);
        if (i == 15) st = std::strtoull(f.c_str(), nullptr, 10);
    }
    return double(ut + st) / double(::sysconf(_SC_CLK_TCK));
}

// Kills the child once it has used no CPU time for stallSeconds(): a child that reads nothing
// and computes nothing is stuck (an ffmpeg that stopped reading, a wrapper that sleeps).
bool ProgramPipe::killedForStalling(double& lastCpu, double& since) {
    const double cpu = childCpuSeconds();
    if (cpu != lastCpu) {
        lastCpu = cpu;
        since = now();
        return false;
    }
    if (now() - since <= stallSeconds()) return false;
    stalled_ = true;
    ::kill(pid_, SIGKILL);
    return true;
}

// Waits until the pipe takes bytes again; false when the child was killed for stalling.
bool ProgramPipe::waitWritable() {
    double lastCpu = childCpuSeconds(), since = now();
    for (;;) {
        pollfd p{fd_, POLLOUT, 0};
        const int r = ::poll(&p, 1, 250);
        if (r > 0) return true; // writable, or an error the write will report
        if (r < 0 && errno != EINTR) return true;
        if (killedForStalling(lastCpu, since)) return false;
    }
}

bool ProgramPipe::write(const void* data, size_t n) {
    if (fd_ < 0 || stalled_) return false;
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t k = ::write(fd_, p, n);
        if (k < 0 && errno == EINTR) continue;
        if (k < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            if (!waitWritable()) return false;
            continue;
        }
        if (k <= 0) return false;
        p += k;
        n -= size_t(k);
    }
    return true;
}

int ProgramPipe::finish() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (pid_ <= 0) return -1;
    int status = 0;
    pid_t r = 0;
    double lastCpu = childCpuSeconds(), since = now();
    for (;;) {
        r = ::waitpid(pid_, &status, WNOHANG);
        if (r != 0 && !(r < 0 && errno == EINTR)) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (killedForStalling(lastCpu, since)) {
            do r = ::waitpid(pid_, &status, 0);
            while (r < 0 && errno == EINTR);
            break;
        }
    }
    unregisterChild(slot_);
    slot_ = -1;
    pid_ = -1;
    std::signal(SIGPIPE, oldSigpipe_ == SIG_ERR || !oldSigpipe_ ? SIG_DFL : oldSigpipe_);
    if (r < 0 || stalled_) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string ProgramPipe::errorOutput() const { return readAll(errFd_, kKeptOutput); }

ProgramRun runProgram(const std::vector<std::string>& args) {
    ProgramRun run;
    const int outFd = ::memfd_create("slerpviz-child-stdout", MFD_CLOEXEC);
    if (outFd < 0) {
        run.err = std::string("cannot capture output: ") + std::strerror(errno);
        return run;
    }
    ProgramPipe pipe;
    const std::string e = pipe.start(args, outFd);
    if (!e.empty()) {
        ::close(outFd);
        run.err = e;
        return run;
    }
    run.exitCode = pipe.finish();
    run.out = readAll(outFd, kKeptOutput);
    run.err = pipe.errorOutput();
    ::close(outFd);
    return run;
}

} // namespace slerpviz
