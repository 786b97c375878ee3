// OutputFile: what the user had is kept whatever happens; devices and FIFOs are written into,
// never replaced; links are followed; modes are kept; the umask is never changed under threads.
#include "scratch_dir.hpp"

#include "io/files.hpp"
#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <thread>
#include <vector>

namespace slerpviz::test {
namespace {

using OutputFileTest = ScratchDir;

mode_t modeOf(const std::string& p) {
    struct stat st {};
    ::lstat(p.c_str(), &st);
    return st.st_mode;
}

// The umask as the kernel has it, read without setting it (Linux 4.7+: "Umask:" in status).
int kernelUmask() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("Umask:", 0) == 0) return std::stoi(line.substr(6), nullptr, 8);
    return -1;
}

TEST_F(OutputFileTest, ReplacesOnlyOnCommitAndKeepsTheMode) {
    const std::string p = path("a.csv");
    put(p, "old");
    ::chmod(p.c_str(), 0640);
    {
        OutputFile f(p);
        ASSERT_TRUE(f.ok()) << f.error();
        EXPECT_FALSE(f.direct());
        EXPECT_TRUE(f.write("new "));
        EXPECT_TRUE(f.write(std::string(200000, 'x'))); // past the buffer
        EXPECT_EQ(read(p), "old") << "visible before commit";
        EXPECT_EQ(temporaries(), 1);
        EXPECT_EQ(f.commit(), "");
    }
    EXPECT_EQ(read(p), "new " + std::string(200000, 'x'));
    EXPECT_EQ(modeOf(p) & 07777, 0640u);
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFileTest, NotCommittedLeavesTheOldFileAndNoTemporary) {
    const std::string p = path("b.png");
    put(p, "precious");
    {
        OutputFile f(p);
        f.write("half a fi");
    } // destroyed without commit: a failure further up
    EXPECT_EQ(read(p), "precious");
    EXPECT_EQ(temporaries(), 0);
    OutputFile g(p);
    g.write("x");
    g.abandon();
    EXPECT_EQ(read(p), "precious");
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFileTest, ANewFileGetsTheUmasksMode) {
    const std::string p = path("new.txt");
    ASSERT_EQ(writeFileAtomic(p, "hello"), "");
    EXPECT_EQ(read(p), "hello");
    EXPECT_EQ(modeOf(p) & 07777, 0666u & ~processUmask());
}

TEST_F(OutputFileTest, ASymlinkIsFollowedNotReplaced) {
    std::filesystem::create_directories(dir / "real");
    const std::string target = path("real/data.json"), link = path("link.json");
    put(target, "old");
    ASSERT_EQ(::symlink("real/data.json", link.c_str()), 0);
    ASSERT_EQ(writeFileAtomic(link, "new"), "");
    EXPECT_TRUE(S_ISLNK(modeOf(link))) << "the link was replaced by a file";
    EXPECT_EQ(read(target), "new");
    // A dangling link: the file it names is created, as a shell's > would.
    ASSERT_EQ(::symlink("real/later.json", path("dangling").c_str()), 0);
    ASSERT_EQ(writeFileAtomic(path("dangling"), "made"), "");
    EXPECT_TRUE(S_ISLNK(modeOf(path("dangling"))));
    EXPECT_EQ(read(path("real/later.json")), "made");
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFileTest, AFifoIsWrittenIntoAndStaysAFifo) {
    const std::string fifo = path("pipe");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // No reader: an error at once, not a wait forever.
    OutputFile none(fifo);
    EXPECT_FALSE(none.ok());
    EXPECT_NE(none.error().find("no reader"), std::string::npos) << none.error();
    // A reader: the bytes arrive through it. The writer opens before the reader reads: a read of
    // a FIFO with no writer yet would be an end of file at once.
    std::string got;
    const int rfd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(rfd, 0);
    {
        OutputFile f(fifo);
        ASSERT_TRUE(f.ok()) << f.error();
        EXPECT_TRUE(f.direct());
        ::fcntl(rfd, F_SETFL, 0);
        std::thread reader([&] {
            char buf[4096];
            for (ssize_t n; (n = ::read(rfd, buf, sizeof buf)) > 0;) got.append(buf, size_t(n));
        });
        f.write(std::string(100000, 'y'));
        EXPECT_EQ(f.commit(), "");
        reader.join();
    }
    ::close(rfd);
    EXPECT_EQ(got, std::string(100000, 'y'));
    EXPECT_TRUE(S_ISFIFO(modeOf(fifo)));
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFileTest, DevNullStaysADevice) {
    // Written into, never renamed over (as root a rename would replace the device node).
    ASSERT_EQ(writeFileAtomic("/dev/null", "discarded"), "");
    EXPECT_TRUE(S_ISCHR(modeOf("/dev/null")));
}

TEST_F(OutputFileTest, ADirectoryIsAnErrorAndStays) {
    std::filesystem::create_directories(dir / "d");
    const std::string e = writeFileAtomic(path("d"), "x");
    EXPECT_NE(e.find("is a directory"), std::string::npos) << e;
    EXPECT_TRUE(std::filesystem::is_directory(dir / "d"));
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFileTest, TheUmaskIsNeverChangedWhileThreadsWrite) {
    const int before = kernelUmask();
    ASSERT_GE(before, 0);
    std::vector<std::thread> threads;
    std::atomic<int> changed{0};
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < 200; ++i) {
                const std::string p = (dir / std::to_string(t * 1000 + i)).string();
                if (writeFileAtomic(p, "x", false) != "") ++changed;
                if ((modeOf(p) & 07777) != (0666u & ~mode_t(before))) ++changed;
                if (kernelUmask() != before) ++changed;
            }
        });
    for (auto& th : threads) th.join();
    EXPECT_EQ(changed.load(), 0);
    EXPECT_EQ(kernelUmask(), before);
}

TEST_F(OutputFileTest, HardLinksKeepTheOldContent) {
    const std::string a = path("a"), b = path("b");
    put(a, "old");
    ASSERT_EQ(::link(a.c_str(), b.c_str()), 0);
    ASSERT_EQ(writeFileAtomic(a, "new"), "");
    EXPECT_EQ(read(a), "new");
    EXPECT_EQ(read(b), "old"); // as README says: the other name keeps the old inode
}

// The video's scratch file: a fresh regular file of ours, mode 0600, under a unique name made
// exclusively in $TMPDIR (planted names there cannot redirect it), removed when done; a relative
// TMPDIR is not used (it would land in the working folder).
TEST_F(OutputFileTest, ScratchFilesAreUniqueFreshAndRemoved) {
    const char* old = std::getenv("TMPDIR");
    const std::string saved = old ? old : "";
    ::setenv("TMPDIR", dir.c_str(), 1);
    std::string first, second;
    {
        ScratchFile a("slerpviz-video"), b("slerpviz-video");
        ASSERT_TRUE(a.ok()) << a.error();
        ASSERT_TRUE(b.ok()) << b.error();
        first = a.path();
        second = b.path();
        EXPECT_NE(first, second);
        EXPECT_EQ(first.rfind(path("slerpviz-video-"), 0), 0u) << first;
        struct stat st {};
        ASSERT_EQ(::lstat(first.c_str(), &st), 0);
        EXPECT_TRUE(S_ISREG(st.st_mode));
        EXPECT_EQ(st.st_mode & 07777, 0600u);
        EXPECT_EQ(st.st_size, 0);
        EXPECT_EQ(::write(a.descriptor(), "abc", 3), 3);
    }
    EXPECT_FALSE(std::filesystem::exists(first));
    EXPECT_FALSE(std::filesystem::exists(second));
    ::setenv("TMPDIR", "relative", 1);
    {
        ScratchFile c("slerpviz-video");
        ASSERT_TRUE(c.ok()) << c.error();
        EXPECT_EQ(c.path().rfind("/tmp/slerpviz-video-", 0), 0u) << c.path();
    }
    ::setenv("TMPDIR", path("no/such").c_str(), 1);
    ScratchFile d("slerpviz-video");
    EXPECT_FALSE(d.ok());
    EXPECT_NE(d.error().find("set TMPDIR to a writable folder"), std::string::npos) << d.error();
    if (old) ::setenv("TMPDIR", saved.c_str(), 1); else ::unsetenv("TMPDIR");
}

// An output named by our own descriptor shares its open file description: appending where it
// appends, and a read-only one is refused by name.
TEST_F(OutputFileTest, OurOwnDescriptorsAreWrittenThrough) {
    const std::string p = path("log.txt");
    put(p, "before\n");
    const int fd = ::open(p.c_str(), O_WRONLY | O_APPEND);
    ASSERT_GE(fd, 0);
    {
        OutputFile f("/proc/self/fd/" + std::to_string(fd));
        ASSERT_TRUE(f.ok()) << f.error();
        EXPECT_TRUE(f.direct());
        EXPECT_TRUE(f.write("after\n"));
        EXPECT_EQ(f.commit(), "");
    }
    ::close(fd);
    EXPECT_EQ(read(p), "before\nafter\n");
    EXPECT_EQ(temporaries(), 0);
    const int ro = ::open(p.c_str(), O_RDONLY);
    OutputFile r("/dev/fd/" + std::to_string(ro));
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error().find("open for reading only"), std::string::npos) << r.error();
    ::close(ro);
    const OutputTarget t = resolveOutputTarget("/dev/stdout");
    EXPECT_EQ(t.descriptor, 1);
}

} // namespace
} // namespace slerpviz::test
