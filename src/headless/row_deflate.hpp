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
#include <vector>

namespace slerpviz {

class RowDeflater {
public:
    // Appends to `out` a zlib stream (RFC 1950) of data[0, size). stride: bytes from a byte to
    // the one below it (a PNG row with its filter byte); pixel: bytes per pixel. Either may be
    // 0 to leave that copy out; one over 32768 (deflate's window) is left out.
    void compress(const std::uint8_t* data, size_t size, size_t stride, size_t pixel, std::vector<std::uint8_t>& out);

private:
    std::vector<std::uint32_t> tokens_; // one block's literals and matches, kept between calls
};

} // namespace slerpviz
