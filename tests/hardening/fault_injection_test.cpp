// Injected I/O failures: an LD_PRELOAD shim (fault_inject.c) fails the k-th write, fsync, close
// or rename of the real executable (and of fault_writer, for the writers the command line does
// not reach), one writer a test so that CTest spreads them over the cores: they were one serial
// test of ~1,000 processes (576 s at load, 178 s under ASan).
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using slerpviz::test::ProcessResult;
using slerpviz::test::runProcess;

namespace {

const std::string kExe = SLERPVIZ_EXE;

std::string readFile(const fs::path& p) { return slerpviz::test::readWholeFile(p.string()); }

// Equal bytes, or where they part: gtest's own diff of two multi-megabyte CSVs is quadratic in
// memory (a broken writer once took the test to 14 GB).
::testing::AssertionResult sameBytes(const std::string& got, const std::string& want) {
    if (got == want) return ::testing::AssertionSuccess();
    size_t at = 0;
    while (at < got.size() && at < want.size() && got[at] == want[at]) ++at;
    return ::testing::AssertionFailure() << got.size() << " bytes where " << want.size()
                                         << " were expected, first different at byte " << at;
}

struct Writer {
    const char* name;
    std::vector<std::string> args; // "@OUT" is the target
    const char* target;            // file name in the scratch directory
    bool sequence = false;         // frames before a failure are written whole: old or new is fine
};

const Writer kWriters[] = {
    {"png", {kExe, "render", "--size", "64x48", "--no-ui", "--out", "@OUT"}, "a.png"},
    {"csv",
     {kExe, "sample", "--steps", "20000", "--method", "slerp", "--method", "lerp", "--out", "@OUT"},
     "a.csv"},
    {"sequence",
     {kExe, "render", "--frames", "3", "--size", "64x48", "--no-ui", "--encode-threads", "1",
      "--out", "@SEQ"},
     "f_0001.png",
     true},
    {"mp4",
     {kExe, "render", "--frames", "3", "--size", "64x48", "--no-ui", "--out", "@OUT"},
     "a.mp4"},
    {"gif",
     {kExe, "render", "--frames", "3", "--size", "64x48", "--no-ui", "--out", "@OUT"},
     "a.gif"},
    {"scene", {FAULT_WRITER, "scene", "@OUT"}, "a.json"},
    {"settings", {FAULT_WRITER, "settings", "@DIR"}, "window.json"},
};

class InjectedFailures : public ::testing::TestWithParam<Writer> {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("slerpviz_fault_" + std::to_string(::getpid()) + "_" + GetParam().name);
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

// Every write, fsync, close and rename of the writer, failed in turn (the k-th one, k = 1, 2, ...
// until none is left): the old file is kept byte for byte (or, for a sequence, the frame is old
// or whole), the exit code is 73 (70: an internal failure), no temporary is left, and a run that
// says 0 wrote exactly the clean run's bytes.
TEST_P(InjectedFailures, NeverLoseTheOldFile) {
    int faultsFired = 0;
    {
        const Writer& w = GetParam();
        const fs::path sub = dir / w.name;
        fs::create_directories(sub);
        const fs::path target = sub / w.target;
        auto argsFor = [&](const fs::path& where) {
            std::vector<std::string> a = w.args;
            for (std::string& s : a) {
                if (s == "@OUT") s = (where / w.target).string();
                if (s == "@SEQ") s = (where / "f_{04}.png").string();
                if (s == "@DIR") s = where.string();
            }
            return a;
        };
        // What a run without faults writes.
        const fs::path ref = dir / (std::string(w.name) + "_ref");
        fs::create_directories(ref);
        const ProcessResult clean = runProcess(argsFor(ref));
        ASSERT_EQ(clean.exitCode, 0) << w.name << ": " << clean.err;
        const std::string expected = readFile(ref / w.target);
        ASSERT_FALSE(expected.empty()) << w.name;
        for (const char* op : {"write", "fsync", "close", "rename"}) {
            for (int k = 1; k <= 40; ++k) {
                const std::string old =
                    std::string("old ") + w.name + " " + op + " " + std::to_string(k);
                std::ofstream(target, std::ios::binary | std::ios::trunc) << old;
                const fs::path fired = dir / "fired";
                fs::remove(fired);
                const ProcessResult r = runProcess(
                    argsFor(sub),
                    {"LD_PRELOAD=" FAULT_INJECT_LIB,
                     "SLERPVIZ_FAULT=" + std::string(op) + ":" + std::to_string(k) + ":ENOSPC",
                     "SLERPVIZ_FAULT_EXE=slerpviz,fault_writer",
                     "SLERPVIZ_FAULT_FIRED=" + fired.string(), "SLERPVIZ_FAULT_DIR=" + sub.string(),
                     "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0"});
                const std::string now = readFile(target);
                const std::string where = std::string(w.name) + " " + op + " #" + std::to_string(k);
                EXPECT_EQ(r.signal, 0) << where << ": crashed\n" << r.err;
                if (r.exitCode == 0) {
                    EXPECT_TRUE(sameBytes(now, expected)) << where << ": exit 0 with other bytes";
                } else {
                    if (!(w.sequence && now == expected)) {
                        EXPECT_TRUE(sameBytes(now, old))
                            << where << ": failed (" << r.exitCode << ") and lost the old file\n"
                            << r.err;
                    }
                    EXPECT_TRUE(r.exitCode == 73 || r.exitCode == 70)
                        << where << ": " << r.exitCode << r.err;
                }
                int temps = 0;
                for (const auto& e : fs::directory_iterator(sub))
                    temps += e.path().filename().string().find(".tmp-") != std::string::npos;
                EXPECT_EQ(temps, 0) << where << ": temporary left";
                if (!fs::exists(fired)) break; // k is past the last such call: the run was clean
                ++faultsFired;
            }
        }
    }
    EXPECT_GE(faultsFired, 3) << "the shim did not inject failures (LD_PRELOAD not honoured?)";
}

std::string writerName(const ::testing::TestParamInfo<Writer>& i) {
    return i.param.name;
}
INSTANTIATE_TEST_SUITE_P(Writers, InjectedFailures, ::testing::ValuesIn(kWriters), writerName);

} // namespace
