// An output file that never loses what the user had. Where the target is (or will be) a regular
// file, bytes go to a temporary beside it that is renamed over it only once everything was
// written; any failure, or SIGINT/SIGTERM, leaves the old file byte for byte and no temporary.
// Where the target exists and is not a regular file (a character device such as /dev/null, a
// FIFO, a socket), it is written directly and never replaced. "-" is standard output.
//
// What replacing keeps: the target's permission bits (a new file gets 0666 less the umask), and,
// where the process may (root), its owner and group. A symbolic link at the target is followed:
// the file it points to is replaced, the link stays. A hard-linked target gets a new inode: the
// other names keep the old content (as editors that save atomically do).
//
// Links are followed as the kernel would (resolveOutputTarget): a name that is one of this
// process's open descriptors (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N) is written
// through that descriptor, appending where it appends, as a shell's `>` to it would write; a
// loop is refused (ELOOP); so is a link in a sticky world-writable folder (/tmp) owned by neither
// the writer nor the folder's owner (the kernel's fs.protected_symlinks rule, which a link
// resolved here in user space would otherwise escape).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace slerpviz {

class OutputFile {
public:
    struct Options {
        bool sync = true; // fsync before the rename (image sequences skip it: the rename alone
                          // already keeps anyone from seeing a half-written file)
    };

    // Opens path for writing; check ok() (and error()) before writing.
    explicit OutputFile(const std::string& path);
    OutputFile(const std::string& path, Options opt);
    ~OutputFile(); // not committed: the temporary is removed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    bool ok() const { return error_.empty(); }
    // "x.csv: write failed (No space left on device)"; empty while all is well.
    const std::string& error() const { return error_; }
    // The target as named by the user, and the file written at the end (links followed).
    const std::string& path() const { return path_; }
    // True when writing straight into a device, FIFO, socket or standard output.
    bool direct() const { return direct_; }
    // The temporary beside the target that commit() renames (empty when direct): for a child
    // process (ffmpeg) to write by name; it is removed like any other on failure or a signal.
    const std::string& tempPath() const { return temp_; }
    // The open descriptor of the temporary (or of the device), for a child to write through.
    int descriptor() const { return fd_; }

    // Buffered; false once anything failed (later writes do nothing).
    bool write(std::string_view bytes);
    // Flushes, syncs, closes and renames into place. Returns the error, empty on success.
    std::string commit();
    // Gives up: the temporary is removed, the target untouched.
    void abandon();

private:
    bool flush();
    bool writeAll(const char* p, size_t n);
    void failErrno(const char* what);

    std::string path_, final_, temp_;
    Options opt_;
    int fd_ = -1;
    int slot_ = -1; // in the interrupt clean-up table
    bool direct_ = false, done_ = false;
    std::string error_;
    std::vector<char> buf_;
};

// The whole of `bytes` through an OutputFile. Returns the error, empty on success.
std::string writeFileAtomic(const std::string& path, std::string_view bytes, bool sync = true);

// Where an output name leads once its symbolic links are followed (at most 40), each resolved
// against its own directory.
struct OutputTarget {
    // The file to write: the name itself when it is not a link. It may not exist yet (a dangling
    // link's target, created by the write as a shell's `>` would).
    std::string path;
    // >= 0: the name is this process's open descriptor N (/dev/stdout, /proc/self/fd/N):
    // written through it, never replaced.
    int descriptor = -1;
    // The name lies in /proc but is none of our descriptors (another process's, a /proc file):
    // the kernel opens it and it is written in place (appended to, when a regular file), never
    // replaced.
    bool inProc = false;
    // Non-empty: refused (a loop, or a link the kernel's protected_symlinks rule would refuse).
    std::string error;
};
OutputTarget resolveOutputTarget(const std::string& path);

// A scratch file of the process's own in the temporary folder ($TMPDIR when it is an absolute
// path, else /tmp): a unique name made exclusively (mkostemp, so that nothing planted there can
// redirect it), removed by the destructor or by the interrupt clean-up.
class ScratchFile {
public:
    explicit ScratchFile(const std::string& stem); // "slerpviz-video" -> /tmp/slerpviz-video-XXXXXX
    ~ScratchFile();
    ScratchFile(const ScratchFile&) = delete;
    ScratchFile& operator=(const ScratchFile&) = delete;
    bool ok() const { return fd_ >= 0; }
    const std::string& error() const { return error_; }
    const std::string& path() const { return path_; }
    int descriptor() const { return fd_; }

private:
    std::string path_, error_;
    int fd_ = -1, slot_ = -1;
};

} // namespace slerpviz
