// A deflate compressor for rendered images, several times faster than a general one on them.
//
// A general compressor (libdeflate, level 1) hashes every byte to find earlier copies of it. A
// rendered frame is mostly flat colour and rows like the row above, so here each byte is only
// compared with the byte one row up and the byte one pixel to the left (8 bytes at a time), the
// longer run becomes a match, and anything else a literal. Blocks are coded with their own
// Huffman codes (dynamic blocks, RFC 1951 3.2.7), or stored when that is smaller.
// A 1920x1080 frame of the default lesson: ~3 ms instead of ~9 ms, for ~10 % more bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace slerpviz {

class RowDeflater {
public:
    // Appends to `out` a zlib stream (RFC 1950) of data[0, size). stride: bytes from a byte to
    // the one below it (a PNG row with its filter byte); pixel: bytes per pixel. Either may be
    // 0 to leave that copy out; one over 32768 (deflate's window) is left out.
    void compress(const std::uint8_t* data, size_t size, size_t stride, size_t pixel, std::vector<std::uint8_t>& out);

    // The same stream, of rows made as the compressor reaches them: makeRow(r, at) writes row r
    // (stride bytes) at at = buffer + r * stride, buffer having rows * stride bytes. The rows it
    // compares are then still in the cache (making all rows first, then compressing, costs a
    // 1080p frame ~1 ms more: the compressor reads 6 MB back from memory).
    void compressRows(std::uint8_t* buffer, size_t rows, size_t stride, size_t pixel,
                      const std::function<void(size_t, std::uint8_t*)>& makeRow, std::vector<std::uint8_t>& out);

private:
    void compress(const std::uint8_t* data, size_t size, size_t stride, size_t pixel, std::uint8_t* buffer,
                  const std::function<void(size_t, std::uint8_t*)>* makeRow, std::vector<std::uint8_t>& out);

    std::vector<std::uint32_t> tokens_; // one block's literals and matches, kept between calls
};

} // namespace slerpviz
