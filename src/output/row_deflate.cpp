// RowDeflater: matches against the row above and the pixel to the left, dynamic Huffman blocks.
#include "row_deflate.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slerpviz {
namespace {

constexpr size_t kWindow = 32768;             // deflate's largest distance
constexpr size_t kMaxMatch = 258, kMinMatch = 3;
constexpr size_t kBlockTokens = 1 << 15;      // tokens per block: each block gets its own codes
constexpr std::uint32_t kMatchFlag = 1u << 31, kPixelCopy = 1u << 16;
constexpr int kLitLenSymbols = 286, kDistSymbols = 30, kCodeLenSymbols = 19;

constexpr std::uint16_t kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                           31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::uint16_t kDistBase[30] = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,    49,    65,    97,    129,
                                         193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::uint8_t kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6,
                                         6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which the code-length code's lengths are sent (RFC 1951 3.2.7).
constexpr std::uint8_t kCodeLenOrder[kCodeLenSymbols] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

struct LengthSymbol {
    std::uint16_t symbol; // 257..285
    std::uint8_t extraBits;
    std::uint16_t extra;
};

// Length 3..258 -> its symbol and extra bits, computed once.
const std::array<LengthSymbol, kMaxMatch + 1>& lengthSymbols() {
    static const auto table = [] {
        std::array<LengthSymbol, kMaxMatch + 1> t{};
        for (size_t len = kMinMatch; len <= kMaxMatch; ++len) {
            int k = 28;
            while (kLengthBase[k] > len) --k;
            t[len] = {std::uint16_t(257 + k), kLengthExtra[k], std::uint16_t(len - kLengthBase[k])};
        }
        return t;
    }();
    return table;
}

int distanceSymbol(size_t distance) {
    int k = kDistSymbols - 1;
    while (kDistBase[k] > distance) --k;
    return k;
}

#if defined(__SSE2__)
// Bit i set: a[i] == b[i], for i in [0, 16).
inline unsigned equalMask(const std::uint8_t* a, const std::uint8_t* b) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a));
    const __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b));
    return unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(x, y)));
}
#endif

// Length of the common prefix of a and b, at most max bytes; 8 bytes at a time.
inline size_t commonPrefix(const std::uint8_t* a, const std::uint8_t* b, size_t max) {
    size_t n = 0;
#if defined(__SSE2__)
    // 16 bytes a step (SSE2 is part of x86-64): runs of background are most of a frame.
    for (; n + 16 <= max; n += 16)
        if (const unsigned differ = ~equalMask(a + n, b + n) & 0xffffu) return n + size_t(__builtin_ctz(differ));
#endif
    for (; n + 8 <= max; n += 8) {
        std::uint64_t x, y;
        std::memcpy(&x, a + n, 8);
        std::memcpy(&y, b + n, 8);
        if (const std::uint64_t diff = x ^ y) return n + size_t(__builtin_ctzll(diff) >> 3); // little-endian
    }
    while (n < max && a[n] == b[n]) ++n;
    return n;
}

// Huffman code lengths for freq[0, n), none longer than maxBits; unused symbols get 0. At least
// two symbols get a length, so that the code is complete (decoders reject most incomplete ones).
void huffmanLengths(const std::uint32_t* freq, int n, int maxBits, std::uint8_t* lengths) {
    std::vector<std::uint32_t> f(freq, freq + n);
    int used = int(std::count_if(f.begin(), f.end(), [](std::uint32_t v) { return v != 0; }));
    for (int s = 0; used < 2 && s < n; ++s)
        if (f[s] == 0) f[s] = 1, ++used;
    struct Node {
        std::uint64_t weight;
        int left, right; // children; -1 for a leaf
        int symbol;
    };
    std::vector<Node> nodes;
    std::vector<int> depth;
    for (;;) {
        nodes.clear();
        for (int s = 0; s < n; ++s)
            if (f[s]) nodes.push_back({f[s], -1, -1, s});
        std::sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) {
            return a.weight != b.weight ? a.weight < b.weight : a.symbol < b.symbol;
        });
        // Two queues: leaves in weight order, then internal nodes, which are made in weight order.
        const size_t leaves = nodes.size();
        size_t nextLeaf = 0, nextInner = leaves;
        auto takeSmallest = [&] {
            if (nextLeaf < leaves && (nextInner >= nodes.size() || nodes[nextLeaf].weight <= nodes[nextInner].weight))
                return int(nextLeaf++);
            return int(nextInner++);
        };
        for (size_t made = 0; made + 1 < leaves; ++made) {
            const int a = takeSmallest(), b = takeSmallest();
            nodes.push_back({nodes[size_t(a)].weight + nodes[size_t(b)].weight, a, b, -1});
        }
        depth.assign(nodes.size(), 0);
        int maxDepth = 0;
        for (size_t i = nodes.size(); i-- > leaves;) { // parents come after their children
            for (int child : {nodes[i].left, nodes[i].right}) depth[size_t(child)] = depth[i] + 1;
        }
        for (size_t i = 0; i < leaves; ++i) maxDepth = std::max(maxDepth, depth[i]);
        if (maxDepth <= maxBits) break;
        // Too deep: flatten the distribution and build again (converges: equal weights give
        // depth ceil(log2 n) <= 9 here).
        for (std::uint32_t& v : f)
            if (v) v = (v >> 1) | 1;
    }
    std::fill(lengths, lengths + n, std::uint8_t(0));
    for (size_t i = 0; i < depth.size() && nodes[i].symbol >= 0; ++i) lengths[nodes[i].symbol] = std::uint8_t(depth[i]);
}

std::uint32_t reverseBits(std::uint32_t code, int bits) {
    std::uint32_t r = 0;
    for (int i = 0; i < bits; ++i, code >>= 1) r = (r << 1) | (code & 1);
    return r;
}

// Canonical codes (RFC 1951 3.2.2), bit-reversed because deflate sends them from the top bit
// while the bit writer fills bytes from the bottom.
void canonicalCodes(const std::uint8_t* lengths, int n, std::uint32_t* codes) {
    int count[16] = {};
    for (int s = 0; s < n; ++s) ++count[lengths[s]];
    count[0] = 0;
    std::uint32_t next[16] = {};
    for (int bits = 1, code = 0; bits < 16; ++bits) {
        code = (code + count[bits - 1]) << 1;
        next[bits] = std::uint32_t(code);
    }
    for (int s = 0; s < n; ++s)
        codes[s] = lengths[s] ? reverseBits(next[lengths[s]]++, lengths[s]) : 0;
}

class BitWriter {
public:
    explicit BitWriter(std::uint8_t* at) : at_(at) {}
    // bits < 2^count, count <= 32.
    void put(std::uint32_t bits, unsigned count) {
        buffer_ |= std::uint64_t(bits) << fill_;
        fill_ += count;
        if (fill_ >= 32) {
            const std::uint32_t word = std::uint32_t(buffer_); // little-endian store
            std::memcpy(at_, &word, 4);
            at_ += 4;
            buffer_ >>= 32;
            fill_ -= 32;
        }
    }
    // Pads with zero bits to a byte boundary and writes out what is held.
    void alignToByte() {
        for (; fill_ > 0; fill_ = fill_ > 8 ? fill_ - 8 : 0, buffer_ >>= 8) *at_++ = std::uint8_t(buffer_);
    }
    // Writes out the whole bytes held; returns the bits left (fewer than 8) and their count.
    std::pair<std::uint32_t, unsigned> flushWholeBytes() {
        for (; fill_ >= 8; fill_ -= 8, buffer_ >>= 8) *at_++ = std::uint8_t(buffer_);
        return {std::uint32_t(buffer_), fill_};
    }
    std::uint8_t* at() const { return at_; } // the end of what is written: after flushWholeBytes()
    void writeBytes(const std::uint8_t* p, size_t n) { // after alignToByte()
        if (n) std::memcpy(at_, p, n);                   // (p may be null when n is 0)
        at_ += n;
    }

private:
    std::uint8_t* at_;
    std::uint64_t buffer_ = 0;
    unsigned fill_ = 0;
};

struct CodeLenOp {
    std::uint8_t symbol, extraBits, extra;
};

// The run-length form of the code lengths (symbols 16: repeat the previous 3-6 times, 17: 3-10
// zeros, 18: 11-138 zeros).
void runLengthCodeLengths(const std::uint8_t* lens, int n, std::vector<CodeLenOp>& ops) {
    ops.clear();
    for (int i = 0; i < n;) {
        const std::uint8_t len = lens[i];
        int run = 1;
        while (i + run < n && lens[i + run] == len) ++run;
        i += run;
        if (len == 0) {
            for (; run >= 11; run -= std::min(run, 138)) ops.push_back({18, 7, std::uint8_t(std::min(run, 138) - 11)});
            if (run >= 3) {
                ops.push_back({17, 3, std::uint8_t(run - 3)});
                run = 0;
            }
        } else {
            ops.push_back({len, 0, 0});
            --run;
            for (; run >= 3; run -= std::min(run, 6)) ops.push_back({16, 2, std::uint8_t(std::min(run, 6) - 3)});
        }
        for (; run > 0; --run) ops.push_back({len, 0, 0});
    }
}


} // namespace

// Tokens of data[begin, end): copies from the row above (stride) or the pixel to the left, at
// most to `end`, else literals. Reads data[begin - max(stride, pixel), end) only.
void RowDeflater::tokenize(const std::uint8_t* data, size_t begin, size_t end, size_t stride, size_t pixel) {
    size_t pos = begin;
    while (pos < end) {
#if defined(__SSE2__)
        // Literals 14 at a time: the 16-byte masks of equal bytes (row above, pixel left) show
        // where the next 3-byte copy starts; every byte before it is a literal. Byte by byte,
        // each literal cost two mispredicted branches.
        if (pos + 16 <= end) {
            const unsigned up = stride && pos >= stride ? equalMask(data + pos, data + pos - stride) : 0;
            const unsigned left = pixel && pos >= pixel ? equalMask(data + pos, data + pos - pixel) : 0;
            const unsigned starts = ((up & up >> 1 & up >> 2) | (left & left >> 1 & left >> 2)) & 0x3fffu;
            const unsigned literals = starts ? unsigned(__builtin_ctz(starts)) : 14u;
            for (unsigned k = 0; k < literals; ++k) tokens_.push_back(data[pos++]);
            if (!starts) continue;
        }
#endif
        const size_t max = std::min(end - pos, kMaxMatch);
        const size_t up = stride && pos >= stride ? commonPrefix(data + pos, data + pos - stride, max) : 0;
        const size_t left = pixel && pos >= pixel && up < max ? commonPrefix(data + pos, data + pos - pixel, max) : 0;
        const size_t len = std::max(up, left);
        if (len < kMinMatch) {
            tokens_.push_back(data[pos++]);
            continue;
        }
        tokens_.push_back(kMatchFlag | (left > up ? kPixelCopy : 0) | std::uint32_t(len));
        pos += len;
    }
}

void RowDeflater::compress(const std::uint8_t* data, size_t size, size_t stride, size_t pixel,
                           std::vector<std::uint8_t>& out) {
    if (stride > kWindow) stride = 0;
    if (pixel > kWindow) pixel = 0;
    tokens_.clear();
    tokenize(data, 0, size, stride, pixel);
    rows_ = 0; // nothing to reuse from this call
    pieceTokens_.clear();
    encodeTokens(data, stride, pixel, std::uint32_t(libdeflate_adler32(1, data, size)), out);
}

void RowDeflater::compressRows(std::uint8_t* buffer, size_t rows, size_t stride, size_t pixel, const MakeBytes& make,
                               std::vector<std::uint8_t>& out, const Changed* changed) {
    const size_t windowStride = stride > kWindow ? 0 : stride, windowPixel = pixel > kWindow ? 0 : pixel;
    // A row's pieces: the filter byte and the first piece's pixels, then a piece's pixels each,
    // the last one shorter; whole pixels, as close to a longest copy (258 bytes) as they can be,
    // so that a run of background costs one copy a piece. Copies never cross a piece's end: its
    // tokens depend only on its bytes, those above it and the pixel before it.
    const size_t piece = pixel && pixel <= kMaxMatch ? kMaxMatch / pixel * pixel : kMaxMatch;
    std::vector<size_t>& cuts = cuts_;
    cuts.clear();
    for (size_t b = 0; b < stride; b = b == 0 ? std::min(stride, 1 + piece) : std::min(stride, b + piece)) cuts.push_back(b);
    cuts.push_back(stride);
    const size_t perRow = cuts.size() - 1, pieces = rows * perRow;
    const bool reuse = changed && rows == rows_ && stride == stride_ && pixel == pixel_ && pieceTokens_.size() == pieces + 1;

    // Which pieces' bytes changed (to be made again), and which pieces' tokens (those, and the
    // ones below them or right of them).
    std::vector<std::uint8_t>& made = madeFlags_;
    made.assign(pieces, 1);
    if (reuse)
        for (size_t r = 0; r < rows; ++r)
            for (size_t j = 0; j < perRow; ++j) made[r * perRow + j] = (*changed)(r, cuts[j], cuts[j + 1]) ? 1 : 0;
    auto retokenize = [&](size_t r, size_t j) {
        const size_t k = r * perRow + j;
        if (made[k]) return true;
        if (r > 0 && made[k - perRow]) return true;
        return k > 0 && made[k - 1]; // the pixel before: the piece to the left, or the row above's last
    };

    oldTokens_.swap(tokens_);
    oldPieceTokens_.swap(pieceTokens_);
    tokens_.clear();
    pieceTokens_.assign(pieces + 1, 0);
    for (size_t r = 0; r < rows; ++r) {
        std::uint8_t* row = buffer + r * stride;
        // Runs of pieces to be made go to `make` as one range (a whole row when nothing is reused).
        for (size_t j = 0; j < perRow;) {
            if (!made[r * perRow + j]) {
                ++j;
                continue;
            }
            size_t e = j;
            while (e < perRow && made[r * perRow + e]) ++e;
            make(r, cuts[j], cuts[e], row + cuts[j]);
            j = e;
        }
        for (size_t j = 0; j < perRow; ++j) {
            const size_t k = r * perRow + j, b = r * stride + cuts[j], e = r * stride + cuts[j + 1];
            pieceTokens_[k] = std::uint32_t(tokens_.size());
            if (reuse && !retokenize(r, j)) {
                tokens_.insert(tokens_.end(), oldTokens_.begin() + oldPieceTokens_[k], oldTokens_.begin() + oldPieceTokens_[k + 1]);
            } else {
                tokenize(buffer, b, e, windowStride, windowPixel);
            }
        }
    }
    pieceTokens_[pieces] = std::uint32_t(tokens_.size());
    rows_ = rows;
    stride_ = stride;
    pixel_ = pixel;
    // One pass over the whole buffer (SIMD, ~0.3 ms a 1080p frame): cheaper than an Adler-32 a
    // piece combined, for a whole frame, and about the same for a sequence's.
    encodeTokens(buffer, windowStride, windowPixel, std::uint32_t(libdeflate_adler32(1, buffer, rows * stride)), out);
}

void RowDeflater::encodeTokens(const std::uint8_t* data, size_t stride, size_t pixel, std::uint32_t adler,
                               std::vector<std::uint8_t>& out) {
    const auto& lengthSym = lengthSymbols();
    const int strideSym = stride ? distanceSymbol(stride) : 0, pixelSym = pixel ? distanceSymbol(pixel) : 0;

    out.push_back(0x78); // zlib header: deflate, 32 KiB window, "fastest" (RFC 1950)
    out.push_back(0x01);
    size_t pos = 0, next = 0; // the block's first byte, its first token
    std::vector<CodeLenOp> ops;
    unsigned pendingBits = 0; // bits of the previous block not yet in `out` (held by the writer)
    std::uint64_t pendingValue = 0;
    do {
        // 1. One block's tokens, their symbol counts and the bytes they stand for.
        const size_t blockStart = pos, first = next, count = std::min(tokens_.size() - first, kBlockTokens);
        next = first + count;
        std::uint32_t litFreq[kLitLenSymbols] = {}, distFreq[kDistSymbols] = {};
        for (size_t t = first; t < next; ++t) {
            const std::uint32_t token = tokens_[t];
            if (!(token & kMatchFlag)) {
                ++litFreq[token];
                ++pos;
                continue;
            }
            const size_t len = token & 0xffff;
            ++litFreq[lengthSym[len].symbol];
            ++distFreq[token & kPixelCopy ? pixelSym : strideSym];
            pos += len;
        }
        const bool last = next >= tokens_.size();
        ++litFreq[256]; // end of block
        // 2. Codes for this block.
        std::uint8_t lens[kLitLenSymbols + kDistSymbols];
        huffmanLengths(litFreq, kLitLenSymbols, 15, lens);
        huffmanLengths(distFreq, kDistSymbols, 15, lens + kLitLenSymbols);
        int nlit = kLitLenSymbols, ndist = kDistSymbols;
        while (nlit > 257 && lens[nlit - 1] == 0) --nlit;
        while (ndist > 1 && lens[kLitLenSymbols + ndist - 1] == 0) --ndist;
        std::uint8_t sent[kLitLenSymbols + kDistSymbols]; // the lengths as sent: lit/len, then dist
        std::memcpy(sent, lens, size_t(nlit));
        std::memcpy(sent + nlit, lens + kLitLenSymbols, size_t(ndist));
        runLengthCodeLengths(sent, nlit + ndist, ops);
        std::uint32_t clFreq[kCodeLenSymbols] = {};
        for (const CodeLenOp& op : ops) ++clFreq[op.symbol];
        std::uint8_t clLens[kCodeLenSymbols];
        huffmanLengths(clFreq, kCodeLenSymbols, 7, clLens);
        int nclen = kCodeLenSymbols;
        while (nclen > 4 && clLens[kCodeLenOrder[nclen - 1]] == 0) --nclen;

        // 3. Its size coded, against its size stored; the smaller is written.
        std::uint64_t bits = 3 + 5 + 5 + 4 + 3 * std::uint64_t(nclen);
        for (const CodeLenOp& op : ops) bits += clLens[op.symbol] + op.extraBits;
        for (int s = 0; s < kLitLenSymbols; ++s)
            bits += std::uint64_t(litFreq[s]) * (lens[s] + (s >= 257 ? kLengthExtra[s - 257] : 0));
        for (int s = 0; s < kDistSymbols; ++s) bits += std::uint64_t(distFreq[s]) * (lens[kLitLenSymbols + s] + kDistExtra[s]);
        const size_t bytes = pos - blockStart;
        const std::uint64_t storedBits = 8 * (bytes + 5 * ((bytes + 65534) / 65535 + 1));
        const size_t at = out.size();
        out.resize(at + std::min<std::uint64_t>(bits, storedBits) / 8 + 16 + bytes / 65535 * 5);
        BitWriter w(out.data() + at);
        w.put(std::uint32_t(pendingValue), pendingBits);
        if (bits <= storedBits) {
            std::uint32_t codes[kLitLenSymbols + kDistSymbols], clCodes[kCodeLenSymbols];
            canonicalCodes(lens, kLitLenSymbols, codes);
            canonicalCodes(lens + kLitLenSymbols, kDistSymbols, codes + kLitLenSymbols);
            canonicalCodes(clLens, kCodeLenSymbols, clCodes);
            w.put(last ? 1 : 0, 1);
            w.put(2, 2); // dynamic Huffman
            w.put(std::uint32_t(nlit - 257), 5);
            w.put(std::uint32_t(ndist - 1), 5);
            w.put(std::uint32_t(nclen - 4), 4);
            for (int i = 0; i < nclen; ++i) w.put(clLens[kCodeLenOrder[i]], 3);
            for (const CodeLenOp& op : ops) {
                w.put(clCodes[op.symbol], clLens[op.symbol]);
                if (op.extraBits) w.put(op.extra, op.extraBits);
            }
            const std::uint32_t* distCodes = codes + kLitLenSymbols;
            const std::uint8_t* distLens = lens + kLitLenSymbols;
            // A match's distance code with its extra bits, for each of the two distances.
            const std::uint32_t strideCode = distCodes[strideSym] | std::uint32_t(stride - kDistBase[strideSym]) << distLens[strideSym];
            const unsigned strideBits = distLens[strideSym] + kDistExtra[strideSym];
            const std::uint32_t pixelCode = distCodes[pixelSym] | std::uint32_t(pixel - kDistBase[pixelSym]) << distLens[pixelSym];
            const unsigned pixelBits = distLens[pixelSym] + kDistExtra[pixelSym];
            for (size_t t = first; t < next; ++t) {
                const std::uint32_t token = tokens_[t];
                if (!(token & kMatchFlag)) {
                    w.put(codes[token], lens[token]);
                    continue;
                }
                const LengthSymbol& ls = lengthSym[token & 0xffff];
                w.put(codes[ls.symbol] | std::uint32_t(ls.extra) << lens[ls.symbol], lens[ls.symbol] + ls.extraBits);
                if (token & kPixelCopy) w.put(pixelCode, pixelBits);
                else w.put(strideCode, strideBits);
            }
            w.put(codes[256], lens[256]);
        } else {
            // Stored blocks of at most 65535 bytes, each byte-aligned after its 3 header bits.
            for (size_t done = 0; done < bytes || bytes == 0;) {
                const size_t n = std::min<size_t>(bytes - done, 65535);
                w.put(last && done + n == bytes ? 1 : 0, 1);
                w.put(0, 2);
                w.alignToByte();
                const std::uint8_t header[4] = {std::uint8_t(n), std::uint8_t(n >> 8), std::uint8_t(~n), std::uint8_t(~n >> 8)};
                w.writeBytes(header, 4);
                w.writeBytes(data + blockStart + done, n);
                done += n;
                if (bytes == 0) break;
            }
        }
        if (last) w.alignToByte();
        // A block need not end on a byte boundary: the bits of its last byte go on with the next.
        const auto [held, heldBits] = w.flushWholeBytes();
        pendingValue = held;
        pendingBits = heldBits;
        out.resize(size_t(w.at() - out.data()));
    } while (next < tokens_.size());

    const std::uint8_t tail[4] = {std::uint8_t(adler >> 24), std::uint8_t(adler >> 16), std::uint8_t(adler >> 8),
                                  std::uint8_t(adler)};
    out.insert(out.end(), tail, tail + 4);
}

} // namespace slerpviz
