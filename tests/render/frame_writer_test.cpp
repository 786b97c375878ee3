// FrameWriter on its own (no GL): frames queued from the drawing thread are written, each to its
// own name, as PNGs that decode to the images given; the lowest-numbered failure is the one
// reported and later frames are refused; images come back for reuse; and one encoder thread that
// redoes only what changed since the frame before writes the bytes a fresh encoder would.
#include "output/frame_writer.hpp"
#include "output/image_file.hpp"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace slerpviz {
namespace {

namespace fs = std::filesystem;

// A 64x48 opaque image whose pixels depend on k (a frame of a sequence: frame k).
Image frameImage(int k) {
    Image img;
    img.width = 64;
    img.height = 48;
    img.rgba.resize(size_t(img.width) * size_t(img.height) * 4);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            std::uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
            p[0] = std::uint8_t(x * 4 + k), p[1] = std::uint8_t(y * 5), p[2] = std::uint8_t(k * 30), p[3] = 255;
        }
    return img;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool decodesTo(const fs::path& png, const Image& want) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(png.string().c_str(), &w, &h, &n, 4);
    if (!data) return false;
    const bool same = w == want.width && h == want.height &&
                      std::equal(want.rgba.begin(), want.rgba.end(), data);
    stbi_image_free(data);
    return same;
}

class FrameWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("slerpviz_frame_writer_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string name(int k) const { return (dir / ("f_" + std::to_string(k) + ".png")).string(); }
    fs::path dir;
};

TEST_F(FrameWriterTest, EveryFrameIsWrittenToItsNameOnAnyNumberOfThreads) {
    for (const int threads : {1, 3}) {
        FrameWriter w(threads);
        for (int k = 0; k < 8; ++k) {
            Image img = w.takeImage();
            img = frameImage(k + 10 * threads);
            ASSERT_TRUE(w.submit(k, name(k), std::move(img)));
        }
        EXPECT_EQ(w.finish(), "");
        for (int k = 0; k < 8; ++k) EXPECT_TRUE(decodesTo(name(k), frameImage(k + 10 * threads))) << threads << " " << k;
        for (const auto& e : fs::directory_iterator(dir))
            EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    }
}

TEST_F(FrameWriterTest, TheLowestFailingFrameIsReportedAndLaterFramesAreRefused) {
    FrameWriter w(2);
    bool refused = false;
    for (int k = 0; k < 40 && !refused; ++k) {
        // Frame 3 cannot be written (its folder does not exist), nor can frame 5.
        const std::string path = k == 3 || k == 5 ? (dir / "missing" / "f.png").string() : name(k);
        refused = !w.submit(k, path, frameImage(k));
    }
    const std::string err = w.finish();
    EXPECT_NE(err.find("missing"), std::string::npos) << err;
    EXPECT_FALSE(w.outOfMemory());
    EXPECT_TRUE(refused) << "submit went on accepting frames after a failure";
    EXPECT_TRUE(decodesTo(name(0), frameImage(0)));
    EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST_F(FrameWriterTest, ImagesComeBackWithTheirStorage) {
    FrameWriter w(1);
    ASSERT_TRUE(w.submit(0, name(0), frameImage(0)));
    ASSERT_EQ(w.finish(), "");
    const Image again = w.takeImage();
    EXPECT_GE(again.rgba.capacity(), size_t(64 * 48 * 4)) << "a written frame's buffer is reused";
}

// With one thread a frame that says what changed since the one before (changedSincePrevious) is
// encoded by redoing only that; the file must be the bytes a fresh encoder makes of the frame.
TEST_F(FrameWriterTest, OneEncoderRedoingWhatChangedWritesAFreshEncodersBytes) {
    FrameWriter w(1);
    Image first = frameImage(1);
    first.sequenceFrame = 0;
    ASSERT_TRUE(w.submit(0, name(0), first));
    Image second = frameImage(1);
    for (int y = 10; y < 20; ++y) // a block of rows 10..19, columns 8..23 changes
        for (int x = 8; x < 24; ++x) second.rgba[(size_t(y) * 64 + size_t(x)) * 4 + 2] = 7;
    second.sequenceFrame = 1;
    second.changedSincePrevious = std::vector<PixelRect>{{8, 10, 24, 20}};
    const Image secondCopy = second;
    ASSERT_TRUE(w.submit(1, name(1), second));
    ASSERT_EQ(w.finish(), "");
    ImageEncoder fresh;
    Image plain = secondCopy;
    plain.changedSincePrevious.reset();
    plain.sequenceFrame = -1;
    const std::vector<std::uint8_t>& bytes = fresh.encode(plain, ImageFormat::Png);
    EXPECT_EQ(slurp(name(1)), std::string(bytes.begin(), bytes.end()));
    EXPECT_TRUE(decodesTo(name(1), secondCopy));
}

} // namespace
} // namespace slerpviz
