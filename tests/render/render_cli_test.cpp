// `slerpviz render` as a script sees it: every exit code, one-line messages, no partial files,
// --frames sequences. Runs the built executable (SLERPVIZ_EXE).
#include "run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <set>
#include <string>

#ifndef SLERPVIZ_EXE
#error "SLERPVIZ_EXE must be the path of the slerpviz executable"
#endif
#ifndef SLERPVIZ_HAVE_OSMESA
#error "SLERPVIZ_HAVE_OSMESA (0 or 1) comes from CMake (SLERPVIZ_WITH_OSMESA)"
#endif

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string err;
};

// env: "NAME=value " prefixes for the shell.
CliRun render(const std::string& args, const std::string& env = "") {
    const slerpviz::test::ProcessResult p =
        slerpviz::test::runShell(env + slerpviz::test::shellQuote(SLERPVIZ_EXE) + " render " + args + " >/dev/null");
    return {p.exitCode, p.err};
}

bool haveGl() { return render("--no-ui --size 16x16 --out /dev/null/probe.png").code == 73; }

void requireGl() {
    if (haveGl()) return;
    if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "no headless GL context on CI";
    GTEST_SKIP() << "no headless GL context";
}

class RenderCli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override {
        dir = fs::temp_directory_path() / ("slerpviz-render-cli-" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string out(const std::string& name) const {
        std::string quoted = "'"; // built up: GCC 12 warns (-Wrestrict, falsely) on "'" + string
        quoted += (dir / name).string();
        return quoted += "'";
    }
    void expectOneLine(const CliRun& r) {
        EXPECT_EQ(r.err.rfind("slerpviz render: ", 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
};

TEST_F(RenderCli, Ok0WritesAPng) {
    requireGl();
    const CliRun r = render("--no-ui --size 64x48 --out " + out("a.png"));
    EXPECT_EQ(r.code, 0) << r.err;
    std::ifstream in(dir / "a.png", std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG");
}

TEST_F(RenderCli, HelpIs0) { EXPECT_EQ(render("--help").code, 0); }

// OSMesa is built in where libOSMesa was found at build time (CMake's SLERPVIZ_WITH_OSMESA;
// Mesa 25.1 dropped it). Built in, --backend osmesa renders; left out, it is 69 with a message
// that says so, and no file is written. --help lists the backends this build has.
TEST_F(RenderCli, OsMesaIsBuiltInOrSaysItIsNot) {
    const slerpviz::test::ProcessResult help =
        slerpviz::test::runShell(slerpviz::test::shellQuote(SLERPVIZ_EXE) + " render --help");
    ASSERT_EQ(help.exitCode, 0);
#if SLERPVIZ_HAVE_OSMESA
    EXPECT_NE(help.out.find("auto (EGL, then OSMesa), egl, osmesa"), std::string::npos) << help.out;
    requireGl();
    const CliRun r = render("--backend osmesa --no-ui --size 64x48 --out " + out("o.png"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "o.png"));
#else
    EXPECT_NE(help.out.find("auto (EGL), egl (osmesa: not built in)"), std::string::npos) << help.out;
    const CliRun r = render("--backend osmesa --out " + out("o.png"));
    EXPECT_EQ(r.code, 69) << r.err;
    expectOneLine(r);
    EXPECT_NE(r.err.find("--backend osmesa: not built in: this slerpviz was built without OSMesa"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.png"));
#endif
}

TEST_F(RenderCli, Usage64) {
    for (const char* args : {"--bogus --out x.png", "", "--size 10x10 --out x.png", "--size 9000x100 --out x.png",
                             "--size big --out x.png", "--method sideways --out x.png", "--backend vulkan --out x.png",
                             "--frames 3 --out nonumber.png", "--h abc --out x.png"}) {
        const CliRun r = render(std::string(args));
        EXPECT_EQ(r.code, 64) << args << ": " << r.err;
        expectOneLine(r);
    }
}

TEST_F(RenderCli, BadData65) {
    for (const char* args : {"--p 1,2 --out x.png", "--q 0,0,0,0 --out x.png", "--q 0,0,0@90 --out x.png"}) {
        const CliRun r = render(std::string(args));
        EXPECT_EQ(r.code, 65) << args << ": " << r.err;
        expectOneLine(r);
        EXPECT_NE(r.err.find(std::string(args).substr(0, 3)), std::string::npos) << "names the flag: " << r.err;
    }
    std::ofstream(dir / "bad.json") << "{ not json";
    EXPECT_EQ(render("--scene " + out("bad.json") + " --out " + out("x.png")).code, 65);
    std::ofstream(dir / "bad.obj") << "nothing here\n";
    EXPECT_EQ(render("--model " + out("bad.obj") + " --out " + out("x.png")).code, 65);
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST_F(RenderCli, MissingInput66) {
    EXPECT_EQ(render("--scene " + out("none.json") + " --out " + out("x.png")).code, 66);
    const CliRun r = render("--model " + out("none.obj") + " --out " + out("x.png"));
    EXPECT_EQ(r.code, 66);
    expectOneLine(r);
}

TEST_F(RenderCli, NoContext69NamesEachBackend) {
    const CliRun r = render("--out " + out("x.png"), "SLERPVIZ_EGL_LIBRARY=/nonexistent/libEGL.so SLERPVIZ_OSMESA_LIBRARY=/nonexistent/libOSMesa.so ");
    EXPECT_EQ(r.code, 69) << r.err;
    expectOneLine(r);
    EXPECT_NE(r.err.find("egl:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("osmesa:"), std::string::npos) << r.err;
    const CliRun e = render("--backend egl --out " + out("x.png"), "SLERPVIZ_EGL_LIBRARY=/nonexistent/libEGL.so ");
    EXPECT_EQ(e.code, 69);
    EXPECT_EQ(e.err.find("osmesa"), std::string::npos) << "--backend egl tries EGL only: " << e.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST_F(RenderCli, CannotWrite73LeavesNoFile) {
    requireGl();
    // Root may write anywhere chmod allows, so unwritable means: under a regular file, or a directory.
    fs::create_directories(dir / "adir.png");
    for (const std::string& target : {std::string("/dev/null/x.png"), (dir / "adir.png").string()}) {
        const CliRun r = render("--no-ui --size 32x32 --out '" + target + "'");
        EXPECT_EQ(r.code, 73) << target << ": " << r.err;
        expectOneLine(r);
    }
    EXPECT_EQ(render("--no-ui --size 32x32 --frames 2 --out '/dev/null/f_{04}.png'").code, 73);
    fs::remove(dir / "adir.png");
    for (const auto& e : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << e.path();
}

TEST_F(RenderCli, FramesWritesNumberedDistinctImages) {
    requireGl();
    const CliRun r = render("--no-ui --size 48x32 --frames 4 --out " + out("frame_{04}.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    std::set<std::string> contents;
    for (int i = 0; i < 4; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        std::ifstream in(dir / name, std::ios::binary);
        ASSERT_TRUE(in) << name;
        contents.insert(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    }
    EXPECT_EQ(contents.size(), 4u) << "each frame shows a different h";
    EXPECT_FALSE(fs::exists(dir / "frame_0004.png"));
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Multisampling: 4 samples by default, none for a sequence on a CPU rasteriser (llvmpipe) unless
// --msaa says otherwise; and with the same samples a sequence's frame is the single image's,
// byte for byte (the two paths share readback and encoder).
TEST_F(RenderCli, SequencesOnACpuRasteriserGoWithoutMultisampling) {
    requireGl();
    const std::string base = "--no-ui --size 64x48 --h 0.3 ";
    const CliRun one = render(base + "--out " + out("one.png"), "SLERPVIZ_VERBOSE=1 ");
    ASSERT_EQ(one.code, 0) << one.err;
    const bool cpu = one.err.find("llvmpipe") != std::string::npos || one.err.find("softpipe") != std::string::npos;
    EXPECT_NE(one.err.find("64x48, 4 samples"), std::string::npos) << one.err;
    const CliRun seq = render(base + "--frames 1 --out " + out("seq_{04}.png"), "SLERPVIZ_VERBOSE=1 ");
    ASSERT_EQ(seq.code, 0) << seq.err;
    EXPECT_NE(seq.err.find(cpu ? "64x48, 0 samples" : "64x48, 4 samples"), std::string::npos) << seq.err;
    const CliRun seq4 = render(base + "--frames 1 --msaa 4 --out " + out("seq4_{04}.png"), "SLERPVIZ_VERBOSE=1 ");
    ASSERT_EQ(seq4.code, 0) << seq4.err;
    EXPECT_NE(seq4.err.find("64x48, 4 samples"), std::string::npos) << seq4.err;
    EXPECT_EQ(slurp(dir / "seq4_0000.png"), slurp(dir / "one.png"));
    if (cpu) {
        EXPECT_NE(slurp(dir / "seq_0000.png"), slurp(dir / "one.png"));
    }
}

// A sequence draws each frame over the one before, only where they differ, and one encoder
// thread redoes only that part of the PNG: its PNGs are the single images of the same h, byte
// for byte (no multisampling on either side); so are those of two encoder threads (whole PNGs),
// and those with the panels (redrawn where they or the scene changed), on EGL and on OSMesa.
TEST_F(RenderCli, SequenceFramesAreTheSingleImagesOfTheirH) {
    requireGl();
    struct Case {
        std::string name, flags, env;
    };
    // Under ASan, LeakSanitizer's own tracer died (SIGSEGV in the tracer, "Tracer caught signal
    // 11", exit 134) at the end of the OSMesa sequence with panels when this test process spawned
    // it. Since explained: GCC 12's __tls_get_addr interceptor misreads a dynamic TLS block now
    // and then, which the asan preset's intercept_tls_get_addr=0 prevents (README, Testing). Leak
    // detection stays off for that one child (every comparison below still runs): the asan tree
    // is built without OSMesa, so it would not be run there to show the flag's effect.
    std::vector<Case> cases = {{"a", "--no-ui --encode-threads 1", ""},
                               {"b", "--no-ui --encode-threads 2", ""},
                               {"c", "--backend egl --encode-threads 1", ""}};
#if SLERPVIZ_HAVE_OSMESA
    const std::string noLeakCheck = "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" ";
    cases.push_back({"d", "--backend osmesa --encode-threads 1", noLeakCheck});
#endif
    for (const Case& c : cases) {
        const std::string base = "--size 640x400 --msaa 0 " + c.flags + " "; // smaller: most of it changes
        const CliRun seq = render(base + "--frames 5 --out " + out(c.name + "_{02}.png"), "SLERPVIZ_TIMING=1 " + c.env);
        ASSERT_EQ(seq.code, 0) << c.flags << ": " << seq.err;
        // The partial path was taken: frames 1-4 redrawn in part (frame 0 is drawn whole), each
        // less than the whole (the 640x400 frame's traces stay; the object, markers, graph
        // cursor and readouts move). Without this the equality below could hold for whole draws.
        const size_t at = seq.err.find(" frames redrawn in part, ");
        ASSERT_NE(at, std::string::npos) << seq.err;
        int partialFrames = -1, frames = -1;
        double share = 100;
        ASSERT_EQ(std::sscanf(seq.err.c_str() + seq.err.rfind("render: ", at) + 8, "%d of %d frames redrawn in part, %lf",
                              &partialFrames, &frames, &share), 3) << seq.err;
        EXPECT_EQ(frames, 5) << c.flags;
        EXPECT_EQ(partialFrames, 4) << c.flags;
        EXPECT_LT(share, 90.0) << c.flags << ": " << seq.err;
        for (int i = 0; i < 5; ++i) {
            const std::string h = std::to_string(double(i) / 4.0); // 0, 0.25, 0.5, 0.75, 1: exact
            const std::string one = c.name + "_one_" + std::to_string(i) + ".png";
            const CliRun single = render(base + "--h " + h + " --out " + out(one));
            ASSERT_EQ(single.code, 0) << single.err;
            char frame[32];
            std::snprintf(frame, sizeof frame, "%s_%02d.png", c.name.c_str(), i);
            EXPECT_TRUE(slurp(dir / frame) == slurp(dir / one)) << c.flags << ": frame " << i << " (h " << h << ")";
        }
    }
}

// Extrapolating, the frames run over the whole h range as playback does, [-0.5, 1.5]: the first
// and last are the single images at h = -0.5 and 1.5 (both extrapolating, as the sequence is).
TEST_F(RenderCli, ExtrapolatingFramesSpanTheWholeHRange) {
    requireGl();
    const std::string base = "--size 320x200 --msaa 0 --no-ui ";
    const CliRun seq = render(base + "--h 1.25 --frames 3 --out " + out("x_{}.png"));
    ASSERT_EQ(seq.code, 0) << seq.err;
    for (const auto& [frame, h] : {std::pair{0, "-0.5"}, std::pair{2, "1.5"}}) {
        const std::string one = "x_one_" + std::to_string(frame) + ".png";
        const CliRun single = render(base + "--h " + h + " --out " + out(one));
        ASSERT_EQ(single.code, 0) << single.err;
        EXPECT_TRUE(slurp(dir / ("x_" + std::to_string(frame) + ".png")) == slurp(dir / one))
            << "frame " << frame << " is not the image at h = " << h;
    }
}

// .mp4: every frame reaches ffmpeg (its frame count), and nothing is left beside the output.
TEST_F(RenderCli, Mp4HasEveryFrameAndLeavesNothingBehind) {
    requireGl();
    if (std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") != 0) {
        if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "no ffmpeg on CI";
        GTEST_SKIP() << "no ffmpeg/ffprobe";
    }
    const CliRun r = render("--no-ui --size 50x30 --frames 7 --out " + out("a.mp4"));
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=nb_read_frames,width,height -of csv=p=0 " + out("a.mp4") + " > " + out("probe.txt");
    ASSERT_EQ(std::system(probe.c_str()), 0);
    EXPECT_EQ(slurp(dir / "probe.txt"), "50,30,7\n"); // odd sizes are padded to even only when needed
    fs::remove(dir / "probe.txt");
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename(), "a.mp4") << "left behind: " << e.path();
}

// Issue 28: small pictures with their panels on (the default). ImGui's scrollbar assertion aborted
// every width up to 68 at heights up to 100 (134), and a video so aborted left its temporary.
// The layout leaves out panels too small to draw (kMinPanelFontPx); the sweep over every size is
// PanelsLayout.EverySmallSizeDrawsOrLeavesOutItsPanels (ui) and SmallSizes.* (gl), in-process.
TEST_F(RenderCli, SmallPicturesWithPanelsRender) {
    requireGl();
    for (const char* size : {"16x16", "64x64", "68x100", "80x16", "16x110", "52x150", "130x90"}) {
        const CliRun r = render(std::string("--size ") + size + " --out " + out("small.png"));
        ASSERT_EQ(r.code, 0) << size << ": " << r.err;
        int w = 0, h = 0, n = 0; // decoded whole: a valid PNG of that size
        unsigned char* px = stbi_load((dir / "small.png").c_str(), &w, &h, &n, 3);
        ASSERT_NE(px, nullptr) << size << ": " << stbi_failure_reason();
        stbi_image_free(px);
        EXPECT_EQ(std::to_string(w) + "x" + std::to_string(h), size);
    }
    const CliRun views =
        render("--size 40x90 --views scene,s3,components --strip 3 --out " + out("v.jpg"));
    EXPECT_EQ(views.code, 0) << views.err;
    if (std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") ==
        0) {
        const CliRun video = render("--size 64x64 --frames 3 --out " + out("v.mp4"));
        EXPECT_EQ(video.code, 0) << video.err;
    }
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
            << "left behind: " << e.path();
}

// ffmpeg failing (here a stand-in that exits at once) is exit 73, the user's file stays as it
// was, and the temporary file is gone.
TEST_F(RenderCli, FailingFfmpegIs73AndKeepsTheOldFile) {
    requireGl();
    const fs::path bin = dir / "bin";
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nexit 3\n";
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    std::ofstream(dir / "keep.gif") << "the user's file";
    const CliRun r = render("--no-ui --size 48x32 --frames 40 --out " + out("keep.gif"), "PATH='" + bin.string() + "':\"$PATH\" ");
    EXPECT_EQ(r.code, 73) << r.err;
    EXPECT_NE(r.err.find("ffmpeg failed to encode"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "keep.gif"), "the user's file");
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_TRUE(e.path().filename() == "keep.gif" || e.path().filename() == "bin") << "left behind: " << e.path();
}

TEST_F(RenderCli, GifThroughFfmpegOr69) {
    requireGl();
    const CliRun r = render("--no-ui --size 48x32 --frames 3 --out " + out("a.gif"));
    if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_TRUE(fs::exists(dir / "a.gif"));
    } else {
        EXPECT_EQ(r.code, 69) << r.err;
    }
    const CliRun noFfmpeg = render("--no-ui --size 48x32 --frames 2 --out " + out("b.gif"), "PATH=/nonexistent ");
    EXPECT_EQ(noFfmpeg.code, 69) << noFfmpeg.err;
    EXPECT_FALSE(fs::exists(dir / "b.gif"));
}

// render --deck: one PNG a step and reveal stage, numbered from 1 as the deck's counter is; each
// shows something new (a reveal changes the picture), and the last is the last step's last stage.
TEST_F(RenderCli, DeckWritesOneImageAStepAndStage) {
    requireGl();
    const std::string deck = SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json";
    std::ifstream in(deck);
    const nlohmann::json j = nlohmann::json::parse(in);
    size_t images = 0;
    for (const auto& step : j.at("steps")) images += 1 + (step.contains("reveal") ? step.at("reveal").size() : 0);
    ASSERT_GT(images, j.at("steps").size()); // the lecture has reveal stages
    const CliRun r = render("--deck '" + deck + "' --size 320x180 --out " + out("step_{02}.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    std::string previous;
    for (size_t i = 1; i <= images; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "step_%02zu.png", i);
        const std::string png = slurp(dir / name);
        ASSERT_FALSE(png.empty()) << name;
        EXPECT_NE(png, previous) << name << " shows what the image before it showed";
        previous = png;
    }
    EXPECT_FALSE(fs::exists(dir / "step_00.png"));
    char after[32];
    std::snprintf(after, sizeof after, "step_%02zu.png", images + 1);
    EXPECT_FALSE(fs::exists(dir / after));
}

// Each step shows its own model (only the first step's was shown, on every slide): a deck whose
// step 2 names a tetrahedron and a deck whose step 2 names none draw the same step 1 and step 3
// (the default airplane, back after the tetrahedron) and a different step 2; each step 2 is the
// picture of its own scene rendered alone with that model.
TEST_F(RenderCli, EachDeckStepShowsItsOwnModel) {
    requireGl();
    std::ofstream(dir / "tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    auto deckWith = [&](const std::string& name, const std::string& model) {
        nlohmann::json scene = {{"format", "slerpviz-scene"},
                                {"version", 1},
                                {"keys",
                                 {{{"time", 0}, {"quat", {1, 0, 0, 0}}},
                                  {{"time", 1}, {"axis", {0, 0, 1}}, {"angle_deg", 90}}}}};
        nlohmann::json two = scene;
        two["model"] = model;
        const nlohmann::json deck = {{"format", "slerpviz-deck"},
                                     {"version", 1},
                                     {"steps",
                                      {{{"title", "one"}, {"scene", scene}},
                                       {{"title", "two"}, {"scene", two}},
                                       {{"title", "three"}, {"scene", scene}}}}};
        std::ofstream(dir / name) << deck.dump();
        return out(name);
    };
    const std::string tet = (dir / "tet.obj").string();
    const CliRun a = render("--deck " + deckWith("a.json", tet) +
                            " --no-ui --msaa 0 --size 160x120 --out " + out("a_{}.png"));
    ASSERT_EQ(a.code, 0) << a.err;
    const CliRun b = render("--deck " + deckWith("b.json", "") +
                            " --no-ui --msaa 0 --size 160x120 --out " + out("b_{}.png"));
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(slurp(dir / "a_1.png"), slurp(dir / "b_1.png"));
    EXPECT_NE(slurp(dir / "a_2.png"), slurp(dir / "b_2.png")) << "step 2 did not show its model";
    EXPECT_EQ(slurp(dir / "a_3.png"), slurp(dir / "b_3.png")) << "step 3 kept step 2's model";
}

TEST_F(RenderCli, BadDecksAreTheSceneFilesCodes) {
    {
        std::ofstream bad(dir / "bad.json");
        bad << R"({"format": "slerpviz-deck", "version": 1, "steps": [{"title": "One", "scene": ")"
            << SLERPVIZ_SOURCE_DIR << R"(/assets/lessons/default.json", "show": ["grahp"]}]})";
    }
    CliRun r = render("--deck " + out("bad.json") + " --out " + out("s_{02}.png"));
    EXPECT_EQ(r.code, 65) << r.err;
    EXPECT_NE(r.err.find("step 1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("grahp"), std::string::npos) << r.err;
    expectOneLine(r);
    r = render("--deck " + out("missing.json") + " --out " + out("s_{02}.png"));
    EXPECT_EQ(r.code, 66) << r.err;
    r = render("--deck " + out("bad.json") + " --out " + out("s.png"));
    EXPECT_EQ(r.code, 64) << r.err;
    EXPECT_NE(r.err.find("numbered"), std::string::npos) << r.err;
    r = render("--deck " + out("bad.json") + " --frames 3 --out " + out("s_{02}.png"));
    EXPECT_EQ(r.code, 64) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s_01.png"));
}

} // namespace
