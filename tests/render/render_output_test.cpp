// `slerpviz render`'s outputs do what their names say: the format follows the extension (any
// case), a name that is no format is refused with the list, frame patterns in both conventions
// ({04} and %04d) with their folders made, the progress line, and --p on a sequence. The built
// executable (SLERPVIZ_EXE), small images and few frames.
#include "run_process.hpp"

#include "core/rotation.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using slerpviz::test::ProcessResult;
using slerpviz::test::runShell;
using slerpviz::test::shellQuote;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The format a file's first bytes say it is ("" for none of these).
std::string magic(const fs::path& p) {
    const std::string b = slurp(p);
    if (b.rfind("\x89PNG\r\n\x1a\n", 0) == 0) return "png";
    if (b.rfind("\xff\xd8\xff", 0) == 0) return "jpeg";
    if (b.rfind("GIF89a", 0) == 0 || b.rfind("GIF87a", 0) == 0) return "gif";
    if (b.size() > 8 && b.compare(4, 4, "ftyp") == 0) return "mp4";
    if (b.rfind("\x1a\x45\xdf\xa3", 0) == 0) return "webm";
    return "";
}

bool onPath(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

class RenderOutput : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("slerpviz-render-out-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
        // The GL tests skip without a context (a failure on CI): probe with a tiny image.
        if (render("--no-ui --size 16x16 --out probe.png").exitCode != 0) {
            const char* ci = std::getenv("CI");
            if (ci && std::string(ci) == "true") FAIL() << "no headless GL context on CI";
            GTEST_SKIP() << "no headless GL context";
        }
    }
    void TearDown() override { fs::remove_all(dir); }
    // render ARGS in dir (args quoted by the caller); env: "NAME=value " prefixes.
    ProcessResult render(const std::string& args, const std::string& env = "") const {
        return runShell("cd " + shellQuote(dir.string()) + " && " + env + shellQuote(SLERPVIZ_EXE) +
                        " render " + args);
    }
};

TEST_F(RenderOutput, TheFormatFollowsTheExtensionInAnyCase) {
    for (const auto& [name, format] :
         std::vector<std::pair<std::string, std::string>>{{"a.png", "png"},
                                                          {"b.PNG", "png"},
                                                          {"c.jpg", "jpeg"},
                                                          {"d.JPG", "jpeg"},
                                                          {"e.jpeg", "jpeg"},
                                                          {"f.JpEg", "jpeg"}}) {
        const ProcessResult r = render("--no-ui --size 48x32 --out " + name);
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
        EXPECT_EQ(magic(dir / name), format) << name;
    }
}

TEST_F(RenderOutput, ANameThatIsNoFormatIsRefusedWithTheList) {
    for (const char* name : {"x.bmp", "x", "x.png.txt", "x.", "frames/x_{04}"}) {
        const ProcessResult r = render(std::string("--no-ui --size 48x32 --out '") + name + "'");
        EXPECT_EQ(r.exitCode, 64) << name << ": " << r.err;
        EXPECT_NE(
            r.err.find("(the format follows the extension: .png, .jpg/.jpeg, .gif, .mp4 or .webm)"),
            std::string::npos)
            << name << ": " << r.err;
    }
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename() != "probe.png") ADD_FAILURE() << "made " << e.path();
}

// The JPEG is the PNG's picture: decoded, no 8x8 block of it is further from the PNG's than
// JPEG's loss makes it. Measured at 320x240, the default scene with panels, quality 90: the worst
// block's mean difference 20.1 levels (around text); the same picture at h = 0.6 instead of 0.35
// has blocks 93.9 off, one flipped upside down or in the wrong colours more. Bound: 40.
TEST_F(RenderOutput, TheJpegIsThePngsPicture) {
    ASSERT_EQ(render("--size 320x240 --msaa 0 --out same.png").exitCode, 0);
    ASSERT_EQ(render("--size 320x240 --msaa 0 --out same.jpg").exitCode, 0);
    int w, h, n, w2, h2, n2;
    unsigned char* a = stbi_load((dir / "same.png").c_str(), &w, &h, &n, 3);
    unsigned char* b = stbi_load((dir / "same.jpg").c_str(), &w2, &h2, &n2, 3);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(w, w2);
    ASSERT_EQ(h, h2);
    double worst = 0;
    for (int by = 0; by + 8 <= h; by += 8)
        for (int bx = 0; bx + 8 <= w; bx += 8) {
            double sum = 0;
            for (int y = by; y < by + 8; ++y)
                for (int i = (y * w + bx) * 3; i < (y * w + bx + 8) * 3; ++i)
                    sum += std::abs(int(a[i]) - int(b[i]));
            worst = std::max(worst, sum / 192.0);
        }
    stbi_image_free(a);
    stbi_image_free(b);
    EXPECT_LT(worst, 40.0) << "the worst 8x8 block's mean difference, levels";
    EXPECT_LT(fs::file_size(dir / "same.jpg"), fs::file_size(dir / "same.png"));
}

TEST_F(RenderOutput, VideosByTheirExtension) {
    if (!onPath("ffmpeg") || !onPath("ffprobe")) GTEST_SKIP() << "no ffmpeg";
    ASSERT_EQ(render("--no-ui --size 32x32 --frames 2 --out clip.GIF").exitCode, 0);
    EXPECT_EQ(magic(dir / "clip.GIF"), "gif");
    const ProcessResult encoders =
        runShell("ffmpeg -hide_banner -encoders 2>/dev/null | grep -E ' libvpx(-vp9)? '");
    const ProcessResult webm = render("--no-ui --size 32x32 --frames 3 --out clip.webm");
    if (encoders.exitCode == 0) {
        ASSERT_EQ(webm.exitCode, 0) << webm.err;
        EXPECT_EQ(magic(dir / "clip.webm"), "webm");
    } else {
        EXPECT_EQ(webm.exitCode, 69) << webm.err;
    }
    // An ffmpeg without libvpx: .webm is refused before any frame is drawn, and says why.
    fs::create_directories(dir / "bin");
    std::ofstream(dir / "bin" / "ffmpeg") << "#!/bin/sh\necho ' V....D libx264   H.264'\n";
    std::ofstream(dir / "bin" / "ffprobe") << "#!/bin/sh\nexit 0\n";
    fs::permissions(dir / "bin" / "ffmpeg", fs::perms::owner_all);
    fs::permissions(dir / "bin" / "ffprobe", fs::perms::owner_all);
    const ProcessResult none =
        render("--no-ui --size 32x32 --frames 3 --out none.webm", "PATH=\"$PWD/bin:$PATH\" ");
    EXPECT_EQ(none.exitCode, 69) << none.err;
    EXPECT_NE(none.err.find("needs an ffmpeg with a VP9 or VP8 encoder (libvpx)"),
              std::string::npos)
        << none.err;
    EXPECT_FALSE(fs::exists(dir / "none.webm"));
}

// {04} and %04d name the same frames; "%%" is a '%'; the pattern's folders are made; JPEG frames.
TEST_F(RenderOutput, FramePatternsInBothConventionsAndTheirFolders) {
    const std::string base = "--no-ui --size 32x24 --frames 3 --encode-threads 1 ";
    ASSERT_EQ(render(base + "--out 'braces/f_{04}.png'").exitCode, 0);
    const ProcessResult p = render(base + "--out 'printf/deeper/f_%04d.png'");
    ASSERT_EQ(p.exitCode, 0) << p.err;
    for (int i = 0; i < 3; ++i) {
        const std::string name = "f_000" + std::to_string(i) + ".png";
        ASSERT_TRUE(fs::exists(dir / "braces" / name)) << name;
        EXPECT_EQ(slurp(dir / "braces" / name), slurp(dir / "printf/deeper" / name)) << name;
    }
    EXPECT_FALSE(fs::exists(dir / "braces/f_0003.png"));
    ASSERT_EQ(render(base + "--out 'pc/100%%_%d.jpg'").exitCode, 0);
    EXPECT_EQ(magic(dir / "pc/100%_2.jpg"), "jpeg");
    ASSERT_EQ(render(base + "--out 'pc/{3}%%.png'").exitCode, 0); // braces: a '%' is a '%'
    EXPECT_TRUE(fs::exists(dir / "pc/002%%.png"));
    for (const char* bad : {"two_{04}_%04d.png", "wide_%010d.png", "wide_{10}.png"}) {
        const ProcessResult r = render(base + "--out '" + bad + "'");
        EXPECT_EQ(r.exitCode, 64) << bad << ": " << r.err;
    }
    const ProcessResult blocked =
        render(base + "--out 'probe.png/f_{04}.png'"); // a file where the folder goes
    EXPECT_EQ(blocked.exitCode, 73) << blocked.err;
    EXPECT_NE(blocked.err.find("cannot create the folder 'probe.png'"), std::string::npos)
        << blocked.err;
}

// Progress: nothing when stderr is not a terminal, a line a second (and the summary) with
// --progress, one line rewritten in place on a terminal (script(1) gives it one), none there with
// --quiet.
TEST_F(RenderOutput, ProgressOnATerminalOrWhenAskedFor) {
    const std::string base = "--no-ui --size 32x24 --frames 4 --out 'p/f_{02}.png'";
    const ProcessResult piped = render(base);
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.err, "");
    const ProcessResult asked = render(base + " --progress");
    ASSERT_EQ(asked.exitCode, 0) << asked.err;
    EXPECT_NE(asked.err.find("slerpviz render: frame 1 of 4, "), std::string::npos) << asked.err;
    EXPECT_NE(asked.err.find("slerpviz render: 4 frames in "), std::string::npos) << asked.err;
    EXPECT_EQ(asked.err.find('\r'), std::string::npos) << "no carriage returns in a log";
    if (!onPath("script")) GTEST_SKIP() << "no script(1) to give render a terminal";
    const std::string cmd =
        "cd " + shellQuote(dir.string()) + " && " + shellQuote(SLERPVIZ_EXE) + " render " + base;
    const ProcessResult tty = runShell("script -qec " + shellQuote(cmd) + " /dev/null");
    ASSERT_EQ(tty.exitCode, 0) << tty.out << tty.err;
    EXPECT_NE(tty.out.find("\rslerpviz render: frame 1 of 4, "), std::string::npos) << tty.out;
    EXPECT_NE(tty.out.find("frames/s"), std::string::npos) << tty.out;
    EXPECT_NE(tty.out.find(" left"), std::string::npos) << tty.out;
    const ProcessResult quiet =
        runShell("script -qec " + shellQuote(cmd + " --quiet") + " /dev/null");
    ASSERT_EQ(quiet.exitCode, 0) << quiet.out;
    EXPECT_EQ(quiet.out.find("frame"), std::string::npos) << quiet.out;
}

// --p on a sequence sets its first key (the keys between stay): the image is the image of the
// scene file with that key edited.
TEST_F(RenderOutput, POnASequenceSetsTheFirstKey) {
    const std::string squad = SLERPVIZ_SOURCE_DIR "/assets/lessons/squad_sequence.json";
    nlohmann::json j = nlohmann::json::parse(std::ifstream(squad));
    const slerpviz::Quatd p = slerpviz::parseRotation("0,1,0@40").q;
    j["keys"][0].erase("axis");
    j["keys"][0].erase("angle_deg");
    j["keys"][0]["quat"] = {p.w, p.x, p.y, p.z};
    std::ofstream(dir / "edited.json") << j.dump();
    const std::string base = "--size 96x64 --msaa 0 --no-ui ";
    ASSERT_EQ(
        render(base + "--scene " + shellQuote(squad) + " --p 0,1,0@40 --out flag.png").exitCode, 0);
    ASSERT_EQ(render(base + "--scene edited.json --out file.png").exitCode, 0);
    ASSERT_EQ(render(base + "--scene " + shellQuote(squad) + " --out plain.png").exitCode, 0);
    EXPECT_EQ(slurp(dir / "flag.png"), slurp(dir / "file.png"));
    EXPECT_NE(slurp(dir / "flag.png"), slurp(dir / "plain.png")) << "--p changed nothing";
}

} // namespace
