// PNG encoding (libdeflate for the deflate stream and the CRCs) + mkstemp + rename.
#include "png.hpp"

#include "scene/scene_io.hpp"

#include <libdeflate.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>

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

} // namespace

PngEncoder::PngEncoder() {
    // Level 1 on the renderer's frames (flat background, smooth shading, unfiltered rows): 2.5x
    // faster than level 6 for 10% more bytes; zlib's level 1 is ~1.4x slower for ~20% more bytes.
    compressor_ = libdeflate_alloc_compressor(1);
    if (!compressor_) throw std::bad_alloc();
}

PngEncoder::~PngEncoder() { libdeflate_free_compressor(compressor_); }

const std::vector<std::uint8_t>& PngEncoder::encode(const Image& img) {
    file_.clear();
    const size_t pixels = size_t(img.width > 0 ? img.width : 0) * size_t(img.height > 0 ? img.height : 0);
    if (pixels == 0 || img.rgba.size() < pixels * 4) return file_;
    const std::uint8_t* src = img.rgba.data();
    bool opaque = true; // a bottomUp image is opaque by definition (its alpha is not trusted)
    for (size_t i = 3; i < pixels * 4 && opaque && !img.bottomUp; i += 4) opaque = src[i] == 255;
    const size_t channels = opaque ? 3 : 4, row = size_t(img.width) * channels;
    // Rows for the deflate stream: a filter byte (0: none) and the pixels. Row filters (Up, Sub,
    // Paeth) make these images larger under level 1 and cost a pass; none it is.
    const size_t raw = (row + 1) * size_t(img.height);
    if (rows_.size() != raw) rows_.resize(raw);
    for (int y = 0; y < img.height; ++y) {
        std::uint8_t* d = rows_.data() + (row + 1) * size_t(y);
        const int from = img.bottomUp ? img.height - 1 - y : y; // PNG rows go top-down
        const std::uint8_t* s = src + size_t(from) * size_t(img.width) * 4;
        *d++ = 0;
        if (channels == 4) {
            std::memcpy(d, s, row);
        } else {
            for (int x = 0; x < img.width; ++x, d += 3, s += 4) {
                d[0] = s[0];
                d[1] = s[1];
                d[2] = s[2];
            }
        }
    }

    std::uint8_t ihdr[13];
    put32(ihdr, std::uint32_t(img.width));
    put32(ihdr + 4, std::uint32_t(img.height));
    ihdr[8] = 8;                      // bits per channel
    ihdr[9] = opaque ? 2 : 6;         // colour type: RGB, RGBA
    ihdr[10] = ihdr[11] = ihdr[12] = 0; // deflate, adaptive filtering, no interlace
    file_.insert(file_.end(), std::begin(kSignature), std::end(kSignature));
    appendChunk(file_, "IHDR", ihdr, sizeof ihdr);

    // IDAT: compressed straight into place after its length and type; CRC and IEND after it.
    const size_t bound = libdeflate_zlib_compress_bound(compressor_, raw);
    const size_t at = file_.size();
    file_.resize(at + 8 + bound + 4 + 12);
    std::memcpy(&file_[at + 4], "IDAT", 4);
    const size_t n = libdeflate_zlib_compress(compressor_, rows_.data(), raw, &file_[at + 8], bound);
    if (n == 0 || n > 0x7fffffffu) {
        file_.clear();
        return file_;
    }
    put32(&file_[at], std::uint32_t(n));
    put32(&file_[at + 8 + n], std::uint32_t(libdeflate_crc32(0, &file_[at + 4], 4 + n)));
    file_.resize(at + 12 + n);
    appendChunk(file_, "IEND", nullptr, 0);
    return file_;
}

std::string writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    // The project's one atomic writer (scene_io), without fsync: a sequence writes many frames,
    // and the rename alone keeps anyone from seeing a half-written image.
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
