// A deflate compressor for rendered images, several times faster than a general one on them.
//
// A general compressor (libdeflate, level 1) hashes every byte to find earlier copies of it. A
// rendered frame is mostly flat colour and rows like the row above, so here each byte is only
// compared with the byte one row up and the byte one pixel to the left (8 bytes at a time), the
// longer run becomes a match, and anything else a literal. Blocks are coded with their own
// Huffman codes (dynamic blocks, RFC 1951 3.2.7), or stored when that is smaller.
// A 1920x1080 frame of the default lesson: ~3 ms instead of libdeflate level 1's ~9 ms, for
// ~1.2x the bytes; a frame of a sequence that says what changed, a fraction of that. That reuse
// across frames (one encoder thread only: FrameWriter) pays for its coupling: without it,
// `render --no-ui --size 1920x1080 --frames 60 --encode-threads 1` took 1.16x as long (paired
// whole-process runs, median of 7, A/B wall 0.862, CPU 0.90x: ~1.4 ms of CPU a frame of ~12).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace slerpviz {

class RowDeflater {
public:
    // Writes bytes [from, to) of row `row` at `at` (= the row's start + from).
    using MakeBytes = std::function<void(size_t row, size_t from, size_t to, std::uint8_t* at)>;
    // Whether bytes [from, to) of row `row` may differ from the previous call's.
    using Changed = std::function<bool(size_t row, size_t from, size_t to)>;

    // Appends to `out` a zlib stream (RFC 1950) of data[0, size). stride: bytes from a byte to
    // the one below it (a PNG row with its filter byte); pixel: bytes per pixel. Either may be
    // 0 to leave that copy out; one over 32768 (deflate's window) is left out.
    void compress(const std::uint8_t* data, size_t size, size_t stride, size_t pixel, std::vector<std::uint8_t>& out);

    // The same for rows * stride bytes of `buffer` that `make` writes as the compressor reaches
    // them, so that the rows it compares are still in the cache (making all first costs a 1080p
    // frame ~1 ms more: the compressor then reads 6 MB back from memory).
    //
    // Each row is cut into pieces of 86 pixels (RGB; 64 RGBA; the first with the filter byte), and copies stop
    // at a piece's end, so that a piece's tokens depend only on its bytes, those above it and the
    // pixel before it. With `changed`, a sequence's frame costs little more than what changed: if
    // the previous call had the same rows, stride and pixel (else `changed` is not used) and
    // `buffer` still holds its bytes, only pieces that changed(row, from, to) says may differ are
    // made again, and only they and the pieces after or below them are tokenized again; the
    // others keep their tokens. The stream is the same as without `changed`, byte for byte.
    void compressRows(std::uint8_t* buffer, size_t rows, size_t stride, size_t pixel, const MakeBytes& make,
                      std::vector<std::uint8_t>& out, const Changed* changed = nullptr);

private:
    void tokenize(const std::uint8_t* data, size_t begin, size_t end, size_t stride, size_t pixel);
    // The zlib stream of tokens_, which stand for data from its start: blocks of them, each with
    // its own Huffman codes or stored when smaller, then the Adler-32.
    void encodeTokens(const std::uint8_t* data, size_t stride, size_t pixel, std::uint32_t adler,
                      std::vector<std::uint8_t>& out);

    // Literals (< 256) and copies (flagged) of the whole stream, kept to the next call.
    std::vector<std::uint32_t> tokens_, oldTokens_;
    // compressRows: where each piece's tokens start (and the end), the geometry they were made
    // for, and scratch.
    std::vector<std::uint32_t> pieceTokens_, oldPieceTokens_;
    size_t rows_ = 0, stride_ = 0, pixel_ = 0;
    std::vector<size_t> cuts_;
    std::vector<std::uint8_t> madeFlags_;
};

} // namespace slerpviz
