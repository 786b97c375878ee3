// A child program fed through its standard input: `slerpviz render` hands ffmpeg raw frames this
// way for .gif/.mp4, so that no frame is PNG-encoded only for ffmpeg to decode it again.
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
    ~ProgramPipe(); // a pipe not finished: closed, and the child waited for

    // Starts args[0] (looked up on the PATH, no shell) with a pipe as its standard input.
    // Returns an error message, empty on success.
    std::string start(const std::vector<std::string>& args);
    // Writes all n bytes; false when the child has gone (it closed its end) or writing failed.
    bool write(const void* data, size_t n);
    // Closes the pipe and waits: the child's exit status, or -1 when it did not exit normally
    // (or could not be started: execvp failing exits 127).
    int finish();

private:
    pid_t pid_ = -1;
    int fd_ = -1;
    void (*oldSigpipe_)(int) = nullptr; // restored by finish()
};

} // namespace slerpviz
