// readInputFile and sameFile: only regular files of bounded size are read; FIFOs and devices are
// refused before a byte is read (no hang, no 2 GB read of /dev/zero).
#include "scratch_dir.hpp"

#include "io/files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>

namespace slerpviz::test {
namespace {

using InputFileTest = ScratchDir;

TEST_F(InputFileTest, ReadsARegularFileWhole) {
    put(path("a.json"), "{\"x\": 1}");
    const InputFile r = readInputFile(path("a.json"));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.bytes, "{\"x\": 1}");
    const InputFile empty = readInputFile(path("missing.json"));
    EXPECT_FALSE(empty.ok);
    EXPECT_EQ(empty.exitCode, 66);
    EXPECT_NE(empty.error.find("missing.json: cannot open"), std::string::npos) << empty.error;
}

TEST_F(InputFileTest, FifosAndDevicesAreRefusedAtOnce) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    const auto t0 = std::chrono::steady_clock::now();
    const InputFile f = readInputFile(path("fifo"));
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5)) << "waited for a writer";
    EXPECT_FALSE(f.ok);
    EXPECT_EQ(f.exitCode, 66);
    EXPECT_NE(f.error.find("is a FIFO, not a regular file"), std::string::npos) << f.error;
    for (const char* dev : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
        const InputFile d = readInputFile(dev);
        EXPECT_FALSE(d.ok) << dev;
        EXPECT_EQ(d.exitCode, 66);
        EXPECT_NE(d.error.find("is a character device"), std::string::npos) << d.error;
    }
    std::filesystem::create_directories(dir / "d");
    EXPECT_NE(readInputFile(path("d")).error.find("is a directory"), std::string::npos);
}

TEST_F(InputFileTest, FilesOverTheCapAreRefusedUnread) {
    put(path("big"), std::string(1000, 'a'));
    const InputFile r = readInputFile(path("big"), 999);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.exitCode, 65);
    EXPECT_NE(r.error.find("too large"), std::string::npos) << r.error;
    EXPECT_TRUE(readInputFile(path("big"), 1000).ok);
    // 64 MiB + 1 byte, sparse: refused by its size, nothing read.
    ASSERT_EQ(::truncate((put(path("sparse"), ""), path("sparse")).c_str(), off_t(kMaxInputBytes) + 1), 0);
    const InputFile s = readInputFile(path("sparse"));
    EXPECT_EQ(s.exitCode, 65);
}

TEST_F(InputFileTest, SameFileSeesThroughLinks) {
    put(path("a"), "x");
    put(path("b"), "x");
    ASSERT_EQ(::link(path("a").c_str(), path("hard").c_str()), 0);
    ASSERT_EQ(::symlink("a", path("soft").c_str()), 0);
    EXPECT_TRUE(sameFile(path("a"), path("hard")));
    EXPECT_TRUE(sameFile(path("a"), path("soft")));
    EXPECT_TRUE(sameFile(path("a"), (dir / "." / "a").string()));
    EXPECT_FALSE(sameFile(path("a"), path("b")));
    EXPECT_FALSE(sameFile(path("a"), path("missing")));
    const std::string e = outputClobbersInput(path("soft"), {"", path("a")});
    EXPECT_NE(e.find("is the input file"), std::string::npos) << e;
    EXPECT_EQ(outputClobbersInput(path("b"), {path("a")}), "");
    EXPECT_EQ(outputClobbersInput("-", {path("a")}), "");
}

} // namespace
} // namespace slerpviz::test
