// The --frames path's raw readback (OffscreenTarget::readRawInto: GL's rows bottom-up, alpha
// kept) through the PNG encoder: the same pixels as the flipped readback, RGB, and a full HD
// frame deflated within reach of a general compressor.
#include "gl_env.hpp"

#include "output/png.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace slerpviz::test {
namespace {

// The --frames path reads GL's rows as they are (bottomUp) and lets the encoder flip them and
// drop alpha: its PNG has the same pixels as the flipped readback's, and is RGB.
// The default lesson without panels at h, no MSAA, read back both ways.
struct TwoReadbacks {
    FrameData f;
    Image top, raw; // readback() (top-down) and readRawInto() (GL's rows)
};
TwoReadbacks drawDefaultLesson(int width, int height, double h) {
    SceneState s;
    s.showUi = false;
    s.h = h;
    TwoReadbacks r{buildFrame(s, width, height), {}, {}};
    OffscreenTarget target(width, height, 0);
    target.bind();
    sharedRenderer()->draw(r.f);
    r.top = target.readback();
    target.readRawInto(r.raw);
    return r;
}

TEST(RawReadback, EncodesToTheSamePixelsAsTheFlippedReadback) {
    SLERPVIZ_REQUIRE_GL();
    const auto [f, top, raw] = drawDefaultLesson(160, 90, SceneState{}.h);
    ASSERT_TRUE(raw.bottomUp);
    ASSERT_EQ(raw.rgba.size(), top.rgba.size());
    const size_t row = size_t(f.width) * 4;
    for (int yy = 0; yy < f.height; ++yy)
        for (size_t x = 0; x < row; x += 4)
            for (size_t c = 0; c < 3; ++c)
                ASSERT_EQ(raw.rgba[size_t(f.height - 1 - yy) * row + x + c], top.rgba[size_t(yy) * row + x + c]);
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::string a = (dir / "slerpviz-raw-test-a.png").string(), b = (dir / "slerpviz-raw-test-b.png").string();
    ASSERT_EQ(writePngAtomic(a, raw), "");
    ASSERT_EQ(writePngAtomic(b, top), "");
    PngEncoder enc;
    const std::vector<std::uint8_t>& bytes = enc.encode(raw);
    ASSERT_GT(bytes.size(), 26u);
    EXPECT_EQ(bytes[25], 2); // IHDR colour type: RGB
    Image da, db;
    ASSERT_TRUE(loadPng(a, da));
    ASSERT_TRUE(loadPng(b, db));
    EXPECT_EQ(da.rgba, db.rgba);
    std::filesystem::remove(a);
    std::filesystem::remove(b);
}

// What a sequence writes: a 1920x1080 frame of the default lesson, PNG-encoded with the
// row-copy deflater, decodes to the frame, and is within 1.35x of what a general compressor at
// its fastest level makes of the same rows (measured: 1.2x; a broken row-above copy: ~2x).
TEST(RawReadback, AFullHdFrameDeflatesNearAGeneralCompressor) {
    SLERPVIZ_REQUIRE_GL();
    const auto [f, top, raw] = drawDefaultLesson(1920, 1080, 0.4);
    PngEncoder enc;
    const std::vector<std::uint8_t> png = enc.encode(raw);
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "slerpviz-deflate-test.png";
    ASSERT_EQ(writeFileAtomic(file.string(), png), "");
    Image back;
    ASSERT_TRUE(loadPng(file.string(), back));
    std::filesystem::remove(file);
    ASSERT_EQ(back.rgba.size(), top.rgba.size());
    EXPECT_TRUE(back.rgba == top.rgba);

    const size_t row = size_t(f.width) * 3 + 1;
    std::vector<std::uint8_t> rows(row * size_t(f.height));
    for (size_t y = 0; y < size_t(f.height); ++y)
        for (size_t x = 0; x < size_t(f.width); ++x)
            std::memcpy(&rows[row * y + 1 + 3 * x], &top.rgba[(y * size_t(f.width) + x) * 4], 3);
    libdeflate_compressor* c = libdeflate_alloc_compressor(1);
    std::vector<std::uint8_t> general(libdeflate_zlib_compress_bound(c, rows.size()));
    const size_t generalSize = libdeflate_zlib_compress(c, rows.data(), rows.size(), general.data(), general.size());
    libdeflate_free_compressor(c);
    const size_t idat = png.size() - 8 - 25 - 12 - 12; // signature, IHDR, IDAT's frame, IEND
    EXPECT_LT(double(idat), 1.35 * double(generalSize)) << idat << " vs " << generalSize;
    std::printf("1920x1080 frame: deflated to %zu bytes, libdeflate level 1: %zu (%.2fx)\n", idat, generalSize,
                double(idat) / double(generalSize));
}

} // namespace
} // namespace slerpviz::test
