// ProgramPipe and runProgram on their own, with small POSIX programs standing in for ffmpeg:
// bytes reach the child's standard input and its output file, its exit status and standard
// error come back, a child that stops reading does not kill us with SIGPIPE, one that neither
// reads nor computes is killed after SLERPVIZ_CHILD_STALL_S, and a missing program is 127.
#include "output/program_pipe.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace slerpviz {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class ProgramPipeTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("slerpviz_pipe_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    int openOut(const std::string& name) {
        return ::open((dir / name).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    }
    fs::path dir;
};

TEST_F(ProgramPipeTest, BytesReachTheChildAndItsOutput) {
    const int out = openOut("out.bin");
    ASSERT_GE(out, 0);
    ProgramPipe p;
    ASSERT_EQ(p.start({"cat"}, out), "");
    std::string bytes;
    for (int i = 0; i < 300000; ++i) bytes += char('a' + i % 26); // more than a pipe holds
    ASSERT_TRUE(p.write(bytes.data(), bytes.size()));
    EXPECT_EQ(p.finish(), 0);
    ::close(out);
    EXPECT_EQ(slurp(dir / "out.bin"), bytes);
    EXPECT_FALSE(p.stalled());
}

TEST_F(ProgramPipeTest, TheChildGetsDescriptorThree) {
    const int f3 = openOut("three.txt");
    ASSERT_GE(f3, 0);
    ProgramPipe p;
    ASSERT_EQ(p.start({"sh", "-c", "cat >&3"}, -1, f3), "");
    ASSERT_TRUE(p.write("via fd 3", 8));
    EXPECT_EQ(p.finish(), 0);
    ::close(f3);
    EXPECT_EQ(slurp(dir / "three.txt"), "via fd 3");
}

TEST_F(ProgramPipeTest, ExitStatusAndStandardErrorComeBack) {
    ProgramPipe p;
    ASSERT_EQ(p.start({"sh", "-c", "cat >/dev/null; echo 'disk full' >&2; exit 3"}), "");
    ASSERT_TRUE(p.write("x", 1));
    EXPECT_EQ(p.finish(), 3);
    EXPECT_NE(p.errorOutput().find("disk full"), std::string::npos) << p.errorOutput();
}

TEST_F(ProgramPipeTest, AChildThatStopsReadingIsAFailedWriteNotSigpipe) {
    ProgramPipe p;
    ASSERT_EQ(p.start({"sh", "-c", "exit 0"}), "");
    const std::string big(1 << 20, 'z');
    bool ok = true;
    for (int i = 0; i < 8 && ok; ++i) ok = p.write(big.data(), big.size());
    EXPECT_FALSE(ok) << "writing into a pipe nobody reads must fail";
    EXPECT_EQ(p.finish(), 0); // we are still here: SIGPIPE did not end the process
}

TEST_F(ProgramPipeTest, AStalledChildIsKilled) {
    ::setenv("SLERPVIZ_CHILD_STALL_S", "1", 1);
    ProgramPipe p;
    ASSERT_EQ(p.start({"sleep", "30"}), "");
    const auto t0 = std::chrono::steady_clock::now();
    // More than the pipe holds (start() may enlarge it): a write must wait, and then fail.
    const std::string big(1 << 20, 'z');
    bool ok = true;
    for (int i = 0; i < 64 && ok; ++i) ok = p.write(big.data(), big.size());
    EXPECT_FALSE(ok);
    EXPECT_TRUE(p.stalled());
    EXPECT_EQ(p.finish(), -1); // killed
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ::unsetenv("SLERPVIZ_CHILD_STALL_S");
    EXPECT_LT(sec, 10.0) << "waited for the child instead of killing it";
    EXPECT_GE(sec, 0.9);
}

TEST_F(ProgramPipeTest, AMissingProgramIs127) {
    ProgramPipe p;
    const std::string err = p.start({"/nonexistent/ffmpeg"});
    if (err.empty()) { // started, then execvp failed in the child
        EXPECT_EQ(p.finish(), 127);
    }
    const ProgramRun r = runProgram({"/nonexistent/ffprobe"});
    EXPECT_EQ(r.exitCode, 127);
}

TEST_F(ProgramPipeTest, RunProgramReturnsItsOutput) {
    const ProgramRun r = runProgram({"sh", "-c", "echo out; echo err >&2; exit 4"});
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_EQ(r.out, "out\n");
}

} // namespace
} // namespace slerpviz
