// OutputFile: mkstemp beside the final file, write, fsync, rename; or direct writes.
#include "output_file.hpp"

#include "files.hpp"
#include "quote.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __linux__
#include <linux/magic.h> // PROC_SUPER_MAGIC
#include <sys/statfs.h>
#endif

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace slerpviz {

namespace {

constexpr size_t kBufferBytes = 1 << 16;

// The kernel's own limit on links followed in one lookup (ELOOP past it).
constexpr int kMaxLinkHops = 40;

std::string dirOf(const std::string& p) {
    const size_t slash = p.rfind('/');
    if (slash == std::string::npos) return {};
    return p.substr(0, slash + 1); // with its slash ("/" for the root)
}

bool onProcFs(const std::string& dir) {
#ifdef __linux__
    struct statfs fs {};
    return ::statfs(dir.c_str(), &fs) == 0 && fs.f_type == PROC_SUPER_MAGIC;
#else
    (void)dir;
    return false; // the web build's file system has no /proc
#endif
}

// N when dir is this process's /proc/self/fd (or /proc/thread-self/fd) and name is "N"; else -1.
int ownDescriptor(const std::string& dir, const std::string& name) {
    if (name.empty() || name.size() > 9 || name.find_first_not_of("0123456789") != std::string::npos)
        return -1;
    struct stat d {};
    if (::stat(dir.c_str(), &d) != 0) return -1;
    for (const char* own : {"/proc/self/fd", "/proc/thread-self/fd"}) {
        struct stat o {};
        if (::stat(own, &o) == 0 && o.st_dev == d.st_dev && o.st_ino == d.st_ino)
            return std::stoi(name);
    }
    return -1;
}

// "x.png: write failed (the reading end was closed)": errno in words a user can act on.
std::string errnoWords(int e) {
    switch (e) {
    case ENOSPC: return "no space left on device";
    case EPIPE: return "the reading end was closed";
    case EFBIG: return "file too large: over the file size limit (ulimit -f)";
    default: return std::strerror(e);
    }
}

} // namespace

OutputTarget resolveOutputTarget(const std::string& path) {
    OutputTarget r;
    std::string p = path;
    for (int hops = 0; hops < kMaxLinkHops; ++hops) {
        const std::string dir = dirOf(p).empty() ? "." : dirOf(p);
        if (onProcFs(dir)) {
            // /proc's "magic" links: their text ("pipe:[123]", a file's name) is not where they
            // lead; only the kernel can follow them.
            r.path = p;
            r.descriptor = ownDescriptor(dir, p.substr(dirOf(p).size()));
            r.inProc = r.descriptor < 0;
            return r;
        }
        struct stat link {};
        if (::lstat(p.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) {
            r.path = p;
            return r;
        }
        struct stat parent {};
        if (::stat(dir.c_str(), &parent) == 0 && (parent.st_mode & S_ISVTX) &&
            (parent.st_mode & S_IWOTH) && link.st_uid != ::geteuid() &&
            link.st_uid != parent.st_uid) {
            r.error = quotedValue(path) + ": refusing to follow the symbolic link " +
                      quotedValue(p) + ": it lies in the sticky world-writable folder " +
                      quotedValue(dir) + " and belongs to another user (uid " +
                      std::to_string(link.st_uid) +
                      "), as the kernel's fs.protected_symlinks refuses; remove it or write "
                      "elsewhere";
            return r;
        }
        char target[PATH_MAX];
        const ssize_t n = ::readlink(p.c_str(), target, sizeof target - 1);
        if (n < 0) {
            r.path = p;
            return r;
        }
        target[n] = '\0';
        p = target[0] == '/' ? std::string(target) : dirOf(p) + target;
    }
    r.error = quotedValue(path) + ": too many levels of symbolic links (a loop?); nothing written";
    return r;
}

OutputFile::OutputFile(const std::string& path) : OutputFile(path, Options{}) {}

OutputFile::OutputFile(const std::string& path, Options opt) : path_(path), opt_(opt) {
    buf_.reserve(kBufferBytes);
    if (path == "-") {
        fd_ = ::dup(STDOUT_FILENO);
        direct_ = true;
        if (fd_ < 0) failErrno("cannot write to standard output");
        return;
    }
    const OutputTarget target = resolveOutputTarget(path);
    if (!target.error.empty()) {
        error_ = target.error;
        return;
    }
    final_ = target.path;
    if (target.descriptor >= 0) {
        // Our own stream: the same open file description, so its offset and O_APPEND hold.
        fd_ = ::fcntl(target.descriptor, F_DUPFD_CLOEXEC, 0);
        direct_ = true;
        if (fd_ < 0) {
            error_ = path + ": descriptor " + std::to_string(target.descriptor) + " is not open";
        } else if ((::fcntl(fd_, F_GETFL) & O_ACCMODE) == O_RDONLY) {
            error_ = path + ": descriptor " + std::to_string(target.descriptor) +
                     " is open for reading only";
        }
        return;
    }
    struct stat st {};
    const bool exists = ::stat(final_.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
        error_ = path + ": is a directory";
        return;
    }
    if ((exists && !S_ISREG(st.st_mode)) || target.inProc) {
        // A device, FIFO or socket: written into, never replaced. O_NONBLOCK so that a FIFO with
        // no reader is an error (ENXIO) instead of a wait forever; blocking again afterwards.
        // A regular file behind another process's descriptor is appended to: nothing it held
        // is lost.
        const int append = exists && S_ISREG(st.st_mode) ? O_APPEND : 0;
        fd_ = ::open(final_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY | append);
        if (fd_ < 0) {
            if (errno == ENXIO && S_ISFIFO(st.st_mode)) error_ = path + ": a FIFO with no reader";
            else failErrno("cannot open");
            return;
        }
        ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
        direct_ = true;
        return;
    }
    temp_ = final_ + ".tmp-XXXXXX";
    fd_ = createRegisteredTemporary(temp_, O_CLOEXEC, &slot_);
    if (fd_ < 0) {
        const std::string why = std::strerror(errno);
        temp_.clear();
        error_ = path + ": cannot create a temporary file beside it (" + why + ")";
        return;
    }
    // mkstemp makes 0600: keep the mode (and, where allowed, the owner) of the file replaced;
    // a new file gets what a plain open would give.
    if (exists) {
        ::fchmod(fd_, st.st_mode & 07777);
        if (::fchown(fd_, st.st_uid, st.st_gid) != 0) { /* not permitted: the writer owns it */ }
        ::fchmod(fd_, st.st_mode & 07777); // fchown may clear set-id bits
    } else {
        ::fchmod(fd_, 0666 & ~processUmask());
    }
}

OutputFile::~OutputFile() {
    if (!done_) abandon();
}

void OutputFile::failErrno(const char* what) {
    if (!error_.empty()) return;
    const int e = errno;
    error_ = path_ + ": " + what + " (" + errnoWords(e) + ")";
}

bool OutputFile::writeAll(const char* p, size_t left) {
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = ENOSPC;
            failErrno("write failed");
            return false;
        }
        p += n;
        left -= size_t(n);
    }
    return true;
}

bool OutputFile::flush() {
    const bool r = writeAll(buf_.data(), buf_.size());
    buf_.clear();
    return r;
}

bool OutputFile::write(std::string_view bytes) {
    if (!ok() || done_) return false;
    if (buf_.size() + bytes.size() > kBufferBytes) {
        if (!flush()) return false;
        // Large pieces (a PNG, a video) go straight from the caller's memory, uncopied.
        if (bytes.size() >= kBufferBytes) return writeAll(bytes.data(), bytes.size());
    }
    buf_.insert(buf_.end(), bytes.begin(), bytes.end());
    return true;
}

std::string OutputFile::commit() {
    if (done_) return error_;
    if (ok()) flush();
    if (ok() && !direct_ && opt_.sync && ::fsync(fd_) != 0) failErrno("write failed");
    if (fd_ >= 0) {
        if (::close(fd_) != 0 && ok()) failErrno("write failed");
        fd_ = -1;
    }
    if (ok() && !direct_ && ::rename(temp_.c_str(), final_.c_str()) != 0) failErrno("cannot replace");
    if (!ok()) {
        abandon();
        return error_;
    }
    unregisterTemporary(slot_);
    slot_ = -1;
    temp_.clear();
    done_ = true;
    return {};
}

void OutputFile::abandon() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temp_.empty()) ::unlink(temp_.c_str());
    unregisterTemporary(slot_);
    slot_ = -1;
    temp_.clear();
    done_ = true;
}

std::string writeFileAtomic(const std::string& path, std::string_view bytes, bool sync) {
    OutputFile f(path, OutputFile::Options{sync});
    if (!f.ok()) return f.error();
    f.write(bytes);
    return f.commit();
}

ScratchFile::ScratchFile(const std::string& stem) {
    const char* tmp = std::getenv("TMPDIR");
    // XDG and POSIX both mean an absolute folder; a relative one would land in the working folder.
    const std::string dir = tmp && tmp[0] == '/' ? tmp : "/tmp";
    path_ = dir + (dir.back() == '/' ? "" : "/") + stem + "-XXXXXX";
    fd_ = createRegisteredTemporary(path_, O_CLOEXEC, &slot_);
    if (fd_ < 0) {
        error_ = quotedValue(dir) + ": cannot create a scratch file there (" +
                 std::strerror(errno) + "); set TMPDIR to a writable folder";
        path_.clear();
    }
}

ScratchFile::~ScratchFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
    unregisterTemporary(slot_);
}

} // namespace slerpviz
