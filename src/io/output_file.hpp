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

// The regular file a name ends at after following symbolic links (at most 40), resolved against
// each link's own directory; the name itself when it is not a link. The result may not exist yet
// (a dangling link's target, created by the write as a shell's `>` would).
std::string followLinks(const std::string& path);

} // namespace slerpviz
