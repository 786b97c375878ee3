// Streams, links and signals against the real executable: an output named as one of the process's
// own streams (/dev/stdout, /dev/stderr, /proc/self/fd/N) is written through it and never
// renamed over what it points at; links planted in sticky folders and link loops are refused;
// a closed reader and the file size limit are write errors (73) that leave nothing behind; every
// file read goes through the one bounded reader (shaders too), and a "regular" file that blocks
// (/proc/kmsg) is refused at once.
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using slerpviz::test::ProcessResult;
using slerpviz::test::runProcess;
using slerpviz::test::runShell;
using slerpviz::test::shellQuote;

namespace {

const std::string kExe = SLERPVIZ_EXE;
const std::string kCsvHeader = "h,";

std::string readFile(const fs::path& p) { return slerpviz::test::readWholeFile(p.string()); }
using slerpviz::test::onCi;

ino_t inodeOf(const fs::path& p) {
    struct stat st {};
    ::lstat(p.c_str(), &st);
    return st.st_ino;
}

class StreamsAndLinks : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("slerpviz_streams_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir);
    }
    // bash, for pipefail and `ulimit`; E is the executable, D the test's folder.
    ProcessResult bash(const std::string& script) {
        return runShell("bash -c " + shellQuote("set -o pipefail; E=" + shellQuote(kExe) +
                                                "; D=" + shellQuote(dir.string()) + "; " + script));
    }
    int temporaries() const {
        int n = 0;
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
        return n;
    }
    fs::path dir;
};

// `sample --out /dev/stdout >> all.csv` appends: the earlier lines stay, the file is the same
// inode (not replaced), as `sample --out - >> all.csv` would do. Before, the link's text was
// followed and all.csv renamed over.
TEST_F(StreamsAndLinks, StdoutAppendingKeepsTheEarlierLines) {
    std::ofstream(dir / "all.csv") << "earlier line\n";
    const ino_t before = inodeOf(dir / "all.csv");
    const ProcessResult r = bash("$E sample --steps 4 --out /dev/stdout >> $D/all.csv");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string all = readFile(dir / "all.csv");
    EXPECT_EQ(all.rfind("earlier line\n" + kCsvHeader, 0), 0u) << all.substr(0, 200);
    EXPECT_EQ(inodeOf(dir / "all.csv"), before) << "the file was replaced, not appended to";
    // The same bytes as "-" gives.
    const ProcessResult dash = runProcess({kExe, "sample", "--steps", "4", "--out", "-"});
    EXPECT_EQ(all, "earlier line\n" + dash.out);
    EXPECT_EQ(temporaries(), 0);
}

// The report through /dev/stderr into an appended log; /proc/self/fd/N and /dev/fd/N alike.
TEST_F(StreamsAndLinks, StderrAndNumberedDescriptorsAreWrittenThrough) {
    std::ofstream(dir / "log.txt") << "log start\n";
    std::ofstream(dir / "three.csv") << "three\n";
    std::ofstream(dir / "four.csv") << "four\n";
    const ProcessResult r =
        bash("$E report --out /dev/stderr 2>>$D/log.txt && $E sample --steps 2 --out "
             "/proc/self/fd/3 3>>$D/three.csv && $E sample --steps 2 --out /dev/fd/4 4>>$D/four.csv");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string log = readFile(dir / "log.txt");
    EXPECT_EQ(log.rfind("log start\n", 0), 0u) << log.substr(0, 200);
    EXPECT_GT(log.size(), 100u) << "the report is missing: " << log;
    EXPECT_EQ(readFile(dir / "three.csv").rfind("three\n" + kCsvHeader, 0), 0u);
    EXPECT_EQ(readFile(dir / "four.csv").rfind("four\n" + kCsvHeader, 0), 0u);
    EXPECT_EQ(temporaries(), 0);
}

// Into a pipe: written (it failed with 73, "cannot create a temporary file beside it"), for a
// CSV and for a PNG; and a descriptor that is not open is a clear 73.
TEST_F(StreamsAndLinks, StdoutIntoAPipe) {
    const ProcessResult csv = bash("$E sample --steps 3 --out /dev/stdout | cat > $D/got.csv");
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_EQ(readFile(dir / "got.csv").rfind(kCsvHeader, 0), 0u);
    const ProcessResult png =
        bash("$E render --size 64x48 --no-ui --out /dev/stdout | cat > $D/got.png");
    ASSERT_EQ(png.exitCode, 0) << png.err;
    EXPECT_EQ(readFile(dir / "got.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
    const ProcessResult closed = bash("$E sample --out /proc/self/fd/7 7>&-");
    EXPECT_EQ(closed.exitCode, 73) << closed.err;
    EXPECT_NE(closed.err.find("descriptor 7 is not open"), std::string::npos) << closed.err;
}

// a.csv -> b.csv -> a.csv: refused with 73 (it was replaced by a regular file, exit 0); both
// links stay links.
TEST_F(StreamsAndLinks, ALinkLoopIsRefused) {
    fs::create_symlink("b.csv", dir / "a.csv");
    fs::create_symlink("a.csv", dir / "b.csv");
    const ProcessResult r =
        runProcess({kExe, "sample", "--steps", "2", "--out", (dir / "a.csv").string()});
    EXPECT_EQ(r.exitCode, 73) << r.err;
    EXPECT_NE(r.err.find("too many levels of symbolic links"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "a.csv"));
    EXPECT_TRUE(fs::is_symlink(dir / "b.csv"));
    EXPECT_EQ(temporaries(), 0);
}

// The kernel's fs.protected_symlinks rule, kept though links are followed in user space: in a
// sticky world-writable folder (as /tmp), a link owned by another user that is not the folder's
// owner is not followed (root's render replaced a root-owned file through one). Links owned by
// the writer, or by the folder's owner, are followed as before.
TEST_F(StreamsAndLinks, LinksPlantedInStickyFoldersAreNotFollowed) {
    if (::geteuid() != 0) {
        if (onCi()) FAIL() << "CI runs as root: it must be able to chown a link";
        GTEST_SKIP() << "making a link owned by another user needs root";
    }
    const uid_t nobody = 65534;
    const fs::path sticky = dir / "tmp";
    fs::create_directories(sticky);
    ::chmod(sticky.c_str(), 01777);
    std::ofstream(dir / "victim.csv") << "root's file\n";
    const fs::path planted = sticky / "planted.csv";
    fs::create_symlink(dir / "victim.csv", planted);
    ASSERT_EQ(::lchown(planted.c_str(), nobody, nobody), 0);
    for (const char* cmd : {"sample", "report"}) {
        const ProcessResult r = runProcess({kExe, cmd, "--out", planted.string()});
        EXPECT_EQ(r.exitCode, 73) << cmd << ": " << r.err;
        EXPECT_NE(r.err.find("fs.protected_symlinks"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("uid 65534"), std::string::npos) << r.err;
    }
    fs::create_symlink(dir / "victim.csv", sticky / "planted.png");
    ASSERT_EQ(::lchown((sticky / "planted.png").c_str(), nobody, nobody), 0);
    const ProcessResult png = runProcess({kExe, "render", "--size", "64x48", "--no-ui", "--out",
                                          (sticky / "planted.png").string()});
    EXPECT_EQ(png.exitCode, 73) << png.err;
    EXPECT_EQ(readFile(dir / "victim.csv"), "root's file\n") << "followed the planted link";
    EXPECT_TRUE(fs::is_symlink(planted));

    // The writer's own link in the same folder: followed, the target replaced.
    const fs::path own = sticky / "own.csv";
    fs::create_symlink(dir / "victim.csv", own);
    ASSERT_EQ(runProcess({kExe, "sample", "--steps", "2", "--out", own.string()}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "victim.csv").rfind(kCsvHeader, 0), 0u);
    // A link of the folder's owner: followed too (the kernel's rule allows it).
    std::ofstream(dir / "victim.csv") << "again\n";
    ASSERT_EQ(::chown(sticky.c_str(), nobody, nobody), 0);
    ASSERT_EQ(runProcess({kExe, "sample", "--steps", "2", "--out", planted.string()}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "victim.csv").rfind(kCsvHeader, 0), 0u);
    EXPECT_EQ(temporaries(), 0);
}

// A reader that quits mid-stream, and the file size limit: 73 with a message that says which,
// no temporary left, the old file kept (they died of SIGPIPE / SIGXFSZ, silently, leaving the
// temporary).
TEST_F(StreamsAndLinks, AClosedReaderAndTheFileSizeLimitAreWriteErrors) {
    const ProcessResult pipe =
        bash("$E sample --steps 1000000 --out - | head -c 10 > /dev/null; echo rc=${PIPESTATUS[0]}");
    EXPECT_NE(pipe.out.find("rc=73"), std::string::npos) << pipe.out << pipe.err;
    EXPECT_NE(pipe.err.find("the reading end was closed"), std::string::npos) << pipe.err;

    std::ofstream(dir / "big.csv") << "old\n";
    const ProcessResult big =
        bash("ulimit -f 64; $E sample --steps 200000 --out $D/big.csv; echo rc=$?");
    EXPECT_NE(big.out.find("rc=73"), std::string::npos) << big.out << big.err;
    EXPECT_NE(big.err.find("over the file size limit"), std::string::npos) << big.err;
    EXPECT_EQ(readFile(dir / "big.csv"), "old\n");
    EXPECT_EQ(temporaries(), 0);
}

// Shaders come through the bounded reader: a FIFO among them is 70 at once (std::ifstream waited
// for a writer forever), /dev/zero is refused before a byte is read (it read until memory ran out).
TEST_F(StreamsAndLinks, ShaderFilesAreReadBounded) {
    const fs::path shaders = dir / "shaders";
    fs::copy(SLERPVIZ_SHADER_SRC, shaders);
    fs::remove(shaders / "mesh.frag");
    ASSERT_EQ(::mkfifo((shaders / "mesh.frag").c_str(), 0600), 0);
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessResult fifo =
        runProcess({kExe, "render", "--size", "64x48", "--out", (dir / "a.png").string()},
                   {"SLERPVIZ_SHADER_DIR=" + shaders.string()});
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(120));
    EXPECT_EQ(fifo.exitCode, 70) << fifo.err;
    EXPECT_NE(fifo.err.find("is a FIFO, not a regular file"), std::string::npos) << fifo.err;
    fs::remove(shaders / "mesh.frag");
    fs::create_symlink("/dev/zero", shaders / "mesh.frag");
    const ProcessResult zero =
        runProcess({kExe, "render", "--size", "64x48", "--out", (dir / "a.png").string()},
                   {"SLERPVIZ_SHADER_DIR=" + shaders.string()});
    EXPECT_EQ(zero.exitCode, 70) << zero.err;
    EXPECT_NE(zero.err.find("is a character device"), std::string::npos) << zero.err;
    EXPECT_FALSE(fs::exists(dir / "a.png"));
}

} // namespace
