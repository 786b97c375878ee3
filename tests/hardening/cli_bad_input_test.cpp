// The table of bad inputs: every one must give its exit code, a one-line message that names the
// problem, no crash, and no file left half-written (a file the user had stays as it was).
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using slerpviz::test::runProcess;

namespace {

struct BadInput {
    const char* name;
    std::vector<std::string> args; // after the executable; "@DIR" is replaced by a scratch dir
    int exitCode;
    const char* message;           // substring the stderr line must contain
    std::vector<std::string> env{};
};

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class CliBadInput : public ::testing::TestWithParam<BadInput> {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("slerpviz_bad_" + std::to_string(::getpid()) + "_" +
                                           std::to_string(counter++));
        fs::create_directories(dir / "adir");
        std::ofstream(dir / "precious.csv") << "precious\n";
        std::ofstream(dir / "precious.png") << "precious\n";
        std::ofstream(dir / "truncated.json") << "{\"format\": \"slerpviz-scene\", \"version\": 1, \"keys\": [";
        std::ofstream(dir / "zero.json")
            << R"({"format":"slerpviz-scene","version":1,"keys":[{"time":0,"quat":[0,0,0,0]},{"time":1,"quat":[1,0,0,0]}]})";
        std::ofstream(dir / "bad.obj") << "v 1 2\nf 1 2 99\n";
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
    const auto r = runProcess(argv, c.env);
    EXPECT_EQ(r.signal, 0) << "crashed with signal " << r.signal << "\n" << r.err;
    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos)
        << "stderr should name the problem (\"" << c.message << "\"), got: " << r.err;
    // One line: the message, and no stack trace or sanitizer report.
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
    EXPECT_EQ(readFile(dir / "precious.csv"), "precious\n");
    EXPECT_EQ(readFile(dir / "precious.png"), "precious\n");
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
            << "temporary file left behind: " << e.path();
    EXPECT_TRUE(fs::is_directory(dir / "adir"));
}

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
    {"zero_quaternion", {"sample", "--p", "0,0,0,0", "--out", "@DIR/precious.csv"}, 65, "zero-length quaternion"},
    {"nan_quaternion", {"sample", "--p", "nan,0,0,0", "--out", "@DIR/precious.csv"}, 65, "not a finite number"},
    {"inf_quaternion", {"sample", "--q", "1,inf,0,0", "--out", "-"}, 65, "not a finite number"},
    {"three_numbers", {"sample", "--q", "1,2,3", "--out", "-"}, 65, "needs 4 numbers"},
    {"zero_axis", {"sample", "--q", "0,0,0@90", "--out", "-"}, 65, "zero-length rotation axis"},
    {"missing_angle", {"sample", "--q", "0,0,1@", "--out", "-"}, 65, "angle"},
    {"garbage_rotation", {"sample", "--q", "quarter turn", "--out", "-"}, 65, "not a number"},
    {"overflow_number", {"sample", "--q", "1e999,0,0,0", "--out", "-"}, 65, "out of range"},
    {"missing_scene", {"sample", "--scene", "@DIR/nope.json", "--out", "-"}, 66, "cannot open"},
    {"directory_scene", {"sample", "--scene", "@DIR/adir", "--out", "-"}, 66, "is a directory"},
    {"truncated_scene", {"sample", "--scene", "@DIR/truncated.json", "--out", "@DIR/precious.csv"}, 65, "invalid JSON"},
    {"zero_quat_scene", {"sample", "--scene", "@DIR/zero.json", "--out", "-"}, 65, "keys[0].quat: zero-length quaternion"},
    {"out_under_file", {"sample", "--out", "/dev/null/x.csv"}, 73, "/dev/null/x.csv"},
    {"out_is_directory", {"sample", "--out", "@DIR/adir"}, 73, "adir"},
    {"out_missing_dir", {"sample", "--out", "@DIR/no/such/dir/x.csv"}, 73, "x.csv"},
    // The window checks its flags before it looks for a display.
    {"window_h_nan", {"--h", "nan"}, 65, "--h must be a finite number"},
    {"window_unknown_method", {"--method", "warp"}, 64, "unknown method 'warp'"},
    {"window_zero_quaternion", {"--q", "0,0,0,0"}, 65, "zero-length quaternion"},
};

const BadInput kRenderCases[] = {
    {"render_size_zero", {"render", "--size", "0x0", "--out", "@DIR/a.png"}, 64, "--size"},
    {"render_size_huge", {"render", "--size", "100000x100000", "--out", "@DIR/a.png"}, 64, "--size"},
    {"render_size_garbage", {"render", "--size", "big", "--out", "@DIR/a.png"}, 64, "--size"},
    {"render_unknown_backend", {"render", "--backend", "vulkan", "--out", "@DIR/a.png"}, 64, "vulkan"},
    {"render_missing_out", {"render"}, 64, "--out"},
    {"render_frames_zero", {"render", "--frames", "0", "--out", "@DIR/f_{04}.png"}, 64, "--frames"},
    {"render_h_nan", {"render", "--h", "nan", "--out", "@DIR/a.png"}, 65, "--h"},
    {"render_zero_quaternion", {"render", "--p", "0,0,0,0", "--out", "@DIR/precious.png"}, 65, "zero-length quaternion"},
    {"render_missing_scene", {"render", "--scene", "@DIR/nope.json", "--out", "@DIR/a.png"}, 66, "cannot open"},
    {"render_truncated_scene", {"render", "--scene", "@DIR/truncated.json", "--out", "@DIR/precious.png"}, 65, "invalid JSON"},
    {"render_missing_model", {"render", "--model", "@DIR/nope.obj", "--out", "@DIR/a.png"}, 66, "nope.obj"},
    {"render_bad_model", {"render", "--model", "@DIR/bad.obj", "--out", "@DIR/precious.png"}, 65, "bad.obj"},
    {"render_no_egl", {"render", "--backend", "egl", "--out", "@DIR/a.png"}, 69, "egl", kNoEgl},
    {"render_no_gl_at_all", {"render", "--out", "@DIR/precious.png"}, 69, "osmesa", kNoGl},
    {"render_out_under_file", {"render", "--backend", "osmesa", "--size", "64x48", "--out", "/dev/null/x.png"}, 73, "/dev/null/x.png"},
    {"render_out_is_directory", {"render", "--backend", "osmesa", "--size", "64x48", "--out", "@DIR/adir"}, 73, "adir"},
};

std::string caseName(const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; }

} // namespace

INSTANTIATE_TEST_SUITE_P(Sample, CliBadInput, ::testing::ValuesIn(kSampleCases), caseName);
INSTANTIATE_TEST_SUITE_P(Render, CliBadInput, ::testing::ValuesIn(kRenderCases), caseName);
