// The installed program on its own: the build folder installed into a temporary prefix, the
// prefix moved, and the copy run from another folder with SLERPVIZ_* unset. It must find its data
// where it is now, and only there: with a file of its own removed it fails naming that file,
// although the source tree still has it. And the Debian package: its files and its Depends.
// Label install.
#include "run_process.hpp"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace slerpviz::test {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Image {
    int w = 0, h = 0, colours = 0;
};

// Decoded whole by stb_image: a file that is not a valid PNG has w == 0.
Image readImage(const fs::path& p) {
    Image img;
    int n = 0;
    unsigned char* px = stbi_load(p.string().c_str(), &img.w, &img.h, &n, 3);
    if (!px) return {};
    std::set<unsigned> seen;
    for (size_t i = 0; i < size_t(img.w) * size_t(img.h) * 3; i += 3)
        seen.insert(unsigned(px[i]) << 16 | unsigned(px[i + 1]) << 8 | px[i + 2]);
    stbi_image_free(px);
    img.colours = int(seen.size());
    return img;
}

bool inside(const fs::path& path, const fs::path& dir) {
    const fs::path rel = fs::weakly_canonical(path).lexically_relative(fs::weakly_canonical(dir));
    return !rel.empty() && *rel.begin() != "..";
}

// A fresh folder outside the build and source trees, removed afterwards.
class Scratch : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "slerpviz_install_XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
        root = tmpl;
        ASSERT_FALSE(inside(root, SLERPVIZ_BUILD_DIR) || inside(root, SLERPVIZ_SOURCE_DIR)) << root;
        fs::create_directories(root / "work");
    }
    void TearDown() override { fs::remove_all(root); }
    // cmd through /bin/sh in root/work, with none of the program's own variables set.
    ProcessResult run(const std::string& cmd) {
        return runShell("cd " + shellQuote((root / "work").string()) +
                        " && env -u SLERPVIZ_SHADER_DIR -u SLERPVIZ_ASSET_DIR -u SLERPVIZ_FONT " +
                        cmd);
    }
    fs::path root;
};

class InstalledCopy : public Scratch {
protected:
    void SetUp() override {
        Scratch::SetUp();
        const ProcessResult r = runProcess({SLERPVIZ_CMAKE, "--install", SLERPVIZ_BUILD_DIR,
                                            "--prefix", (root / "staged").string()});
        ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
        fs::rename(root / "staged", root / "moved"); // the prefix it was installed to is gone
        prefix = root / "moved";
        exe = shellQuote((prefix / "bin/slerpviz").string());
    }
    fs::path prefix;
    std::string exe;
};

TEST_F(InstalledCopy, PutsEachFileWhereGnuInstallDirsSays) {
    for (const char* f :
         {"bin/slerpviz", "share/slerpviz/shaders/mesh.vert", "share/slerpviz/shaders/imgui.frag",
          "share/slerpviz/airplane.obj", "share/slerpviz/airplane.mtl",
          "share/slerpviz/lessons/default.json", "share/slerpviz/lessons/lecture.json",
          "share/slerpviz/schema/scene.schema.json", "share/slerpviz/schema/deck.schema.json",
          "share/applications/slerpviz.desktop", "share/icons/hicolor/scalable/apps/slerpviz.svg",
          "share/icons/hicolor/256x256/apps/slerpviz.png", "share/man/man1/slerpviz.1.gz",
          "share/doc/slerpviz/README.md"})
        EXPECT_TRUE(fs::is_regular_file(prefix / f)) << f;
    const std::string desktop = readText(prefix / "share/applications/slerpviz.desktop");
    EXPECT_NE(desktop.find("\nExec=slerpviz\n"), std::string::npos) << desktop;
    EXPECT_NE(desktop.find("\nIcon=slerpviz\n"), std::string::npos) << desktop;
    const Image icon = readImage(prefix / "share/icons/hicolor/256x256/apps/slerpviz.png");
    EXPECT_EQ(icon.w, 256);
    EXPECT_EQ(icon.h, 256);
    // The man page is the program's help: every command has its section, with its flags.
    const ProcessResult man =
        run("gzip -dc " + shellQuote((prefix / "share/man/man1/slerpviz.1.gz").string()));
    ASSERT_EQ(man.exitCode, 0) << man.err;
    EXPECT_EQ(man.out.rfind(".TH SLERPVIZ 1", 0), 0u) << man.out.substr(0, 200);
    for (const char* s : {".SS window", ".SS render", ".SS sample", ".SS report", "\\-\\-steps",
                          "\\-\\-out", ".SH SYNOPSIS", ".SH DESCRIPTION", ".SH EXIT STATUS"})
        EXPECT_NE(man.out.find(s), std::string::npos) << s;
    // EXIT STATUS is README's table: every code there, 73 with its "also" row joined.
    for (const char* code : {"\n.B 0\n", "\n.B 64\n", "\n.B 65\n", "\n.B 66\n", "\n.B 69\n",
                             "\n.B 70\n", "\n.B 73\n"})
        EXPECT_NE(man.out.find(code), std::string::npos) << "exit code" << code;
    // The SYNOPSIS is one command a line, each within 80 columns as man(1) sets it (indented by
    // 7): the help's overview, which it was before, ran to 93 and was folded mid-word.
    const size_t syn = man.out.find("\n.SH SYNOPSIS\n"), desc = man.out.find("\n.SH DESCRIPTION\n");
    ASSERT_NE(syn, std::string::npos);
    ASSERT_NE(desc, std::string::npos);
    std::istringstream lines(man.out.substr(syn + 14, desc - syn - 14));
    int commandLines = 0;
    for (std::string l; std::getline(lines, l);) {
        if (l == ".br") continue;
        if (l.rfind(".B ", 0) == 0) l = l.substr(3);
        for (size_t at; (at = l.find("\\-")) != std::string::npos;) l.erase(at, 1); // roff's \- is -
        EXPECT_EQ(l.rfind("slerpviz", 0), 0u) << "not one command a line: " << l;
        EXPECT_LE(7 + l.size(), 80u) << l;
        ++commandLines;
    }
    EXPECT_GE(commandLines, 5); // window, render, sample, report, help, --version
}

// No path of the build machine is compiled into the program: an executable that was never
// installed finds the source tree through its build folder's marker (src/io/data_dir.hpp), so
// the installed copy holds neither the source nor the build folder's name (it held both).
TEST_F(InstalledCopy, HoldsNoPathOfTheBuildMachine) {
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
    // Debug information (-g) and UBSan's source locations name the source files by design; the
    // Release build (test.sh's step 1, and the package) is the one checked.
    GTEST_SKIP() << "a Debug or sanitizer build names its sources in its debug information";
#endif
    const fs::path program = prefix / "bin/slerpviz";
    const std::string bytes = readText(program);
    ASSERT_GT(bytes.size(), 100000u) << program;
    for (const std::string& path : {std::string(SLERPVIZ_SOURCE_DIR), std::string(SLERPVIZ_BUILD_DIR)})
        EXPECT_EQ(bytes.find(path), std::string::npos) << path << " is inside " << program;
}

TEST_F(InstalledCopy, RendersFromTheMovedPrefix) {
    const ProcessResult r = run(exe + " render --size 320x240 --out plain.png");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image img = readImage(root / "work/plain.png");
    EXPECT_EQ(img.w, 320);
    EXPECT_EQ(img.h, 240);
    EXPECT_GT(img.colours, 200) << "the image is (nearly) uniform: nothing was drawn";
    // An installed lesson, opened by its installed path.
    const ProcessResult lesson =
        run(exe + " render --size 320x240 --out lesson.png --scene " +
            shellQuote((prefix / "share/slerpviz/lessons/default.json").string()));
    ASSERT_EQ(lesson.exitCode, 0) << lesson.err;
    EXPECT_EQ(readImage(root / "work/lesson.png").w, 320);
}

// The source tree holds these files too: a copy that fell back to it would not fail.
TEST_F(InstalledCopy, ReadsItsOwnDataAndNothingElse) {
    fs::rename(prefix / "share/slerpviz/airplane.obj", root / "airplane.obj");
    ProcessResult r = run(exe + " render --size 64x48 --out a.png");
    EXPECT_EQ(r.exitCode, 66) << r.err;
    EXPECT_NE(r.err.find((prefix / "share/slerpviz/airplane.obj").string()), std::string::npos)
        << r.err;
    fs::rename(root / "airplane.obj", prefix / "share/slerpviz/airplane.obj");

    fs::remove(prefix / "share/slerpviz/shaders/mesh.vert");
    r = run(exe + " render --size 64x48 --out a.png");
    EXPECT_EQ(r.exitCode, 70) << r.err;
    EXPECT_NE(r.err.find("cannot read shader file: " +
                         (prefix / "share/slerpviz/shaders/mesh.vert").string()),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(root / "work/a.png"));
}

TEST_F(InstalledCopy, SamplesFromTheMovedPrefix) {
    const ProcessResult r = run(exe + " sample --steps 4 --method slerp --method lerp --out -");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream rows(r.out);
    std::string line;
    int n = 0;
    std::getline(rows, line);
    EXPECT_EQ(line.rfind("h,method,", 0), 0u) << line;
    while (std::getline(rows, line))
        n += !line.empty();
    EXPECT_EQ(n, 10); // 5 values of h, two methods
}

TEST_F(InstalledCopy, OpensTheWindowUnderXvfb) {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
        const char* ci = std::getenv("CI");
        if (ci && std::string(ci) == "true") FAIL() << "xvfb-run is missing on CI";
        GTEST_SKIP() << "xvfb-run is not installed";
    }
    const ProcessResult r =
        run("XDG_CONFIG_HOME=" + shellQuote((root / "config").string()) + " xvfb-run -a -f " +
            shellQuote((root / "Xauthority").string()) + " -s '-screen 0 1280x800x24' " + exe +
            " --frames 3 --size 640x480 --screenshot shot.png");
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const Image img = readImage(root / "work/shot.png");
    EXPECT_EQ(img.w, 640);
    EXPECT_EQ(img.h, 480);
    EXPECT_GT(img.colours, 200);
}

// `cpack -G DEB` of the build folder, written outside it.
class Package : public Scratch {};

TEST_F(Package, TheDebHoldsTheProgramItsDataAndItsDependencies) {
    const ProcessResult pack =
        runProcess({SLERPVIZ_CPACK, "-G", "DEB", "--config",
                    std::string(SLERPVIZ_BUILD_DIR) + "/CPackConfig.cmake", "-B", root.string()});
    ASSERT_EQ(pack.exitCode, 0) << pack.out << pack.err;
    fs::path deb; // slerpviz_VERSION_ARCH.deb, the one package written
    for (const auto& e : fs::directory_iterator(root))
        if (e.path().extension() == ".deb") {
            EXPECT_TRUE(deb.empty()) << "a second package: " << e.path();
            deb = e.path();
        }
    ASSERT_FALSE(deb.empty()) << pack.out;
    EXPECT_EQ(deb.filename().string().rfind("slerpviz_" SLERPVIZ_VERSION "_", 0), 0u) << deb;

    const std::string quotedDeb = shellQuote(deb.string());
    const ProcessResult list = run("dpkg-deb -c " + quotedDeb);
    ASSERT_EQ(list.exitCode, 0) << list.err;
    for (const char* f :
         {"./usr/bin/slerpviz", "./usr/share/slerpviz/shaders/mesh.vert",
          "./usr/share/slerpviz/lessons/default.json", "./usr/share/slerpviz/airplane.obj",
          "./usr/share/slerpviz/schema/scene.schema.json",
          "./usr/share/applications/slerpviz.desktop",
          "./usr/share/icons/hicolor/scalable/apps/slerpviz.svg",
          "./usr/share/icons/hicolor/256x256/apps/slerpviz.png",
          "./usr/share/man/man1/slerpviz.1.gz"})
        EXPECT_NE(list.out.find(std::string(f) + "\n"), std::string::npos)
            << f << " is not in the package";

    auto field = [&](const char* name) { return run("dpkg-deb -f " + quotedDeb + " " + name).out; };
    EXPECT_EQ(field("Package"), "slerpviz\n");
    EXPECT_EQ(field("Version"), SLERPVIZ_VERSION "\n");
    const std::string depends = field("Depends");
    // dpkg-shlibdeps' part (what the executable links) and ours (what it opens or reads).
    for (const char* d :
         {"libc6", "libglfw3", "libfontconfig1", "libegl1", "libgl1-mesa-dri", "fonts-dejavu-core"})
        EXPECT_NE(depends.find(d), std::string::npos) << d << " missing from Depends: " << depends;

    // Debian's own files: copyright and the changelog, compressed.
    for (const char* f : {"./usr/share/doc/slerpviz/copyright", "./usr/share/doc/slerpviz/changelog.gz"})
        EXPECT_NE(list.out.find(std::string(f) + "\n"), std::string::npos) << f << " is not in the package";
    // A maintainer with an address (cmake/debian/changelog's newest entry names it).
    const std::string maintainer = field("Maintainer");
    EXPECT_NE(maintainer.find('<'), std::string::npos) << maintainer;
    EXPECT_NE(maintainer.find("@"), std::string::npos) << maintainer;

    // lintian, Debian's package checker, finds no error and no warning (it found 3 errors and a
    // warning before: no copyright, no changelog, a contact without an address, a long line).
    // Where lintian is not installed the check is skipped, except on CI (test.sh installs it).
    if (run("lintian --version >/dev/null 2>&1").exitCode == 0) { // run() execs through env: no shell builtins
        const ProcessResult lint = run("lintian --fail-on error,warning --no-tag-display-limit " + quotedDeb + " 2>&1");
        EXPECT_EQ(lint.exitCode, 0) << "lintian:\n" << lint.out;
        EXPECT_EQ(lint.out.find("E: "), std::string::npos) << lint.out;
        EXPECT_EQ(lint.out.find("W: "), std::string::npos) << lint.out;
    } else {
        const char* ci = std::getenv("CI");
        EXPECT_FALSE(ci && std::string(ci) == "true") << "lintian is missing on CI";
        std::printf("lintian is not installed: the package's lintian check was not made\n");
    }

    // The packaged executable, unpacked anywhere, draws with the package's data.
    const ProcessResult x =
        run("dpkg-deb -x " + quotedDeb + " " + shellQuote((root / "unpacked").string()));
    ASSERT_EQ(x.exitCode, 0) << x.err;
    const ProcessResult r = run(shellQuote((root / "unpacked/usr/bin/slerpviz").string()) +
                                " render --size 160x120 --out deb.png");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readImage(root / "work/deb.png").w, 160);
}

} // namespace
} // namespace slerpviz::test
