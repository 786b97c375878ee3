// fork + pipe + execvp; SIGPIPE ignored while writing, so that a child that dies early is a
// failed write (EPIPE) rather than the end of slerpviz.
#include "program_pipe.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace slerpviz {

ProgramPipe::~ProgramPipe() {
    if (pid_ > 0) finish();
}

std::string ProgramPipe::start(const std::vector<std::string>& args) {
    if (args.empty()) return "no program to start";
    int fds[2];
    if (::pipe(fds) != 0) return std::string("cannot make a pipe: ") + std::strerror(errno);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        const std::string err = std::string("cannot start ") + args[0] + ": " + std::strerror(errno);
        ::close(fds[0]);
        ::close(fds[1]);
        return err;
    }
    if (pid == 0) {
        ::dup2(fds[0], STDIN_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        std::signal(SIGPIPE, SIG_DFL); // ignored dispositions survive exec: give the child its own
        ::execvp(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(fds[0]);
    pid_ = pid;
    fd_ = fds[1];
#ifdef F_SETPIPE_SZ
    // A frame is megabytes: a 1 MiB pipe (Linux's default cap for unprivileged users) instead of
    // 64 KiB means 16x fewer wake-ups of the reader. Best effort: a smaller pipe still works.
    ::fcntl(fd_, F_SETPIPE_SZ, 1 << 20);
#endif
    oldSigpipe_ = std::signal(SIGPIPE, SIG_IGN);
    return {};
}

bool ProgramPipe::write(const void* data, size_t n) {
    if (fd_ < 0) return false;
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t k = ::write(fd_, p, n);
        if (k < 0 && errno == EINTR) continue;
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
    pid_t r;
    do r = ::waitpid(pid_, &status, 0);
    while (r < 0 && errno == EINTR);
    pid_ = -1;
    std::signal(SIGPIPE, oldSigpipe_ == SIG_ERR || !oldSigpipe_ ? SIG_DFL : oldSigpipe_);
    if (r < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace slerpviz
