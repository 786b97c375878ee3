// PNG encoding (RowDeflater for the deflate stream, libdeflate's CRC) + mkstemp + rename.
#include "png.hpp"

#include "io/output_file.hpp"

#include <libdeflate.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the row copies and the deflater read words little-endian");

namespace slerpviz {
namespace {

constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put32(std::uint8_t* p, std::uint32_t v) {
    p[0] = std::uint8_t(v >> 24);
    p[1] = std::uint8_t(v >> 16);
    p[2] = std::uint8_t(v >> 8);
    p[3] = std::uint8_t(v);
}

// Appends a chunk (length, type, data, CRC of type + data).
void appendChunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, size_t n) {
    const size_t at = out.size();
    out.resize(at + 12 + n);
    put32(&out[at], std::uint32_t(n));
    std::memcpy(&out[at + 4], type, 4);
    if (n) std::memcpy(&out[at + 8], data, n);
    put32(&out[at + 8 + n], std::uint32_t(libdeflate_crc32(0, &out[at + 4], 4 + n)));
}

// RGBA -> RGB, n pixels. The compiler's own loop does ~1 ns a pixel; these ~0.2-0.3 ns.
// Two pixels a step as one 64-bit word, stored 8 bytes wide for 6 (the next step overwrites
// the 2 extra): 2 pixels must be left for the plain tail loop.
void rgbaToRgbWords(const std::uint8_t* s, std::uint8_t* d, size_t n) {
    size_t x = 0;
    for (; x + 3 <= n; x += 2, s += 8, d += 6) {
        std::uint64_t p;
        std::memcpy(&p, s, 8);
        const std::uint64_t w = (p & 0xffffffull) | (p >> 8 & 0xffffff000000ull);
        std::memcpy(d, &w, 8);
    }
    for (; x < n; ++x, s += 4, d += 3) std::memcpy(d, s, 3);
}
#if defined(__x86_64__)
// Four pixels a step with one byte shuffle (SSSE3's pshufb: every x86-64 CPU since 2006; checked
// at run time), stored 16 bytes wide for 12.
__attribute__((target("ssse3"))) void rgbaToRgbShuffle(const std::uint8_t* s, std::uint8_t* d, size_t n) {
    using Bytes = std::uint8_t __attribute__((vector_size(16)));
    constexpr Bytes kKeepRgb = {0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15, 15, 15, 15};
    size_t x = 0;
    for (; x + 6 <= n; x += 4, s += 16, d += 12) {
        Bytes v;
        std::memcpy(&v, s, 16);
        const Bytes rgb = __builtin_shuffle(v, kKeepRgb);
        std::memcpy(d, &rgb, 16);
    }
    rgbaToRgbWords(s, d, n - x);
}
#endif

void rgbaToRgb(const std::uint8_t* s, std::uint8_t* d, size_t n) {
#if defined(__x86_64__)
    static const bool ssse3 = __builtin_cpu_supports("ssse3");
    if (ssse3) return rgbaToRgbShuffle(s, d, n);
#endif
    rgbaToRgbWords(s, d, n);
}

} // namespace

const std::vector<std::uint8_t>& PngEncoder::encode(const Image& img) {
    file_.clear();
    const size_t pixels = size_t(img.width > 0 ? img.width : 0) * size_t(img.height > 0 ? img.height : 0);
    if (pixels == 0 || img.rgba.size() < pixels * 4) return file_;
    const std::uint8_t* src = img.rgba.data();
    bool opaque = true; // a bottomUp image is opaque by definition (its alpha is not trusted)
    for (size_t i = 3; i < pixels * 4 && opaque && !img.bottomUp; i += 4) opaque = src[i] == 255;
    const size_t channels = opaque ? 3 : 4, row = size_t(img.width) * channels;
    // Rows for the deflate stream: a filter byte (0: none) and the pixels. Row filters (Up, Sub)
    // would only turn the deflater's row-above and pixel-left copies into runs of zeros, for a
    // pass more and larger files (measured); none it is.
    const size_t raw = (row + 1) * size_t(img.height);
    if (rows_.size() != raw) rows_.resize(raw); // kept as it is: it holds the previous frame's rows
    // Bytes [from, to) of PNG row y (from: 0, the filter byte, or a pixel's first byte).
    auto make = [&](size_t y, size_t from, size_t to, std::uint8_t* d) {
        const size_t srcRow = img.bottomUp ? size_t(img.height) - 1 - y : y; // PNG rows go top-down
        if (from == 0) {
            *d++ = 0;
            from = 1;
        }
        const size_t x0 = (from - 1) / channels, x1 = (to - 1) / channels;
        const std::uint8_t* s = src + (srcRow * size_t(img.width) + x0) * 4;
        if (channels == 4) std::memcpy(d, s, (x1 - x0) * 4);
        else rgbaToRgb(s, d, x1 - x0);
    };
    // A frame of a sequence: the deflater redoes only the pieces of rows that changed since the
    // frame before, which this encoder encoded last (its rows are still in rows_).
    const std::vector<PixelRect>* since = img.changedSincePrevious ? &*img.changedSincePrevious : nullptr;
    const RowDeflater::Changed changed = [&](size_t y, size_t from, size_t to) {
        const int py = int(y), x0 = from == 0 ? 0 : int((from - 1) / channels), x1 = int((to - 1) / channels);
        const PixelRect piece{x0, py, x1, py + 1};
        return std::any_of(since->begin(), since->end(), [&](const PixelRect& r) { return r.overlaps(piece); });
    };
    std::uint8_t ihdr[13];
    put32(ihdr, std::uint32_t(img.width));
    put32(ihdr + 4, std::uint32_t(img.height));
    ihdr[8] = 8;                      // bits per channel
    ihdr[9] = opaque ? 2 : 6;         // colour type: RGB, RGBA
    ihdr[10] = ihdr[11] = ihdr[12] = 0; // deflate, adaptive filtering, no interlace
    file_.insert(file_.end(), std::begin(kSignature), std::end(kSignature));
    appendChunk(file_, "IHDR", ihdr, sizeof ihdr);

    // IDAT: compressed straight into place after its length and type; CRC and IEND after it.
    const size_t at = file_.size();
    file_.resize(at + 8);
    std::memcpy(&file_[at + 4], "IDAT", 4);
    deflater_.compressRows(rows_.data(), size_t(img.height), row + 1, channels, make, file_, since ? &changed : nullptr);
    const size_t n = file_.size() - at - 8;
    if (n > 0x7fffffffu) {
        file_.clear();
        return file_;
    }
    put32(&file_[at], std::uint32_t(n));
    file_.resize(file_.size() + 4);
    put32(&file_[at + 8 + n], std::uint32_t(libdeflate_crc32(0, &file_[at + 4], 4 + n)));
    appendChunk(file_, "IEND", nullptr, 0);
    return file_;
}

std::string writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    // The project's one atomic writer (io/output_file.hpp), without fsync: a sequence writes many
    // frames, and the rename alone keeps anyone from seeing a half-written image.
    return writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                           /*sync=*/false);
}

std::string writePngAtomic(const std::string& path, const Image& img, PngEncoder& encoder) {
    const std::vector<std::uint8_t>& bytes = encoder.encode(img);
    if (bytes.empty()) return "cannot encode " + path + " as PNG";
    return writeFileAtomic(path, bytes);
}

std::string writePngAtomic(const std::string& path, const Image& img) {
    PngEncoder encoder;
    return writePngAtomic(path, img, encoder);
}

} // namespace slerpviz
