// Nothing lost: the real executable against devices, FIFOs, a full disk, odd names, signals, a
// stuck ffmpeg and injected I/O failures. Every case checks that the user's old file is byte for
// byte what it was and that no temporary is left beside it. Devices and full disks are made in a
// private mount namespace (unshare -m + tmpfs + mknod), so the machine's own /dev is never touched.
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;
using slerpviz::test::ProcessResult;
using slerpviz::test::runProcess;
using slerpviz::test::runShell;
using slerpviz::test::shellQuote;

namespace {

const std::string kExe = SLERPVIZ_EXE;

std::string readFile(const fs::path& p) { return slerpviz::test::readWholeFile(p.string()); }
using slerpviz::test::onCi;

class NothingLost : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() / ("slerpviz_lost_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    int temporaries() const {
        int n = 0;
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
        return n;
    }
    // Runs a shell script in a private mount namespace with a tmpfs of `size` at $T.
    ProcessResult inNamespace(const std::string& size, const std::string& script) {
        const std::string t = (dir / "mnt").string();
        fs::create_directories(t);
        return runShell("unshare -m sh -c " +
                        shellQuote("mount -t tmpfs -o size=" + size + " tmpfs " + shellQuote(t) + " || exit 99; T=" +
                                   shellQuote(t) + "; E=" + shellQuote(kExe) + "; " + script));
    }
    bool canUnshare() {
        const ProcessResult r = runShell("unshare -m true");
        return r.exitCode == 0;
    }
    fs::path dir;
};

#define REQUIRE_UNSHARE()                                                                          \
    do {                                                                                           \
        if (!canUnshare()) {                                                                       \
            if (onCi()) FAIL() << "unshare -m is not permitted on CI (runs as root)";              \
            GTEST_SKIP() << "unshare -m needs root (CAP_SYS_ADMIN)";                               \
        }                                                                                          \
    } while (0)

// Character devices are written into and stay devices; a full device is 73 "no space left".
TEST_F(NothingLost, DevicesAreWrittenIntoNeverReplaced) {
    REQUIRE_UNSHARE();
    const ProcessResult r = inNamespace("1m",
        "mknod $T/null c 1 3 && mknod $T/full c 1 7 && mknod $T/zero c 1 5 && mknod $T/v.gif c 1 3 || exit 98;"
        "$E sample --out $T/null; echo \"null=$?\";"
        "$E sample --out $T/full 2>&1; echo \"full=$?\";"
        "$E render --size 64x48 --no-ui --out $T/zero; echo \"zero=$?\";"
        "$E render --size 64x48 --no-ui --out $T/full 2>&1; echo \"renderfull=$?\";"
        "$E render --frames 3 --size 64x48 --no-ui --out $T/v.gif; echo \"gif=$?\";"
        "for f in null full zero v.gif; do [ -c $T/$f ] && echo \"$f:dev\"; done; ls -a $T | grep -c tmp-");
    ASSERT_NE(r.exitCode, 99) << "tmpfs mount failed: " << r.err;
    for (const char* want : {"null=0", "full=73", "zero=0", "renderfull=73", "gif=0", "null:dev", "full:dev",
                             "zero:dev", "v.gif:dev", "no space left on device"})
        EXPECT_NE(r.out.find(want), std::string::npos) << want << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1), "0\n") << "temporaries left: " << r.out;
}

// "-" is standard output for every writer, and gives the same bytes as a file.
TEST_F(NothingLost, DashIsStandardOutput) {
    const ProcessResult csv = runProcess({kExe, "sample", "--steps", "7", "--out", "-"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    ASSERT_EQ(runProcess({kExe, "sample", "--steps", "7", "--out", (dir / "s.csv").string()}).exitCode, 0);
    EXPECT_EQ(csv.out, readFile(dir / "s.csv"));
    const ProcessResult png = runProcess({kExe, "render", "--size", "64x48", "--no-ui", "--out", "-"});
    ASSERT_EQ(png.exitCode, 0) << png.err;
    ASSERT_EQ(runProcess({kExe, "render", "--size", "64x48", "--no-ui", "--out", (dir / "r.png").string()}).exitCode, 0);
    EXPECT_EQ(png.out.substr(0, 8), "\x89PNG\r\n\x1a\n");
    EXPECT_EQ(png.out, readFile(dir / "r.png"));
    EXPECT_FALSE(fs::exists(fs::current_path() / "-"));
}

// A FIFO with no reader is an error at once (not a hang), and stays a FIFO.
TEST_F(NothingLost, AFifoWithNoReaderIsAnError) {
    ASSERT_EQ(::mkfifo((dir / "out.csv").c_str(), 0600), 0);
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessResult r = runProcess({kExe, "sample", "--out", (dir / "out.csv").string()});
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
    EXPECT_EQ(r.exitCode, 73) << r.err;
    EXPECT_NE(r.err.find("a FIFO with no reader"), std::string::npos) << r.err;
    struct stat st {};
    ASSERT_EQ(::lstat((dir / "out.csv").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

// A full disk: ffmpeg prints "Error writing trailer ... No space left" and exits 0; the old
// video must survive byte for byte, for MP4 and GIF alike, with no temporary left.
TEST_F(NothingLost, AFullDiskKeepsTheOldVideo) {
    REQUIRE_UNSHARE();
    for (const char* ext : {"mp4", "gif"}) {
        const std::string old = (dir / (std::string("old.") + ext)).string();
        ASSERT_EQ(runProcess({kExe, "render", "--frames", "4", "--size", "96x64", "--no-ui", "--out", old}).exitCode, 0);
        const std::string name = std::string("v.") + ext;
        const ProcessResult r = inNamespace("48k",
            "cp " + shellQuote(old) + " $T/" + name + " || exit 98;"
            "$E render --frames 40 --size 640x400 --no-ui --out $T/" + name + "; echo \"rc=$?\";"
            "cmp -s " + shellQuote(old) + " $T/" + name + " && echo intact; ls -a $T | grep -c tmp-");
        ASSERT_NE(r.exitCode, 99) << r.err;
        EXPECT_NE(r.out.find("rc=73"), std::string::npos) << ext << ": " << r.out << r.err;
        EXPECT_NE(r.out.find("intact"), std::string::npos) << ext << ": the old video was replaced\n" << r.out;
        EXPECT_EQ(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1), "0\n") << "temporaries left: " << r.out;
        EXPECT_NE(r.err.find("ffmpeg failed to encode"), std::string::npos) << r.err;
    }
}

// ffmpeg must not read the user's name as a protocol ("file:") or an option ("-y..."): the
// files get exactly those names, hold every frame, and nothing else is left.
TEST_F(NothingLost, OutputNamesAreNotFfmpegSyntax) {
    for (const char* name : {"file:x.mp4", "-y.mp4", "pipe:1.gif"}) {
        const ProcessResult r = runShell("cd " + shellQuote(dir.string()) + " && " + shellQuote(kExe) +
                                         " render --frames 3 --size 64x48 --no-ui --out=" + shellQuote(name));
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
        ASSERT_TRUE(fs::is_regular_file(dir / name)) << name;
        const ProcessResult probe = runShell("ffprobe -v error -count_packets -show_entries stream=nb_read_packets "
                                             "-of csv=p=0 " + shellQuote("file:" + (dir / name).string()));
        EXPECT_EQ(probe.out, "3\n") << name << ": " << probe.err;
    }
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file() ? 1 : 100;
    EXPECT_EQ(entries, 3) << "something beside the three videos was left";
}

// A child that stops reading (here a fake ffmpeg that sleeps) is stopped: 73, the old file
// intact, no temporary, in bounded time.
TEST_F(NothingLost, AStuckFfmpegIsStopped) {
    fs::create_directories(dir / "bin");
    for (const char* tool : {"ffmpeg", "ffprobe"}) {
        // Its pid in a file of this test's: the check below looks at this child, not at every
        // process on the machine (pgrep -f '^sleep 600' would see another checkout's).
        std::ofstream(dir / "bin" / tool) << "#!/bin/sh\necho $$ >> " << (dir / "stuck.pids").string()
                                          << "\nexec sleep 600\n";
        fs::permissions(dir / "bin" / tool, fs::perms::owner_all);
    }
    std::ofstream(dir / "v.mp4") << "old video";
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessResult r = runProcess({kExe, "render", "--frames", "30", "--size", "640x400", "--no-ui", "--out",
                                        (dir / "v.mp4").string()},
                                       {"PATH=" + (dir / "bin").string() + ":/usr/bin:/bin", "SLERPVIZ_CHILD_STALL_S=1"});
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
    EXPECT_EQ(r.exitCode, 73) << r.err;
    EXPECT_NE(r.err.find("stopped reading frames"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(dir / "v.mp4"), "old video");
    EXPECT_EQ(temporaries(), 0);
    std::ifstream pids(dir / "stuck.pids");
    int started = 0;
    for (pid_t pid; pids >> pid; ++started) {
        // Gone, or a zombie waiting for the container's init (dead: no longer running).
        const std::string stat = readFile("/proc/" + std::to_string(pid) + "/stat");
        const size_t paren = stat.rfind(')');
        const char state = paren == std::string::npos || paren + 2 >= stat.size() ? 'X' : stat[paren + 2];
        EXPECT_TRUE(state == 'X' || state == 'Z') << "the stuck child " << pid << " was left running";
    }
    EXPECT_GE(started, 1) << "the stand-in ffmpeg never ran";
}

// SIGINT, SIGTERM and a crash mid-sequence: the process dies of the signal, and leaves no
// temporary and the old file as it was (the video is replaced only when whole).
TEST_F(NothingLost, InterruptedRendersLeaveNothingBehind) {
    // A crash mid-video too (an assertion's abort left x.mp4.tmp-*); under ASan a SIGSEGV is
    // ASan's to report, so only the abort is sent there.
#if defined(__SANITIZE_ADDRESS__)
    for (int sig : {SIGTERM, SIGINT, SIGABRT}) {
#else
    for (int sig : {SIGTERM, SIGINT, SIGABRT, SIGSEGV}) {
#endif
        for (const std::string out : {"v.mp4", "v.gif", "f_{04}.png"}) {
            if ((sig == SIGABRT || sig == SIGSEGV) && out != "v.mp4") continue;
            const fs::path sub = dir / (std::to_string(sig) + "_" + out.substr(0, 1) + out.substr(out.size() - 3));
            fs::create_directories(sub);
            const fs::path target = sub / out;
            if (out.find('{') == std::string::npos) std::ofstream(target) << "old";
            std::vector<std::string> argv{kExe, "render", "--frames", "100000", "--size", "320x200", "--no-ui",
                                          "--out", target.string()};
            std::vector<char*> args;
            for (std::string& a : argv) args.push_back(a.data());
            args.push_back(nullptr);
            posix_spawnattr_t attr;
            posix_spawnattr_init(&attr);
            sigset_t def;
            sigemptyset(&def);
            sigaddset(&def, SIGINT);
            sigaddset(&def, SIGTERM);
            posix_spawnattr_setsigdefault(&attr, &def); // as from a terminal: not ignored
            posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
            pid_t pid = 0;
            ASSERT_EQ(posix_spawn(&pid, kExe.c_str(), nullptr, &attr, args.data(), environ), 0);
            posix_spawnattr_destroy(&attr);
            // Wait until it is writing (a temporary exists, or for PNGs some frames are out): up
            // to 30 s, for an ASan build on a loaded 2-core machine (10 s was once too short).
            bool writing = false;
            for (int i = 0; i < 1200 && !writing; ++i) {
                std::this_thread::sleep_for(std::chrono::milliseconds(25));
                int pngs = 0;
                for (const auto& e : fs::directory_iterator(sub)) {
                    const std::string n = e.path().filename().string();
                    writing |= n.find(".tmp-") != std::string::npos && out.find('{') == std::string::npos;
                    pngs += n.rfind("f_", 0) == 0 && n.find(".tmp-") == std::string::npos;
                }
                writing |= pngs >= 5;
            }
            EXPECT_TRUE(writing) << out;
            ::kill(pid, sig);
            int status = 0;
            ASSERT_EQ(::waitpid(pid, &status, 0), pid);
            EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << out << " status " << status;
            for (const auto& e : fs::directory_iterator(sub))
                EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
                    << "left behind after signal " << sig << ": " << e.path();
            if (out.find('{') == std::string::npos) {
                EXPECT_EQ(readFile(target), "old") << out;
            }
        }
    }
    // None of this test's ffmpegs left running: an ffmpeg writes its output through fd 3 (the
    // temporary in this test's folder), so those whose fd 3 lies in the folder are this test's,
    // and another test's ffmpeg running beside this one under ctest -j is not counted. A zombie,
    // dead and waiting for the container's init to reap it, has no descriptors and is not running:
    // a signal between fork and registerChild leaves the child to PR_SET_PDEATHSIG.
    std::vector<std::string> running;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string comm = readFile(e.path() / "comm");
        if (comm != "ffmpeg\n") continue;
        std::error_code ec;
        const fs::path out = fs::read_symlink(e.path() / "fd" / "3", ec);
        if (!ec && out.string().rfind(dir.string(), 0) == 0) running.push_back(pid + " " + out.string());
    }
    EXPECT_EQ(running, std::vector<std::string>{}) << "ffmpeg was left running";
}

// Memory running out is exit 70 with a message that says so, never an abort: an 8192x8192
// render under address-space limits at which Mesa starts (under ~0.5 GB its shader compiler
// itself crashes on a failed malloc, which no caller can catch) but the frame does not fit.
TEST_F(NothingLost, RunningOutOfMemoryIsExit70) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "ASan reserves terabytes of address space: ulimit -v cannot apply";
#else
    for (const char* limit : {"1000000", "1300000"}) {
        std::ofstream(dir / "big.png") << "old";
        const ProcessResult r = runShell("ulimit -v " + std::string(limit) + " && " + shellQuote(kExe) +
                                         " render --size 8192x8192 --msaa 0 --out " + shellQuote((dir / "big.png").string()));
        EXPECT_EQ(r.signal, 0) << limit << ": " << r.err;
        EXPECT_EQ(r.exitCode, 70) << limit << ": " << r.err;
        EXPECT_NE(r.err.find("out of memory"), std::string::npos) << limit << ": " << r.err;
        EXPECT_EQ(readFile(dir / "big.png"), "old");
        EXPECT_EQ(temporaries(), 0);
    }
#endif
}

// ---- injected failures -------------------------------------------------------------------------

// One writer run with the k-th write, fsync, close or rename failing (fault_inject.c). The run
// either fails (non-zero) with the old file byte for byte, or succeeds with exactly the bytes a
// run without faults writes; never a temporary left, never exit 0 with anything else.
// The write itself fails, over an existing file: a file-size limit of 1 KiB (ulimit -f counts
// 1024-byte blocks in dash and bash) with SIGXFSZ ignored, so that write() returns EFBIG instead
// of the signal killing the process. A 320x240 PNG is ~10 KiB: its first KiB is written, the
// next write fails. Written in place, the old file would now be the PNG's first KiB; atomically,
// only the temporary is cut short, and it is removed.
TEST_F(NothingLost, AFailingWriteKeepsTheOldFile) {
    const fs::path target = dir / "kept.png";
    const std::string old(300, 'o'); // under the limit: the test's own write is not cut short
    std::ofstream(target, std::ios::binary) << old;
    const ProcessResult r = runShell("trap '' XFSZ; ulimit -f 1 && MESA_SHADER_CACHE_DISABLE=true exec " +
                                     shellQuote(kExe) + " render --size 320x240 --no-ui --out " +
                                     shellQuote(target.string()));
    EXPECT_EQ(r.signal, 0) << r.err;
    EXPECT_EQ(r.exitCode, 73) << r.err;
    EXPECT_NE(r.err.find("kept.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("too large"), std::string::npos) << r.err; // strerror(EFBIG)
    EXPECT_EQ(readFile(target), old) << "the old file was written into";
    EXPECT_EQ(temporaries(), 0);
    // Without the limit the same command writes it (the failure above was the limit's).
    const ProcessResult ok = runProcess({kExe, "render", "--size", "320x240", "--no-ui", "--out", target.string()});
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_GT(fs::file_size(target), 1024u);
}

// InjectedFailuresNeverLoseTheOldFile: fault_injection_test.cpp (one test a writer, not serial).

} // namespace
