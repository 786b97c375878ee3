// The table of bad inputs: every one must give its exit code, a one-line message that names the
// problem, no crash, and no file left half-written (a file the user had stays as it was).
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#ifndef SLERPVIZ_HAVE_OSMESA
#error "SLERPVIZ_HAVE_OSMESA (0 or 1) comes from CMake (SLERPVIZ_WITH_OSMESA)"
#endif

namespace fs = std::filesystem;
using slerpviz::test::runProcess;

namespace {

struct BadInput {
    const char* name;
    std::vector<std::string> args; // after the executable; "@DIR" is replaced by a scratch dir
    int exitCode;
    const char* message;           // substring the stderr line must contain
    std::vector<std::string> env{};
    size_t maxErrBytes = 400;      // messages quote at most ~80 characters of any value
};

std::string sceneWith(const std::string& keys, const std::string& extra = "") {
    return R"({"format": "slerpviz-scene", "version": 1, "keys": )" + keys + extra + "}";
}
const std::string kTwoKeys = R"([{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "quat": [0,0,0,1]}])";

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The big inputs of kCostCases, made in the case's folder only for the case that names them.
void makeCostInputs(const fs::path& dir, const std::string& caseName);

class CliBadInput : public ::testing::TestWithParam<BadInput> {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("slerpviz_bad_" + std::to_string(::getpid()) + "_" +
                                           std::to_string(counter++));
        fs::create_directories(dir / "adir");
        fs::create_directories(dir / "adir.png"); // a directory named as an image
        std::ofstream(dir / "precious.csv") << "precious\n";
        std::ofstream(dir / "precious.png") << "precious\n";
        std::ofstream(dir / "truncated.json") << "{\"format\": \"slerpviz-scene\", \"version\": 1, \"keys\": [";
        std::ofstream(dir / "zero.json")
            << R"({"format":"slerpviz-scene","version":1,"keys":[{"time":0,"quat":[0,0,0,0]},{"time":1,"quat":[1,0,0,0]}]})";
        std::ofstream(dir / "bad.obj") << "v 1 2\nf 1 2 99\n";
        std::ofstream(dir / "l.json") << sceneWith(kTwoKeys);
        std::ofstream(dir / "1.json") << sceneWith(kTwoKeys);
        std::ofstream(dir / "1.png") << sceneWith(kTwoKeys); // a scene file named as a frame
        ::mkfifo((dir / "fifo.json").c_str(), 0600);
        // 64 MiB + 1 byte, sparse: refused by its size before it is read.
        std::ofstream(dir / "huge.json").close();
        fs::resize_file(dir / "huge.json", (64u << 20) + 1);
        std::ofstream(dir / "dup.json") << sceneWith(kTwoKeys, R"(, "h": 0.2, "h": 0.4)");
        std::ofstream(dir / "deep.json") << R"({"format": "slerpviz-scene", "version": )" << std::string(100000, '[')
                                         << std::string(100000, ']') << "}";
        std::ofstream(dir / "longformat.json") << R"({"format": ")" << std::string(5 << 20, 'x') << R"(", "version": 1})";
        std::ofstream(dir / "times_huge.json") << sceneWith(R"([{"time": -1e308, "quat": [1,0,0,0]}, {"time": 0, "quat": [1,0,0,0]}, {"time": 1e308, "quat": [0,0,0,1]}])");
        std::ofstream(dir / "times_tiny.json") << sceneWith(R"([{"time": 0, "quat": [1,0,0,0]}, {"time": 5e-324, "quat": [1,0,0,0]}, {"time": 1e-323, "quat": [0,0,0,1]}])");
        std::ofstream(dir / "times_far.json") << sceneWith(R"([{"time": 1e15, "quat": [1,0,0,0]}, {"time": 1000000000000000.2, "quat": [1,0,0,0]}, {"time": 1000000000000000.4, "quat": [0,0,0,1]}])");
        std::ofstream(dir / "duration.json") << sceneWith(kTwoKeys, R"(, "duration_s": 5e-324)");
        std::ofstream(dir / "fifo_mtl.obj") << "mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        ::mkfifo((dir / "fifo.mtl").c_str(), 0600);
        std::ofstream(dir / "nofonts.conf") << "<?xml version=\"1.0\"?>\n<fontconfig></fontconfig>\n";
        std::ofstream(dir / "zero_mtl.obj") << "mtllib ../../../../../../../../dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        // Motions: a row one number short, a precious earlier export.
        std::ofstream(dir / "short.bvh") << "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n}\n"
                                            "MOTION\nFrames: 2\nFrame Time: 0.1\n0\n\t\n";
        std::ofstream(dir / "ok.bvh") << "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n}\n"
                                         "MOTION\nFrames: 2\nFrame Time: 0.1\n0\n90\n";
        std::ofstream(dir / "precious.bvh") << "precious\n";
        std::ofstream(dir / "three.json") << sceneWith(R"([{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "quat": [0,0,0,1]}, {"time": 2, "quat": [0,1,0,0]}])");
        std::ofstream(dir / "deck_l.json") << R"({"format": "slerpviz-deck", "version": 1, "steps": [{"title": "one", "scene": "1.png"}]})";
        makeCostInputs(dir, GetParam().name);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
    static inline int counter = 0;
};

TEST_P(CliBadInput, ExitCodeMessageAndNoHalfWrittenFile) {
    const BadInput& c = GetParam();
    std::vector<std::string> argv{SLERPVIZ_EXE};
    for (std::string a : c.args) {
        if (const size_t at = a.find("@DIR"); at != std::string::npos) a.replace(at, 4, dir.string());
        argv.push_back(a);
    }
    std::vector<std::string> env = c.env;
    for (std::string& e : env)
        if (const size_t at = e.find("@DIR"); at != std::string::npos) e.replace(at, 4, dir.string());
    const auto r = runProcess(argv, env);
    EXPECT_EQ(r.signal, 0) << "crashed with signal " << r.signal << "\n" << r.err;
    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos)
        << "stderr should name the problem (\"" << c.message << "\"), got: " << r.err;
    // One line: the message, and no stack trace or sanitizer report.
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err.substr(0, 2000);
    // Nothing that a terminal obeys: a name from a hostile file cannot retitle or clear it.
    EXPECT_EQ(std::count_if(r.err.begin(), r.err.end(),
                            [](char ch) { return (ch >= 0 && ch < 0x20 && ch != '\n') || ch == 0x7f; }),
              0)
        << "a control character reached the terminal: " << r.err.substr(0, 300);
    EXPECT_LE(r.err.size(), c.maxErrBytes) << "a value was echoed whole: " << r.err.substr(0, 300);
    EXPECT_EQ(readFile(dir / "l.json"), sceneWith(kTwoKeys)) << "an input was overwritten";
    EXPECT_EQ(readFile(dir / "1.png"), sceneWith(kTwoKeys)) << "an input was overwritten";
    EXPECT_EQ(readFile(dir / "precious.csv"), "precious\n");
    EXPECT_EQ(readFile(dir / "precious.png"), "precious\n");
    EXPECT_EQ(readFile(dir / "precious.bvh"), "precious\n");
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
            << "temporary file left behind: " << e.path();
    EXPECT_TRUE(fs::is_directory(dir / "adir"));
}

// The backend of the output cases: OSMesa where it is built in (CMake's SLERPVIZ_WITH_OSMESA).
#if SLERPVIZ_HAVE_OSMESA
constexpr const char* kBackend = "osmesa";
#else
constexpr const char* kBackend = "egl";
#endif

const std::vector<std::string> kNoEgl{"SLERPVIZ_EGL_LIBRARY=/nonexistent/libEGL.so.1"};
const std::vector<std::string> kNoGl{"SLERPVIZ_EGL_LIBRARY=/nonexistent/libEGL.so.1",
                                     "SLERPVIZ_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8"};

const BadInput kSampleCases[] = {
    {"unknown_command", {"frobnicate"}, 64, "unknown command"},
    {"unknown_flag", {"sample", "--bogus", "--out", "-"}, 64, "--bogus"},
    {"missing_value", {"sample", "--out", "-", "--steps"}, 64, "--steps"},
    {"missing_out", {"sample"}, 64, "--out"},
    {"steps_zero", {"sample", "--steps", "0", "--out", "-"}, 64, "--steps"},
    {"steps_not_number", {"sample", "--steps", "ten", "--out", "-"}, 64, "--steps"},
    {"unknown_method", {"sample", "--method", "warp", "--out", "-"}, 64, "unknown method 'warp'"},
    {"zero_quaternion",
     {"sample", "--p", "0,0,0,0", "--out", "@DIR/precious.csv"},
     65,
     "zero-length quaternion"},
    {"nan_quaternion",
     {"sample", "--p", "nan,0,0,0", "--out", "@DIR/precious.csv"},
     65,
     "not a finite number"},
    {"inf_quaternion", {"sample", "--q", "1,inf,0,0", "--out", "-"}, 65, "not a finite number"},
    {"three_numbers", {"sample", "--q", "1,2,3", "--out", "-"}, 65, "needs 4 numbers"},
    {"zero_axis", {"sample", "--q", "0,0,0@90", "--out", "-"}, 65, "zero-length rotation axis"},
    {"missing_angle", {"sample", "--q", "0,0,1@", "--out", "-"}, 65, "angle"},
    {"garbage_rotation", {"sample", "--q", "quarter turn", "--out", "-"}, 65, "not a number"},
    {"overflow_number", {"sample", "--q", "1e999,0,0,0", "--out", "-"}, 65, "out of range"},
    {"missing_scene", {"sample", "--scene", "@DIR/nope.json", "--out", "-"}, 66, "cannot open"},
    {"directory_scene", {"sample", "--scene", "@DIR/adir", "--out", "-"}, 66, "is a directory"},
    {"truncated_scene",
     {"sample", "--scene", "@DIR/truncated.json", "--out", "@DIR/precious.csv"},
     65,
     "invalid JSON"},
    {"zero_quat_scene",
     {"sample", "--scene", "@DIR/zero.json", "--out", "-"},
     65,
     "keys[0].quat: zero-length quaternion"},
    {"out_under_file", {"sample", "--out", "/dev/null/x.csv"}, 73, "/dev/null/x.csv"},
    {"out_is_directory", {"sample", "--out", "@DIR/adir"}, 73, "adir"},
    {"out_missing_dir", {"sample", "--out", "@DIR/no/such/dir/x.csv"}, 73, "x.csv"},
    // The window checks its flags before it looks for a display.
    {"window_h_nan", {"--h", "nan"}, 64, "--h must be a finite number"},
    {"window_unknown_method", {"--method", "warp"}, 64, "unknown method 'warp'"},
    {"window_zero_quaternion", {"--q", "0,0,0,0"}, 65, "zero-length quaternion"},
    // One --size parser: the same format and message, each command's own range.
    {"window_size_small",
     {"--size", "100x100"},
     64,
     "--size '100x100': must be 200x150 to 8192x8192"},
    {"render_size_small_same_parser",
     {"render", "--size", "10x10", "--out", "@DIR/a.png"},
     64,
     "--size '10x10': must be 16x16 to 8192x8192"},
    // Reading: only regular files of at most 64 MiB; never a hang on a FIFO or a read of /dev/zero.
    {"scene_fifo",
     {"sample", "--scene", "@DIR/fifo.json", "--out", "@DIR/precious.csv"},
     66,
     "is a FIFO, not a regular file"},
    {"scene_dev_zero",
     {"sample", "--scene", "/dev/zero", "--out", "@DIR/precious.csv"},
     66,
     "is a character device"},
    {"scene_dev_urandom",
     {"sample", "--scene", "/dev/urandom", "--out", "-"},
     66,
     "is a character device"},
    {"scene_too_large", {"sample", "--scene", "@DIR/huge.json", "--out", "-"}, 65, "too large"},
    // Motion files: the same bounded reader; a bad one never replaces an earlier export.
    {"motion_fifo", {"report", "--motion", "@DIR/fifo.json", "--every", "2"}, 66, "is a FIFO, not a regular file"},
    {"motion_dev_zero", {"sample", "--motion", "/dev/zero", "--joint", "a", "--every", "2", "--out", "-"}, 66,
     "is a character device"},
    {"motion_too_large", {"report", "--motion", "@DIR/huge.json", "--every", "2"}, 65, "too large"},
    {"motion_directory", {"report", "--motion", "@DIR/adir", "--tolerance", "1"}, 66, "is a directory"},
    {"motion_short_row", {"export", "--motion", "@DIR/short.bvh", "--every", "2", "--out", "@DIR/precious.bvh"}, 65,
     "short.bvh:8: Frames: 2 but 1 row follows"},
    {"motion_not_motion", {"report", "--motion", "@DIR/l.json", "--every", "2"}, 65, "tinygltf cannot read it"},
    {"export_onto_input", {"export", "--motion", "@DIR/ok.bvh", "--every", "2", "--out", "@DIR/ok.bvh"}, 64, "ok.bvh"},
    {"export_no_dir", {"export", "--motion", "@DIR/ok.bvh", "--every", "2", "--out", "@DIR/no/x.bvh"}, 73, "x.bvh"},
    {"scene_duplicate_key",
     {"sample", "--scene", "@DIR/dup.json", "--out", "-"},
     65,
     "h: duplicate key"},
    {"scene_deep_version",
     {"sample", "--scene", "@DIR/deep.json", "--out", "-"},
     65,
     "deep.json: version[0][0]"},
    {"scene_5mb_format",
     {"sample", "--scene", "@DIR/longformat.json", "--out", "-"},
     65,
     "(5242880 bytes)"},
    {"key_times_huge",
     {"sample", "--scene", "@DIR/times_huge.json", "--out", "@DIR/precious.csv"},
     65,
     "keys[0].time: must be in [-1e6, 1e6] s"},
    {"key_times_denormal",
     {"sample", "--scene", "@DIR/times_tiny.json", "--out", "-"},
     65,
     "keys[1].time: too close"},
    {"key_times_far",
     {"sample", "--scene", "@DIR/times_far.json", "--out", "-"},
     65,
     "keys[0].time: must be in"},
    {"long_rotation_flag",
     {"sample", "--p", std::string(100 * 1024, '7'), "--out", "-"},
     65,
     "(102400 bytes)"},
    {"long_method_flag",
     {"sample", "--method", std::string(100 * 1024, 'm'), "--out", "-"},
     64,
     "(102400 bytes)"},
    // Output equal to an input (also through a symbolic link): refused, the input kept.
    {"sample_out_is_scene",
     {"sample", "--scene", "@DIR/l.json", "--out", "@DIR/l.json"},
     64,
     "is the input file"},
    {"sample_out_is_scene_via_dot",
     {"sample", "--scene", "@DIR/l.json", "--out", "@DIR/./l.json"},
     64,
     "is the input file"},
    {"window_screenshot_is_scene",
     {"--scene", "@DIR/1.png", "--frames", "1", "--screenshot", "@DIR/1.png"},
     64,
     "is the input file"},
};

const BadInput kRenderCases[] = {
    {"render_size_zero", {"render", "--size", "0x0", "--out", "@DIR/a.png"}, 64, "--size"},
    {"render_size_huge", {"render", "--size", "100000x100000", "--out", "@DIR/a.png"}, 64, "--size"},
    {"render_size_garbage", {"render", "--size", "big", "--out", "@DIR/a.png"}, 64, "--size"},
    {"render_unknown_backend", {"render", "--backend", "vulkan", "--out", "@DIR/a.png"}, 64, "vulkan"},
    {"render_unknown_theme", {"render", "--theme", "purple", "--out", "@DIR/a.png"}, 64, "--theme 'purple': expected dark, light or high-contrast"},
    {"window_unknown_theme", {"--theme", "purple"}, 64, "--theme 'purple': expected dark, light or high-contrast"},
    // The band of numbers: names from its one table (number_band.hpp), those about p and q only
    // for two keys, and never with --deck, whose steps name their own.
    {"render_numbers_unknown", {"render", "--numbers", "omega,kapa", "--out", "@DIR/a.png"}, 64,
     "--numbers 'omega,kapa': unknown readout \"kapa\" (expected h, cos_Omega, Omega"},
    {"window_numbers_empty_name", {"--numbers", "omega,"}, 64, "--numbers 'omega,': an empty name"},
    {"render_numbers_two_keys_on_a_sequence",
     {"render", "--scene", "@DIR/three.json", "--numbers", "omega,kappa", "--out", "@DIR/a.png"}, 64,
     "--numbers kappa is about two keys p and q; the scene has 3 keys"},
    // A deck's steps have their own cameras, and stills no duration: refused, not ignored.
    {"render_yaw_with_deck", {"render", "--deck", "@DIR/deck_l.json", "--yaw", "30", "--out", "@DIR/s_{02}.png"}, 64,
     "--deck and --yaw do not go together"},
    {"render_duration_with_deck", {"render", "--deck", "@DIR/deck_l.json", "--duration", "2", "--out", "@DIR/s_{02}.png"}, 64,
     "--deck and --duration do not go together"},
    // The value as given in the message: 1.5000001 is not "1.5".
    {"render_h_just_past_range", {"render", "--h", "1.5000001", "--out", "@DIR/a.png"}, 64, "(got 1.5000001)"},
    {"render_numbers_with_deck", {"render", "--deck", "@DIR/deck_l.json", "--numbers", "omega", "--out", "@DIR/s_{02}.png"}, 64,
     "--deck and --numbers do not go together"},
    {"render_missing_out", {"render"}, 64, "--out"},
    {"render_frames_zero", {"render", "--frames", "0", "--out", "@DIR/f_{04}.png"}, 64, "--frames"},
    {"render_h_nan", {"render", "--h", "nan", "--out", "@DIR/a.png"}, 64, "--h"},
    {"render_zero_quaternion", {"render", "--p", "0,0,0,0", "--out", "@DIR/precious.png"}, 65, "zero-length quaternion"},
    {"render_missing_scene", {"render", "--scene", "@DIR/nope.json", "--out", "@DIR/a.png"}, 66, "cannot open"},
    {"render_truncated_scene", {"render", "--scene", "@DIR/truncated.json", "--out", "@DIR/precious.png"}, 65, "invalid JSON"},
    {"render_missing_model", {"render", "--model", "@DIR/nope.obj", "--out", "@DIR/a.png"}, 66, "nope.obj"},
    {"render_bad_model", {"render", "--model", "@DIR/bad.obj", "--out", "@DIR/precious.png"}, 65, "bad.obj"},
    {"render_no_egl", {"render", "--backend", "egl", "--out", "@DIR/a.png"}, 69, "egl", kNoEgl},
    {"render_no_gl_at_all", {"render", "--out", "@DIR/precious.png"}, 69, "osmesa", kNoGl},
    {"render_out_under_file", {"render", "--backend", kBackend, "--size", "64x48", "--out", "/dev/null/x.png"}, 73, "/dev/null/x.png"},
    {"render_out_is_directory", {"render", "--backend", kBackend, "--size", "64x48", "--out", "@DIR/adir.png"}, 73, "adir.png"},
    {"render_out_no_format", {"render", "--out", "@DIR/adir"}, 64, "no extension (the format follows the extension: .png"},
    {"render_out_unknown_format", {"render", "--out", "@DIR/a.json"}, 64, "unknown extension '.json'"},
    {"render_out_is_scene", {"render", "--scene", "@DIR/1.png", "--out", "@DIR/1.png"}, 64, "is the input file"},
    {"render_frame_is_scene", {"render", "--scene", "@DIR/1.png", "--frames", "2", "--out", "@DIR/{}.png"}, 64, "is the input file"},
    {"render_width_overflow", {"render", "--frames", "2", "--out", "@DIR/f_{99999999999}.png"}, 64, "at most 9 digits"},
    {"render_dash_with_frames", {"render", "--frames", "2", "--out", "-"}, 64, "standard output"},
    {"render_duration_denormal", {"render", "--duration", "5e-324", "--out", "@DIR/a.png"}, 64, "--duration must be in"},
    {"render_duration_file_denormal", {"render", "--scene", "@DIR/duration.json", "--out", "@DIR/a.png"}, 65, "duration_s: must be in"},
    {"render_yaw_nan", {"render", "--yaw", "nan", "--out", "@DIR/a.png"}, 64, "--yaw must be a finite number"},
    {"render_yaw_inf", {"render", "--yaw", "inf", "--out", "@DIR/a.png"}, 64, "--yaw must be a finite number"},
    {"render_pitch_nan", {"render", "--pitch", "nan", "--out", "@DIR/a.png"}, 64, "--pitch must be a finite number"},
    {"render_pitch_90", {"render", "--pitch", "90", "--out", "@DIR/a.png"}, 64, "--pitch must be in [-89, 89]"},
    {"render_distance_tiny", {"render", "--distance", "0.5", "--out", "@DIR/a.png"}, 64, "--distance must be in [1.5, 100]"},
    {"render_distance_zero", {"render", "--distance", "0", "--out", "@DIR/precious.png"}, 64, "--distance must be in [1.5, 100] (got 0)"},
    {"render_distance_huge", {"render", "--distance", "100.5", "--out", "@DIR/a.png"}, 64, "--distance must be in [1.5, 100] (got 100.5)"},
    {"render_duration_negative", {"render", "--duration", "-1", "--out", "@DIR/precious.png"}, 64, "--duration must be in [0.001, 1e6] s, or 0 for none (got -1)"},
    {"render_mtllib_fifo", {"render", "--model", "@DIR/fifo_mtl.obj", "--out", "@DIR/precious.png"}, 65, "is a FIFO"},
    {"render_model_fifo", {"render", "--model", "@DIR/fifo.mtl", "--out", "@DIR/precious.png"}, 66, "is a FIFO"},
    {"render_mtllib_dev_zero", {"render", "--model", "@DIR/zero_mtl.obj", "--out", "@DIR/precious.png"}, 65, "is a character device"},
    // No usable font: 69 before any context is made, for render and for the window (the font is
    // looked for before the display is opened, so any DISPLAY will do).
    {"render_font_missing", {"render", "--out", "@DIR/precious.png"}, 69, "no usable font (SLERPVIZ_FONT): /nonexistent/x.ttf: cannot open", {"SLERPVIZ_FONT=/nonexistent/x.ttf"}},
    {"render_font_not_truetype", {"render", "--out", "@DIR/precious.png"}, 69, "l.json: not a TrueType font", {"SLERPVIZ_FONT=@DIR/l.json"}},
    {"render_no_font_at_all", {"render", "--out", "@DIR/precious.png"}, 69, "no usable font: fontconfig has no DejaVu Sans (it finds no font at all); install fonts-dejavu-core", {"FONTCONFIG_FILE=@DIR/nofonts.conf"}},
    {"window_no_font", {"--frames", "1", "--screenshot", "@DIR/precious.png"}, 69, "slerpviz window: no usable font: fontconfig has no DejaVu Sans", {"FONTCONFIG_FILE=@DIR/nofonts.conf", "DISPLAY=:9999"}},
#if SLERPVIZ_HAVE_OSMESA
    // Mesa's OSMesa crashes inside itself here; the probe in a child turns that into 69.
    {"osmesa_missing_gallium_driver", {"render", "--backend", "osmesa", "--size", "64x48", "--out", "@DIR/precious.png"}, 69, "GALLIUM_DRIVER=zink", {"GALLIUM_DRIVER=zink"}},
    {"osmesa_unknown_gallium_driver", {"render", "--backend", "osmesa", "--size", "64x48", "--out", "@DIR/a.png"}, 69, "crashed", {"GALLIUM_DRIVER=nonexistent"}},
    {"osmesa_glsl_110", {"render", "--backend", "osmesa", "--size", "64x48", "--out", "@DIR/a.png"}, 69, "MESA_GLSL_VERSION_OVERRIDE=110", {"MESA_GLSL_VERSION_OVERRIDE=110"}},
#else
    // Built without OSMesa: asked for, it is 69 and says so, before anything is read or written.
    {"render_osmesa_not_built", {"render", "--backend", "osmesa", "--out", "@DIR/precious.png"}, 69, "--backend osmesa: not built in: this slerpviz was built without OSMesa"},
#endif
};

// Streams, links, names from hostile files and bounded reading (issue "Nothing lost, round 3").
const BadInput kStreamCases[] = {
    // A "regular" file that blocks: refused at its first empty read (it hung), or not opened.
    {"scene_proc_kmsg", {"sample", "--scene", "/proc/kmsg", "--out", "@DIR/precious.csv"}, 66, "/proc/kmsg"},
    {"model_proc_kmsg", {"render", "--model", "/proc/kmsg", "--out", "@DIR/precious.png"}, 66, "/proc/kmsg"},
    {"deck_proc_kmsg", {"render", "--deck", "/proc/kmsg", "--out", "@DIR/s_{02}.png"}, 66, "/proc/kmsg"},
    // A file's name with an escape sequence (retitles a terminal) and a newline: quoted.
    {"scene_name_escapes", {"sample", "--scene", "@DIR/\x1b]0;pwned\x07\x1b[2J\n.json", "--out", "-"}, 66, "\\x1b]0;pwned\\x07"},
    {"scene_name_c1_csi", {"sample", "--scene", "@DIR/\xc2\x9b" "2J.json", "--out", "-"}, 66, "\\xc2\\x9b2J"},
    // The window's screenshot over a deck step's scene file: refused as render refuses it.
    {"window_screenshot_is_deck_scene", {"--deck", "@DIR/deck_l.json", "--frames", "1", "--screenshot", "@DIR/1.png"}, 64, "is the input file"},
};

std::string caseName(const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; }

// ---- cost bounded by the input's size (issue 28): each limit, just past it ----------------------

// n items of `item` (its {} replaced by the index), sep between them, between head and tail,
// written to file.
void writeRepeated(const fs::path& file, const std::string& head, const std::string& item, size_t n,
                   const std::string& tail, const char* sep = ",") {
    std::ofstream out(file, std::ios::binary);
    out << head;
    const size_t at = item.find("{}");
    for (size_t i = 0; i < n; ++i)
        out << (i ? sep : "")
            << (at == std::string::npos
                    ? item
                    : item.substr(0, at) + std::to_string(i) + item.substr(at + 2));
    out << tail;
}

void makeCostInputs(const fs::path& dir, const std::string& caseName) {
    const std::string deckHead = R"({"format": "slerpviz-deck", "version": 1, "steps": [)";
    const std::string step = R"({"title": "t", "scene": "l.json"})";
    if (caseName == "cost_keys")
        writeRepeated(dir / "keys.json", R"({"format": "slerpviz-scene", "version": 1, "keys": [)",
                      R"({"time": {}, "quat": [1,0,0,0]})", 100001, "]}");
    if (caseName == "cost_deck_steps")
        writeRepeated(dir / "steps.json", deckHead, step, 100001, "]}");
    if (caseName == "cost_reveal_stages")
        writeRepeated(dir / "stages.json",
                      deckHead + R"({"title": "t", "scene": "l.json", "reveal": [)",
                      R"({"tab": "live"})", 101, "]}]}");
    if (caseName == "cost_model_triangles") // 1,000,001 triangles: refused before tinyobjloader
        writeRepeated(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "f 1 2 3", 1000001, "\n",
                      "\n");
    if (caseName == "cost_face_vertices") // one face of 10^6 vertices: was over 2 minutes
        writeRepeated(dir / "face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf ", "1 2 3", 333334, "\n",
                      " ");
    // Names and text from hostile files, in the scene, deck and model messages and the JSON
    // parser's echo: escaped, never raw (an escape sequence retitles and clears a terminal).
    if (caseName == "name_scene_escape")
        std::ofstream(dir / "\x1b]0;pwned\x07.json") << "{\"format\": ";
    if (caseName == "name_deck_step_scene") {
        std::ofstream(dir / "\x1b[2J.json")
            << R"({"format":"slerpviz-scene","version":1,"keys":[{"time":0,"quat":[0,0,0,0]},{"time":1,"quat":[1,0,0,0]}]})";
        std::ofstream(dir / "hostile.json")
            << deckHead << R"({"title": "t", "scene": "\u001b[2J.json"}]})";
    }
    if (caseName == "name_model_escape")
        std::ofstream(dir / "\x1b]2;x\x07.obj") << "v 1 2\nf 1 2 99\n";
    if (caseName == "json_echo_c1")
        std::ofstream(dir / "c1.json") << "{\"format\": \"ab\xc2\x9b"
                                          "2J\n\"}";
    if (caseName == "json_echo_number")
        std::ofstream(dir / "digits.json") << "{\"format\": 1" << std::string(100000, '1') << "}";
    if (caseName == "deck_step_model_missing" || caseName == "window_deck_step_model_missing")
        std::ofstream(dir / "nomodel.json")
            << deckHead << step
            << R"(, {"title": "two", "scene": {"format": "slerpviz-scene", "version": 1, "keys": [{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "quat": [0,0,0,1]}], "model": "nope.obj"}}]})";
    if (caseName == "deck_show_empty")
        std::ofstream(dir / "noshow.json")
            << deckHead << R"({"title": "t", "scene": "l.json", "show": []}]})";
    if (caseName == "cost_caption_5mb") // was 22 s and 2.1 GB, drawn at 3 px
        std::ofstream(dir / "caption.json")
            << deckHead << R"({"title": "t", "scene": "l.json", "caption": ")"
            << std::string(5 << 20, 'x') << "\"}]}";
    if (caseName == "cost_nesting_60mb") // refused at the 33rd bracket, not after 66 s and 3.3 GB
        std::ofstream(dir / "brackets.json")
            << R"({"format": "slerpviz-scene", "version": )" << std::string(30 << 20, '[')
            << std::string(30 << 20, ']') << "}";
}

const BadInput kCostCases[] = {
    {"deck_step_model_missing",
     {"render", "--deck", "@DIR/nomodel.json", "--out", "@DIR/s_{}.png"},
     66,
     "nomodel.json: step 2 (\"two\"): model: nope.obj: cannot open"},
    {"window_deck_step_model_missing",
     {"--deck", "@DIR/nomodel.json", "--step", "2"},
     66,
     "nomodel.json: step 2 (\"two\"): model: nope.obj: cannot open",
     {"DISPLAY=:9999"}},
    {"name_scene_escape",
     {"sample", "--scene", "@DIR/\x1b]0;pwned\x07.json", "--out", "-"},
     65,
     "\\x1b]0;pwned\\x07.json': invalid JSON"},
    {"name_deck_step_scene",
     {"render", "--deck", "@DIR/hostile.json", "--out", "@DIR/s_{}.png"},
     65,
     "\\x1b[2J.json': keys[0].quat: zero-length quaternion"},
    {"name_model_escape",
     {"render", "--model", "@DIR/\x1b]2;x\x07.obj", "--out", "@DIR/precious.png"},
     65,
     "\\x1b]2;x\\x07.obj': a face refers"},
    {"json_echo_c1",
     {"sample", "--scene", "@DIR/c1.json", "--out", "-"},
     65,
     "last read: '\"ab\\xc2\\x9b2J<U+000A>'"},
    {"json_echo_number",
     {"sample", "--scene", "@DIR/digits.json", "--out", "-"},
     65,
     "number overflow parsing '1111"},
    {"cost_caption_5mb",
     {"render", "--deck", "@DIR/caption.json", "--out", "@DIR/s_{}.png"},
     65,
     "caption.json: step 1 (\"t\"): caption: line 1 has 5242880 characters, at most 100"},
    {"deck_show_empty",
     {"render", "--deck", "@DIR/noshow.json", "--out", "@DIR/s_{}.png"},
     65,
     "noshow.json: step 1 (\"t\"): show: no view named"},
    {"cost_model_triangles",
     {"render", "--model", "@DIR/tri.obj", "--out", "@DIR/precious.png"},
     65,
     "tri.obj: line 1000004: more than 1000000 triangles (a face of n vertices makes n - 2; the "
     "most a model may have)"},
    {"cost_face_vertices",
     {"render", "--model", "@DIR/face.obj", "--out", "@DIR/precious.png"},
     65,
     "face.obj: line 4: a face of 1000002 vertices (at most 256 a face)"},
    {"cost_keys",
     {"sample", "--scene", "@DIR/keys.json", "--out", "@DIR/precious.csv"},
     65,
     "keys.json: keys: more than 100000 keys (the most a scene may have)"},
    {"cost_deck_steps",
     {"render", "--deck", "@DIR/steps.json", "--out", "@DIR/s_{}.png"},
     65,
     "steps.json: steps: more than 100000 steps (the most a deck may have)"},
    {"cost_reveal_stages",
     {"render", "--deck", "@DIR/stages.json", "--out", "@DIR/s_{}.png"},
     65,
     "stages.json: step 1: reveal: more than 100 reveal stages (the most a step may have)"},
    {"cost_nesting_60mb",
     {"render", "--scene", "@DIR/brackets.json", "--out", "@DIR/precious.png"},
     65,
     "brackets.json: version[0][0]"},
};

} // namespace

INSTANTIATE_TEST_SUITE_P(Sample, CliBadInput, ::testing::ValuesIn(kSampleCases), caseName);
INSTANTIATE_TEST_SUITE_P(Render, CliBadInput, ::testing::ValuesIn(kRenderCases), caseName);
INSTANTIATE_TEST_SUITE_P(Streams, CliBadInput, ::testing::ValuesIn(kStreamCases), caseName);
INSTANTIATE_TEST_SUITE_P(Cost, CliBadInput, ::testing::ValuesIn(kCostCases), caseName);

// Crashes and hangs (issue 28): values 40,000 characters long (libstdc++'s recursive std::regex
// overflowed the stack on them: exit 139), and numbers too large for a double (an infinity, then
// called non-finite: 65 where a bad flag value is 64).
const std::string kBlanks40k(40000, ' '), kZeros40k(40000, '0');
const BadInput kCrashCases[] = {
    {"size_40000_blanks", {"render", "--size", kBlanks40k, "--out", "@DIR/precious.png"}, 64, "(40000 bytes): expected WxH"},
    {"window_size_40000_blanks", {"--size", kBlanks40k}, 64, "(40000 bytes): expected WxH"},
    {"size_40000_digits", {"render", "--size", "1" + kZeros40k + "x16", "--out", "@DIR/a.png"}, 64, "(40004 bytes): expected WxH"},
    {"size_blanks_between", {"render", "--size", "64x" + kBlanks40k + "48x", "--out", "@DIR/a.png"}, 64, "(40006 bytes): expected WxH"},
    {"pattern_40000_digit_braces", {"render", "--frames", "2", "--out", "@DIR/f_{" + kZeros40k + "}.png"}, 64, "at most 9 digits"},
    {"pattern_40000_digit_printf", {"render", "--frames", "2", "--out", "@DIR/f_%" + kZeros40k + "d.png"}, 64, "at most 9 digits"},
    {"deck_pattern_40000_digits", {"render", "--deck", "@DIR/l.json", "--out", "@DIR/s_{" + kZeros40k + "}.png"}, 64, "at most 9 digits"},
    {"views_100kb", {"render", "--views", std::string(100 * 1024, 'v'), "--out", "@DIR/a.png"}, 64, "(102400 bytes)"},
    {"views_100kb_empty_name", {"render", "--views", std::string(100 * 1024, ','), "--out", "@DIR/a.png"}, 64, "(102400 bytes)"},
    {"h_overflow", {"render", "--h", "1e400", "--out", "@DIR/precious.png"}, 64, "--h: '1e400' is out of range"},
    {"window_h_overflow", {"--h", "-1e400"}, 64, "--h: '-1e400' is out of range"},
    {"report_h_overflow", {"report", "--h", "1e400"}, 64, "--h: '1e400' is out of range"},
    {"h_40000_digits", {"render", "--h", "1" + kZeros40k, "--out", "@DIR/a.png"}, 64, "(40001 bytes) is out of range"},
    {"yaw_overflow", {"render", "--yaw", "1e400", "--out", "@DIR/a.png"}, 64, "--yaw: '1e400' is out of range"},
    {"ui_scale_overflow", {"render", "--ui-scale", "1e99999", "--out", "@DIR/a.png"}, 64, "--ui-scale: '1e99999' is out of range"},
};

INSTANTIATE_TEST_SUITE_P(Crash, CliBadInput, ::testing::ValuesIn(kCrashCases), caseName);

// Text on a standard output that cannot take it (a full disk, a closed descriptor): 73 with a
// line on stderr, as for an `--out -` that cannot be written; it was 0 and nothing said.
TEST(CliStandardOutput, AFailedWriteIs73) {
    using slerpviz::test::runShell;
    using slerpviz::test::shellQuote;
    const std::string exe = shellQuote(SLERPVIZ_EXE);
    for (const char* args : {"--help", "-h", "help", "help render", "--version", "render --help",
                             "sample --help", "report --help", "report --version"}) {
        const auto full = runShell(exe + " " + args + " > /dev/full");
        EXPECT_EQ(full.exitCode, 73) << args << ": " << full.err;
        EXPECT_NE(full.err.find("standard output: write failed (no space left on device)"),
                  std::string::npos)
            << args << ": " << full.err;
        EXPECT_EQ(std::count(full.err.begin(), full.err.end(), '\n'), 1) << full.err;
    }
    // A closed descriptor, and a device that takes the text (0), for a form of each writer.
    for (const char* args : {"--help", "render --help", "report --version"}) {
        const auto closed = runShell(exe + " " + args + " >&-");
        EXPECT_EQ(closed.exitCode, 73) << args << ": " << closed.err;
        EXPECT_NE(closed.err.find("standard output: write failed"), std::string::npos) << closed.err;
        const auto fine = runShell(exe + " " + args + " > /dev/null");
        EXPECT_EQ(fine.exitCode, 0) << args << ": " << fine.err;
    }
}

// A damaged TrueType file (issue 28): stb_truetype trusts every offset in it, and a loca entry
// past glyf or random bytes in glyf crashed render and the window (139). Checked first, it is
// "no usable font", 69, from $SLERPVIZ_FONT or from fontconfig, before anything is written.
// (font_check_tests: 24 seeded corruptions, each refused or harmless to both bakes.)
TEST(CliDamagedFont, IsNoUsableFont69) {
    using slerpviz::test::runProcess;
    std::ifstream in("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", std::ios::binary);
    const std::string font((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(font.size(), 100000u) << "DejaVuSans.ttf missing (fonts-dejavu-core)";
    auto be32 = [&](size_t at) {
        return std::uint32_t(std::uint8_t(font[at])) << 24 |
               std::uint32_t(std::uint8_t(font[at + 1])) << 16 |
               std::uint32_t(std::uint8_t(font[at + 2])) << 8 |
               std::uint32_t(std::uint8_t(font[at + 3]));
    };
    size_t loca = 0, glyf = 0;
    for (size_t i = 0; i < (size_t(std::uint8_t(font[4])) << 8 | std::uint8_t(font[5])); ++i) {
        if (font.compare(12 + 16 * i, 4, "loca") == 0) loca = be32(12 + 16 * i + 8);
        if (font.compare(12 + 16 * i, 4, "glyf") == 0) glyf = be32(12 + 16 * i + 8);
    }
    ASSERT_TRUE(loca && glyf);
    const fs::path dir =
        fs::temp_directory_path() / ("slerpviz_font69_" + std::to_string(::getpid()));
    fs::create_directories(dir / "fonts");
    std::string pastGlyf = font, noisyGlyf = font;
    for (size_t g = 30; g < 90; ++g) // DejaVu's loca is long (4 bytes an entry)
        pastGlyf.replace(loca + 4 * g, 4, std::string("\x7f\xff\x00\x00", 4));
    std::mt19937 rng(28);
    for (int i = 0; i < 2000; ++i)
        noisyGlyf[glyf + rng() % 500000] = char(rng());
    std::ofstream(dir / "past.ttf", std::ios::binary) << pastGlyf;
    std::ofstream(dir / "noisy.ttf", std::ios::binary) << noisyGlyf;
    std::ofstream(dir / "fonts/DejaVuSans.ttf", std::ios::binary) << pastGlyf;
    std::ofstream(dir / "fonts.conf")
        << "<?xml version=\"1.0\"?>\n<fontconfig><dir>" << (dir / "fonts").string()
        << "</dir><cachedir>" << (dir / "cache").string() << "</cachedir></fontconfig>\n";
    std::ofstream(dir / "precious.png") << "precious\n";
    const std::string out = (dir / "precious.png").string();
    struct Case {
        std::vector<std::string> args, env;
        const char* message;
    } cases[] = {
        {{"render", "--out", out},
         {"SLERPVIZ_FONT=" + (dir / "past.ttf").string()},
         "past.ttf: not a TrueType font stb_truetype can read (loca: glyph 29 lies past the end of "
         "glyf)"},
        {{"render", "--out", out},
         {"SLERPVIZ_FONT=" + (dir / "noisy.ttf").string()},
         "noisy.ttf: not a TrueType font stb_truetype can read (glyf: glyph"},
        {{"--frames", "1", "--screenshot", out},
         {"SLERPVIZ_FONT=" + (dir / "noisy.ttf").string(), "DISPLAY=:9999"},
         "slerpviz window: no usable font (SLERPVIZ_FONT)"},
        {{"render", "--out", out},
         {"FONTCONFIG_FILE=" + (dir / "fonts.conf").string()},
         "no usable font: "},
    };
    for (const Case& c : cases) {
        std::vector<std::string> argv{SLERPVIZ_EXE};
        argv.insert(argv.end(), c.args.begin(), c.args.end());
        const auto r = runProcess(argv, c.env);
        EXPECT_EQ(r.signal, 0) << r.err;
        EXPECT_EQ(r.exitCode, 69) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(readFile(dir / "precious.png"), "precious\n");
    }
    fs::remove_all(dir);
}

#if defined(__SANITIZE_ADDRESS__)
// In the ASan + UBSan build (test.sh's second step) the table above runs against an instrumented
// executable: every case there is then also a check for memory errors and undefined behaviour
// (a sanitizer report fails its one-line check).
TEST(CliBadInputBuild, TheTableRunsUnderAsanAndUbsan) {
    std::ifstream in(SLERPVIZ_EXE, std::ios::binary);
    const std::string exe((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(exe.find("__asan_init"), std::string::npos) << "slerpviz is not built with ASan";
    EXPECT_NE(exe.find("__ubsan_handle"), std::string::npos) << "slerpviz is not built with UBSan";
}
#endif
