// OutputFile: mkstemp beside the final file, write, fsync, rename; or direct writes.
#include "output_file.hpp"

#include "files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

namespace slerpviz {

namespace {

constexpr size_t kBufferBytes = 1 << 16;

std::string dirOf(const std::string& p) {
    const size_t slash = p.rfind('/');
    if (slash == std::string::npos) return {};
    return p.substr(0, slash + 1); // with its slash ("/" for the root)
}

} // namespace

std::string followLinks(const std::string& path) {
    std::string p = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        char target[PATH_MAX];
        const ssize_t n = ::readlink(p.c_str(), target, sizeof target - 1);
        if (n < 0) return p;
        target[n] = '\0';
        p = target[0] == '/' ? std::string(target) : dirOf(p) + target;
    }
    return p; // a loop: the open below reports ELOOP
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
    final_ = followLinks(path);
    struct stat st {};
    const bool exists = ::stat(final_.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
        error_ = path + ": is a directory";
        return;
    }
    if (exists && !S_ISREG(st.st_mode)) {
        // A device, FIFO or socket: written into, never replaced. O_NONBLOCK so that a FIFO with
        // no reader is an error (ENXIO) instead of a wait forever; blocking again afterwards.
        fd_ = ::open(final_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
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
    error_ = path_ + ": " + what + " (" + (e == ENOSPC ? "no space left on device" : std::strerror(e)) + ")";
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

} // namespace slerpviz
