// Reading input files safely, telling whether two names are one file, and the process-wide facts
// that writing needs: the umask (read once) and the temporaries to remove if SIGINT or SIGTERM
// ends the process mid-write.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace slerpviz {

// Scene, settings and model files larger than this are refused (65): a lesson is kilobytes.
inline constexpr size_t kMaxInputBytes = size_t(64) << 20;
// ... and read for at most this long: a lesson is read in milliseconds, from any disk.
inline constexpr int kReadSeconds = 10;

struct InputFile {
    bool ok = false;
    std::string bytes;
    std::string error;  // names the path: "x.json: not a regular file (a FIFO)"
    int exitCode = 0;   // 66 missing, unreadable or not a regular file; 65 larger than the cap
};

// Reads a whole regular file of at most maxBytes. Never blocks on a FIFO (opened non-blocking,
// then refused), never reads a device: both are refused before any byte is read. A "regular"
// file that would block (/proc/kmsg) is refused at its first empty read; a read that takes over
// kReadSeconds is given up. Every file the program reads comes through here.
InputFile readInputFile(const std::string& path, size_t maxBytes = kMaxInputBytes);

// True when both names exist and are the same file (same device and inode: hard links and
// symbolic links included).
bool sameFile(const std::string& a, const std::string& b);

// An error message when `output` is the same file as one of `inputs` (empty inputs skipped),
// naming both; empty when it is not. `-` (standard output) is never an input's file.
std::string outputClobbersInput(const std::string& output, const std::vector<std::string>& inputs);

// The process's umask, read once (at the first call, which main makes before any thread exists):
// reading it means setting it, which must not race with threads creating files.
mode_t processUmask();

// Removes every registered temporary and kills every registered child when SIGINT, SIGTERM or
// SIGHUP arrives, or the process crashes (SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL), then dies of
// that signal as it would have. Installed by main at start-up.
void installInterruptCleanup();

// Registration for that clean-up: running it is async-signal-safe, registering thread-safe.
// mkostemp(tmpl) with the name registered before the file exists, so that no signal can fall
// between the two and leave it behind: tmpl ("….tmp-XXXXXX") gets the name made. Returns the
// descriptor (-1 with errno set on failure) and the slot in *slot (-1 when the table was full).
int createRegisteredTemporary(std::string& tmpl, int flags, int* slot);
void unregisterTemporary(int slot);
int registerChild(pid_t pid);
void unregisterChild(int slot);

} // namespace slerpviz
