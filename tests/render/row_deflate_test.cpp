// RowDeflater against two independent decoders (stb_image's inflate and libdeflate's), on inputs
// that take each of its paths: matches from the row above and the pixel to the left, literals,
// stored blocks, many blocks, Huffman codes that must be length-limited, and the edge sizes.
#include "output/row_deflate.hpp"

#include <gtest/gtest.h>
#include <libdeflate.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

namespace slerpviz {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes compress(const Bytes& in, size_t stride, size_t pixel) {
    RowDeflater d;
    Bytes out;
    d.compress(in.data(), in.size(), stride, pixel, out);
    return out;
}

// Decodes with both decoders; fails the test unless both give back `want` exactly.
void expectRoundTrip(const Bytes& in, const Bytes& z) {
    libdeflate_decompressor* dec = libdeflate_alloc_decompressor();
    Bytes back(in.size() + 1);
    size_t got = 0;
    const libdeflate_result r = libdeflate_zlib_decompress(dec, z.data(), z.size(), back.data(), back.size(), &got);
    libdeflate_free_decompressor(dec);
    ASSERT_EQ(r, LIBDEFLATE_SUCCESS) << "libdeflate rejects the stream";
    ASSERT_EQ(got, in.size());
    back.resize(got);
    EXPECT_TRUE(back == in) << "libdeflate decodes other bytes";

    int len = 0;
    char* s = stbi_zlib_decode_malloc_guesssize_headerflag(reinterpret_cast<const char*>(z.data()), int(z.size()),
                                                           int(in.size()) + 1, &len, /*parse_header=*/1);
    ASSERT_NE(s, nullptr) << "stb rejects the stream";
    const Bytes viaStb(s, s + len);
    std::free(s);
    EXPECT_TRUE(viaStb == in) << "stb decodes other bytes (" << len << " of " << in.size() << ")";
}

// A synthetic frame like the renderer's: PNG rows (filter byte 0, then RGB) of a flat background
// with a shaded disc, some noise, and runs of identical rows.
Bytes frameRows(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    const size_t stride = size_t(w) * 3 + 1;
    Bytes rows(stride * size_t(h));
    for (int y = 0; y < h; ++y) {
        std::uint8_t* r = &rows[stride * size_t(y)];
        r[0] = 0;
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = r + 1 + 3 * x;
            const float dx = float(x - w / 2), dy = float(y - h / 2), d2 = dx * dx + dy * dy, r2 = float(w * w) / 9.0f;
            if (d2 < r2) {
                p[0] = std::uint8_t(40 + 100 * d2 / r2);
                p[1] = std::uint8_t(60 + y / 8);
                p[2] = std::uint8_t(200 - 50 * d2 / r2);
            } else {
                p[0] = 28, p[1] = 30, p[2] = 36;
            }
            if (rng() % 97 == 0) p[rng() % 3] = std::uint8_t(rng()); // a stray pixel now and then
        }
    }
    return rows;
}

TEST(RowDeflater, FramesRoundTripAndShrink) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const int w = 50 + int(seed) * 37, h = 40 + int(seed) * 23;
        const Bytes in = frameRows(w, h, seed);
        const Bytes z = compress(in, size_t(w) * 3 + 1, 3);
        expectRoundTrip(in, z);
        EXPECT_LT(z.size(), in.size() / 2) << "seed " << seed; // background and row copies (measured: ~1/3)
    }
}

TEST(RowDeflater, FlatImageIsAlmostNothing) {
    const int w = 640, h = 480;
    Bytes in(size_t(w * 3 + 1) * h);
    for (size_t i = 0; i < in.size(); ++i) in[i] = (i % size_t(w * 3 + 1)) == 0 ? 0 : std::uint8_t(17 + (i % size_t(w * 3 + 1) - 1) % 3);
    const Bytes z = compress(in, size_t(w) * 3 + 1, 3);
    expectRoundTrip(in, z);
    EXPECT_LT(z.size(), in.size() / 100); // 258-byte copies: ~3 bytes each
}

// Noise does not compress: the blocks go out stored, and the stream is barely larger than its input.
TEST(RowDeflater, NoiseGoesOutStored) {
    std::mt19937 rng(7);
    Bytes in(300000);
    for (std::uint8_t& b : in) b = std::uint8_t(rng());
    const Bytes z = compress(in, 1201, 4);
    expectRoundTrip(in, z);
    EXPECT_LE(z.size(), in.size() + in.size() / 65535 * 5 + 5 * 12 + 6);
}

// Literal frequencies growing like the Fibonacci numbers give a Huffman tree deeper than the
// 15 bits deflate allows: the codes must be limited, and still decode.
TEST(RowDeflater, DeepHuffmanTreesAreLimitedTo15Bits) {
    Bytes in;
    std::uint64_t a = 1, b = 1;
    for (int sym = 0; sym < 26; ++sym) {
        for (std::uint64_t i = 0; i < a; ++i) in.push_back(std::uint8_t(sym * 9 + 1));
        const std::uint64_t c = a + b;
        a = b;
        b = c;
    }
    std::shuffle(in.begin(), in.end(), std::mt19937(3)); // no runs: literals only
    const Bytes z = compress(in, 0, 0);
    expectRoundTrip(in, z);
    EXPECT_LT(z.size(), in.size() / 2); // coded, not stored: the skew makes it compressible
}

TEST(RowDeflater, EdgeSizesAndDistances) {
    for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(3), size_t(4), size_t(259), size_t(70000)}) {
        Bytes in(n);
        for (size_t i = 0; i < n; ++i) in[i] = std::uint8_t(i * 7 / 5);
        for (auto [stride, pixel] : {std::pair<size_t, size_t>{0, 0}, {1, 1}, {5, 3}, {32768, 4}, {40000, 3}, {3, 40000}}) {
            SCOPED_TRACE(testing::Message() << "n " << n << " stride " << stride << " pixel " << pixel);
            expectRoundTrip(in, compress(in, stride, pixel));
        }
    }
}

// Many blocks (each holds at most 32768 tokens), with the bits of one block's end carried into
// the next: a long input of short runs and literals, in random mixtures of both.
TEST(RowDeflater, ManyBlocksChainBitExactly) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 20; ++trial) {
        Bytes in;
        const size_t n = 100000 + rng() % 200000;
        while (in.size() < n) {
            const std::uint8_t v = std::uint8_t(rng() % (trial % 2 ? 4 : 256));
            const size_t run = rng() % (trial % 3 ? 3 : 12) + 1;
            in.insert(in.end(), run, v);
        }
        const size_t stride = 1 + rng() % 8000, pixel = 1 + rng() % 4;
        SCOPED_TRACE(testing::Message() << "trial " << trial << " n " << n);
        expectRoundTrip(in, compress(in, stride, pixel));
    }
}

// Rows made on demand: each row made once, whole and in order, and the stream decodes to them.
TEST(RowDeflater, RowsMadeOnDemandOnceEachInOrder) {
    for (auto [w, h] : {std::pair{97, 61}, std::pair{1, 1}, std::pair{400, 3}, std::pair{2000, 40}}) {
        const Bytes in = frameRows(w, h, unsigned(w));
        const size_t stride = size_t(w) * 3 + 1;
        Bytes buffer(in.size(), 0xcd), z;
        std::vector<size_t> made;
        RowDeflater d;
        d.compressRows(buffer.data(), size_t(h), stride, 3, [&](size_t r, size_t from, size_t to, std::uint8_t* at) {
            EXPECT_EQ(from, 0u);
            EXPECT_EQ(to, stride);
            made.push_back(r);
            std::copy_n(in.begin() + std::ptrdiff_t(r * stride), stride, at);
        }, z);
        std::vector<size_t> order(static_cast<size_t>(h));
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        EXPECT_EQ(made, order);
        expectRoundTrip(in, z);
    }
}

// A sequence's frame with what changed since the one before: the same stream as a fresh
// encoder's, byte for byte, having made again only a part of the rows; over random frames, some
// of noise (stored blocks), random changed rectangles (pixels changed anywhere inside them), RGB
// and RGBA, odd widths.
TEST(RowDeflater, WhatChangedGivesTheFreshStream) {
    std::mt19937 rng(23);
    for (int trial = 0; trial < 24; ++trial) {
        const size_t ch = trial % 3 == 0 ? 4 : 3;
        const int w = 40 + int(rng() % 400), h = 20 + int(rng() % 120);
        const size_t stride = size_t(w) * ch + 1;
        auto frame = [&](unsigned seed) {
            const Bytes rgb = frameRows(w, h, seed); // filter byte + RGB; widen to RGBA when asked
            Bytes rows(stride * size_t(h));
            for (int y = 0; y < h; ++y) {
                rows[stride * size_t(y)] = 0;
                for (int x = 0; x < w; ++x)
                    for (size_t c = 0; c < ch; ++c)
                        rows[stride * size_t(y) + 1 + size_t(x) * ch + c] =
                            c < 3 ? rgb[(size_t(w) * 3 + 1) * size_t(y) + 1 + size_t(x) * 3 + c] : 255;
            }
            return rows;
        };
        Bytes a = frame(unsigned(trial));
        if (trial % 4 == 3) // noise: it goes out in stored blocks
            for (size_t i = 0; i < a.size(); ++i) a[i] = i % stride == 0 ? 0 : std::uint8_t(rng());
        Bytes b = a;
        struct Rect {
            int x0, y0, x1, y1;
        };
        std::vector<Rect> rects;
        for (int k = int(rng() % 4); k >= 0; --k) {
            const int x0 = int(rng() % unsigned(w)), y0 = int(rng() % unsigned(h));
            const Rect r{x0, y0, std::min(w, x0 + 1 + int(rng() % 90)), std::min(h, y0 + 1 + int(rng() % 30))};
            rects.push_back(r);
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x)
                    if (rng() % 3) b[stride * size_t(y) + 1 + size_t(x) * ch + rng() % 3] = std::uint8_t(rng());
        }
        auto copyFrom = [&](const Bytes& src, size_t& madeBytes) {
            return [&src, &madeBytes, stride](size_t r, size_t from, size_t to, std::uint8_t* at) {
                madeBytes += to - from;
                std::copy(src.begin() + std::ptrdiff_t(r * stride + from), src.begin() + std::ptrdiff_t(r * stride + to), at);
            };
        };
        const RowDeflater::Changed changed = [&](size_t row, size_t from, size_t to) {
            const int x0 = from == 0 ? 0 : int((from - 1) / ch), x1 = int((to - 1) / ch);
            for (const Rect& r : rects)
                if (r.y0 <= int(row) && int(row) < r.y1 && r.x0 < x1 && r.x1 > x0) return true;
            return false;
        };
        RowDeflater seq, fresh;
        Bytes buffer(a.size()), freshBuffer(a.size()), first, second, want;
        size_t madeA = 0, madeB = 0, madeFresh = 0;
        seq.compressRows(buffer.data(), size_t(h), stride, ch, copyFrom(a, madeA), first);
        seq.compressRows(buffer.data(), size_t(h), stride, ch, copyFrom(b, madeB), second, &changed);
        fresh.compressRows(freshBuffer.data(), size_t(h), stride, ch, copyFrom(b, madeFresh), want);
        SCOPED_TRACE(testing::Message() << "trial " << trial << ": " << w << "x" << h << "x" << ch << ", " << rects.size() << " rects");
        EXPECT_TRUE(second == want) << second.size() << " vs " << want.size() << " bytes";
        EXPECT_EQ(madeA, a.size());
        EXPECT_LT(madeB, a.size());
        expectRoundTrip(b, second);
    }
}

// A piece's first pixel copies the pixel before it, in the piece to its left: when that one
// changes, the piece must be tokenized again although its own bytes did not change. Rows of
// different flat colours, so that copies from the left are the only ones.
TEST(RowDeflater, WhatChangedReachesThePieceToTheRight) {
    const int w = 200, h = 12;
    const size_t stride = size_t(w) * 3 + 1;
    Bytes a(stride * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) a[stride * size_t(y) + 1 + size_t(x) * 3 + size_t(c)] = std::uint8_t(20 * y + 7 * c);
    Bytes b = a;
    b[stride * 5 + 1 + 63 * 3] ^= 0x55; // pixel 63 of row 5: the last of the row's first piece
    auto copy = [stride](const Bytes& src) {
        return [&src, stride](size_t r, size_t from, size_t to, std::uint8_t* at) {
            std::copy(src.begin() + std::ptrdiff_t(r * stride + from), src.begin() + std::ptrdiff_t(r * stride + to), at);
        };
    };
    const RowDeflater::Changed changed = [&](size_t row, size_t from, size_t to) {
        const int x0 = from == 0 ? 0 : int((from - 1) / 3), x1 = int((to - 1) / 3);
        return row == 5 && x0 <= 63 && 63 < x1;
    };
    RowDeflater seq, fresh;
    Bytes buffer(a.size()), freshBuffer(a.size()), first, second, want;
    seq.compressRows(buffer.data(), h, stride, 3, copy(a), first);
    seq.compressRows(buffer.data(), h, stride, 3, copy(b), second, &changed);
    fresh.compressRows(freshBuffer.data(), h, stride, 3, copy(b), want);
    EXPECT_TRUE(second == want);
    expectRoundTrip(b, second);
}

// `changed` is ignored when the geometry differs from the previous call's (nothing to reuse).
TEST(RowDeflater, WhatChangedNeedsTheSameGeometry) {
    const Bytes a = frameRows(64, 40, 1), b = frameRows(80, 40, 2);
    RowDeflater d;
    Bytes buffer(std::max(a.size(), b.size())), z1, z2;
    auto copy = [](const Bytes& src, size_t stride) {
        return [&src, stride](size_t r, size_t from, size_t to, std::uint8_t* at) {
            std::copy(src.begin() + std::ptrdiff_t(r * stride + from), src.begin() + std::ptrdiff_t(r * stride + to), at);
        };
    };
    d.compressRows(buffer.data(), 40, 64 * 3 + 1, 3, copy(a, 64 * 3 + 1), z1);
    const RowDeflater::Changed nothing = [](size_t, size_t, size_t) { return false; };
    d.compressRows(buffer.data(), 40, 80 * 3 + 1, 3, copy(b, 80 * 3 + 1), z2, &nothing);
    expectRoundTrip(b, z2);
}

TEST(RowDeflater, AppendsToWhatIsThere) {
    const Bytes in = frameRows(64, 48, 2);
    Bytes out = {1, 2, 3};
    RowDeflater d;
    d.compress(in.data(), in.size(), 64 * 3 + 1, 3, out);
    ASSERT_GT(out.size(), 3u);
    EXPECT_EQ(out[0], 1);
    expectRoundTrip(in, Bytes(out.begin() + 3, out.end()));
    Bytes again; // the same deflater again: the same stream (nothing of the previous call leaks in)
    d.compress(in.data(), in.size(), 64 * 3 + 1, 3, again);
    EXPECT_TRUE(again == Bytes(out.begin() + 3, out.end()));
}

} // namespace
} // namespace slerpviz
