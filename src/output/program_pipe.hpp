// A child program fed through its standard input: `slerpviz render` hands ffmpeg raw frames this
// way for .gif/.mp4, so that no frame is PNG-encoded only for ffmpeg to decode it again. The
// child's standard error is kept (ffmpeg reports a failed write there and may still exit 0), and
// a child that stops making progress is killed instead of being waited for forever.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace slerpviz {

class ProgramPipe {
public:
    ProgramPipe() = default;
    ProgramPipe(const ProgramPipe&) = delete;
    ProgramPipe& operator=(const ProgramPipe&) = delete;
    ~ProgramPipe(); // a pipe not finished: closed, and the child waited for (or killed)

    // Starts args[0] (looked up on the PATH, no shell) with a pipe as its standard input and its
    // standard error kept in memory; stdoutFd >= 0: the child's standard output; fd3 >= 0: a
    // descriptor the child gets as its fd 3 (ffmpeg writes "file:/proc/self/fd/3": a file that
    // has no name it could re-create after slerpviz removed it). The child is killed when
    // slerpviz dies (PR_SET_PDEATHSIG). Returns an error message, empty on success.
    std::string start(const std::vector<std::string>& args, int stdoutFd = -1, int fd3 = -1);
    // Writes all n bytes; false when the child has gone (it closed its end), writing failed, or
    // the child neither read nor used CPU time for stallSeconds() (then it is killed).
    bool write(const void* data, size_t n);
    // Closes the pipe and waits (killing a child stalled for stallSeconds()): its exit status, or
    // -1 when it did not exit normally (or could not be started: execvp failing exits 127).
    int finish();
    // True when the child was killed for making no progress.
    bool stalled() const { return stalled_; }
    // What the child wrote on its standard error (at most 64 KiB), after finish().
    std::string errorOutput() const;

    // $SLERPVIZ_CHILD_STALL_S, else 60 s: how long a child may neither read nor compute.
    static double stallSeconds();

private:
    bool waitWritable();
    bool killedForStalling(double& lastCpu, double& since);
    double childCpuSeconds() const;

    pid_t pid_ = -1;
    int fd_ = -1, errFd_ = -1, slot_ = -1;
    bool stalled_ = false;
    void (*oldSigpipe_)(int) = nullptr; // restored by finish()
};

// Runs a program to its end with no input and returns its exit status (-1 as above) and its
// standard output (at most 64 KiB); stalled children are killed as above.
struct ProgramRun {
    int exitCode = -1;
    std::string out, err;
};
ProgramRun runProgram(const std::vector<std::string>& args);

} // namespace slerpviz
