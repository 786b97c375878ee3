// stb_image_write (its implementation is in Debian's libstb) + mkstemp + rename.
#include "png.hpp"

#include <stb_image_write.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace slerpviz {
namespace {

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* p = static_cast<const unsigned char*>(data);
    out->insert(out->end(), p, p + size);
}

} // namespace

std::string writePngAtomic(const std::string& path, const Image& img) {
    // stb's defaults (zlib level 8, best of 5 filters per row): 266 ms for a 1920x1080 frame on
    // the 2-core dev box; level 2 with the Paeth filter alone: 223 ms, 0.3 MB. stb's own deflate
    // is the bottleneck (system zlib at level 1 would be the next step).
    stbi_write_png_compression_level = 2;
    stbi_write_force_png_filter = 4;
    std::vector<unsigned char> bytes;
    if (!stbi_write_png_to_func(appendBytes, &bytes, img.width, img.height, 4, img.rgba.data(), img.width * 4)) {
        return "cannot encode " + path + " as PNG";
    }
    const std::filesystem::path target(path);
    std::error_code ec;
    if (std::filesystem::is_directory(target, ec)) return "cannot write " + path + ": is a directory";
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = mkstemp(tmpl.data());
    if (fd < 0) return "cannot write " + path + ": " + std::strerror(errno);
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string why = std::strerror(n < 0 ? errno : ENOSPC);
            ::close(fd);
            ::unlink(tmpl.c_str());
            return "cannot write " + path + ": " + why;
        }
        done += size_t(n);
    }
    // mkstemp makes the file 0600; give it the mode a plain fopen would (0666 less the umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    // No fsync: the rename is atomic for other processes, which is what a half-written image
    // would break; durability across a power cut is not worth ~ms a frame of a sequence.
    if (::close(fd) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return "cannot write " + path + ": " + why;
    }
    if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return "cannot write " + path + ": " + why;
    }
    return {};
}

} // namespace slerpviz
