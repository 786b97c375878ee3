// `slerpviz sample` run as a process: CSV shape and values (against formulas computed here, not
// with the core), standard output, exit codes a script tests, and the notice on stderr.
#include "run_process.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

struct Result {
    int code = -1;
    std::string out, err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs `slerpviz sample <args>` through the shell (arguments are quoted by the caller).
Result sample(const std::string& args) {
    const slerpviz::test::ProcessResult p = slerpviz::test::runShell(slerpviz::test::shellQuote(SLERPVIZ_EXE) + " sample " + args);
    return {p.exitCode, p.out, p.err};
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    return out;
}

const char* kHeader = "h,method,w,x,y,z,angle_from_p,omega";

TEST(SampleCommand, HeaderAndOneRowPerMethodAndStep) {
    const Result r = sample("--method slerp --method nlerp --method lerp --steps 10 --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto ls = lines(r.out);
    ASSERT_EQ(ls.size(), 1u + 3u * 11u);
    EXPECT_EQ(ls[0], kHeader);
    EXPECT_EQ(fields(ls[1])[1], "slerp");
    EXPECT_EQ(fields(ls[12])[1], "nlerp");
    EXPECT_EQ(fields(ls[23])[1], "lerp");
    for (size_t i = 1; i < ls.size(); ++i) EXPECT_EQ(fields(ls[i]).size(), 8u) << ls[i];
    // The default scene's methods (slerp, nlerp), default steps 100.
    const Result d = sample("--out -");
    ASSERT_EQ(d.code, 0) << d.err;
    EXPECT_EQ(lines(d.out).size(), 1u + 2u * 101u);
    EXPECT_EQ(fields(lines(d.out)[102])[1], "nlerp");
    EXPECT_TRUE(d.err.empty()) << d.err;
}

// p = identity, q = 90 deg about z (the defaults, also given explicitly): by hand, SLERP at h is
// (cos(h pi/4), 0, 0, sin(h pi/4)), angle h pi/2, omega pi/2; NLERP at h is ((1-h) + h c, 0, 0, h s)
// normalised (c = s = cos 45 deg), omega 2 sin(Omega) / ((1-h)^2 + 2h(1-h)c + h^2), Omega = pi/4.
TEST(SampleCommand, RowsMatchAnIndependentComputation) {
    const Result r = sample("--p 1,0,0,0 --q 0,0,1@90 --method slerp --method nlerp --steps 4 --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto ls = lines(r.out);
    ASSERT_EQ(ls.size(), 11u);
    const double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
    for (int i = 0; i <= 4; ++i) {
        const double h = i / 4.0;
        auto f = fields(ls[size_t(1 + i)]);
        ASSERT_EQ(f[1], "slerp");
        EXPECT_NEAR(std::stod(f[0]), h, 1e-12);
        EXPECT_NEAR(std::stod(f[2]), std::cos(h * M_PI / 4), 1e-11);
        EXPECT_NEAR(std::stod(f[3]), 0.0, 1e-11);
        EXPECT_NEAR(std::stod(f[4]), 0.0, 1e-11);
        EXPECT_NEAR(std::stod(f[5]), std::sin(h * M_PI / 4), 1e-11);
        EXPECT_NEAR(std::stod(f[6]), h * M_PI / 2, 1e-11);
        EXPECT_NEAR(std::stod(f[7]), M_PI / 2, 1e-8);
        f = fields(ls[size_t(6 + i)]);
        ASSERT_EQ(f[1], "nlerp");
        const double w = (1 - h) + h * c, z = h * s, n = std::hypot(w, z);
        EXPECT_NEAR(std::stod(f[2]), w / n, 1e-11);
        EXPECT_NEAR(std::stod(f[5]), z / n, 1e-11);
        EXPECT_NEAR(std::stod(f[6]), 2 * std::atan2(z / n, w / n), 1e-11);
        const double omega = 2 * s / ((1 - h) * (1 - h) + 2 * h * (1 - h) * c + h * h);
        EXPECT_NEAR(std::stod(f[7]), omega, 1e-7 * omega);
    }
}

// An axis with three different components, so that every column is its own number (about z
// alone x and y are 0 and two swapped columns would pass): q = 90 deg about u = (1, 2, 3)/sqrt 14,
// p = identity; SLERP at h is (cos(h pi/4), u sin(h pi/4)), by hand.
TEST(SampleCommand, EveryColumnIsItsOwnComponent) {
    const Result r = sample("--p 1,0,0,0 --q 1,2,3@90 --method slerp --steps 4 --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto ls = lines(r.out);
    ASSERT_EQ(ls.size(), 6u);
    ASSERT_EQ(ls[0], kHeader);
    const double n = std::sqrt(14.0);
    for (int i = 0; i <= 4; ++i) {
        const double h = i / 4.0, sn = std::sin(h * M_PI / 4);
        const auto f = fields(ls[size_t(1 + i)]);
        ASSERT_EQ(f.size(), 8u) << ls[size_t(1 + i)];
        EXPECT_NEAR(std::stod(f[2]), std::cos(h * M_PI / 4), 1e-11) << "w, h " << h;
        EXPECT_NEAR(std::stod(f[3]), 1 / n * sn, 1e-11) << "x, h " << h;
        EXPECT_NEAR(std::stod(f[4]), 2 / n * sn, 1e-11) << "y, h " << h;
        EXPECT_NEAR(std::stod(f[5]), 3 / n * sn, 1e-11) << "z, h " << h;
        EXPECT_NEAR(std::stod(f[6]), h * M_PI / 2, 1e-11);
    }
}

// A method named many times is one curve: 5,000 --method slerp give 11 rows, not 55,000, and the
// order of first mention is kept.
TEST(SampleCommand, RepeatedMethodsAreOneCurve) {
    std::string args = "--steps 10 --out -";
    for (int i = 0; i < 5000; ++i) args += " --method slerp";
    args += " --method lerp --method slerp";
    const Result r = sample(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 1u + 2u * 11u);
    EXPECT_NE(rows[1].find(",slerp,"), std::string::npos);
    EXPECT_NE(rows[12].find(",lerp,"), std::string::npos);
}

// 1.8 million rows (200,000 steps of nine methods, a 185 MB file) stream to the file under a 100 MB
// address-space limit, every row there: the old writer held the whole file as one string and
// stopped mid-number. (`sample --steps 10` runs within 30 MB: measured with ulimit -v. A million
// steps, 690 MB, proved the same in five times the time and timed out at load 13.)
TEST(SampleCommand, ManyRowsStreamUnderAMemoryLimit) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "ASan reserves terabytes of address space: ulimit -v cannot apply";
#else
    char tmpl[] = "/tmp/slerpviz_big_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    const std::string out = std::string(tmpl) + "/big.csv";
    std::string methods;
    for (const char* m : {"lerp", "nlerp", "slerp", "euler", "form1", "form2", "form3", "form4", "form5"})
        methods += std::string(" --method ") + m;
    const slerpviz::test::ProcessResult p = slerpviz::test::runShell(
        "ulimit -v 100000 && " + slerpviz::test::shellQuote(SLERPVIZ_EXE) + " sample --steps 200000" + methods +
        " --out " + out + " && wc -l < " + out + " && tail -c 1 " + out + " | od -An -c");
    std::remove(out.c_str());
    ::rmdir(tmpl);
    ASSERT_EQ(p.exitCode, 0) << p.err;
    EXPECT_NE(p.out.find("1800010\n"), std::string::npos) << p.out; // header + 9 x 200,001 rows
    EXPECT_NE(p.out.find("\\n"), std::string::npos) << "the file does not end with a whole row: " << p.out;
#endif
}

// The front door: --version everywhere, --help lists the commands a line each, help COMMAND
// gives that command's flags, and messages name only documented commands.
TEST(CommandLine, VersionHelpAndCommands) {
    using slerpviz::test::runProcess;
    for (const std::vector<std::string>& args : {std::vector<std::string>{"--version"}, {"sample", "--version"},
                                                 {"render", "--version"}, {"report", "--version"}, {"window", "--version"}}) {
        std::vector<std::string> argv{SLERPVIZ_EXE};
        argv.insert(argv.end(), args.begin(), args.end());
        const auto r = runProcess(argv);
        EXPECT_EQ(r.exitCode, 0) << args[0] << r.err;
        EXPECT_EQ(r.out.rfind("slerpviz ", 0), 0u) << r.out;
        EXPECT_NE(r.out.find('.'), std::string::npos) << "a version number: " << r.out;
    }
    const auto help = runProcess({SLERPVIZ_EXE, "--help"});
    EXPECT_EQ(help.exitCode, 0);
    for (const char* cmd : {"[window]", "render", "sample", "report", "help"})
        EXPECT_NE(help.out.find(std::string("slerpviz ") + cmd), std::string::npos) << cmd << "\n" << help.out;
    const auto sampleHelp = runProcess({SLERPVIZ_EXE, "help", "sample"});
    EXPECT_EQ(sampleHelp.exitCode, 0);
    EXPECT_NE(sampleHelp.out.find("--steps"), std::string::npos) << sampleHelp.out;
    EXPECT_EQ(sampleHelp.out, runProcess({SLERPVIZ_EXE, "sample", "--help"}).out);
#if SLERPVIZ_TEST_WITH_GL // a core-only build's window only says it has none (exit 69)
    EXPECT_NE(runProcess({SLERPVIZ_EXE, "help", "window"}).out.find("--screenshot"), std::string::npos);
#else
    EXPECT_EQ(runProcess({SLERPVIZ_EXE, "help", "window"}).exitCode, 69);
#endif
    const auto bad = runProcess({SLERPVIZ_EXE, "help", "bogus"});
    EXPECT_EQ(bad.exitCode, 64);
    EXPECT_NE(bad.err.find("unknown command 'bogus'"), std::string::npos) << bad.err;
}

TEST(SampleCommand, OutFileHasTheSameContentAsStdout) {
    const std::string path = ::testing::TempDir() + "slerpviz-cli-" + std::to_string(getpid()) + ".csv";
    const Result f = sample("--method form5 --steps 7 --out '" + path + "'");
    ASSERT_EQ(f.code, 0) << f.err;
    EXPECT_TRUE(f.out.empty());
    const Result o = sample("--method form5 --steps 7 --out -");
    EXPECT_EQ(slurp(path), o.out);
    std::remove(path.c_str());
}

TEST(SampleCommand, NormalisationNoteOnStderr) {
    const Result r = sample("--p 2,0,0,0 --method slerp --steps 1 --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("note: --p quaternion had norm 2 and was normalised"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.out).size(), 3u);
}

struct Failure {
    const char* args;
    int code;
    const char* message; // substring of stderr
};

// The forms students write (README's "Rotations as text") reach the CSV: h = 0 is p and h = 1 is
// q, each written w,x,y,z whatever form was typed (values worked out here, not by the core).
TEST(SampleCommand, RotationFormsAsStudentsWriteThem) {
    const double h = std::sqrt(0.5);
    struct Case {
        const char* p;
        const char* q;
        double pw, px, py, pz, qw, qx, qy, qz;
    };
    const Case cases[] = {
        {"z@90", "x@-pi/2", h, 0, 0, h, h, -h, 0, 0},
        {"xyzw:0,0,0.7071067811865476,0.7071067811865476", "1,1,0@180deg", h, 0, 0, h, 0, h, h, 0},
        {"euler:ZYX:90,0,0", "euler:XYZ:0,pi/2,0", h, 0, 0, h, h, 0, h, 0},
        {"0,0,1@1.5707963267948966rad", "-y@2pi/3", h, 0, 0, h, 0.5, 0, -std::sqrt(0.75), 0},
    };
    for (const Case& c : cases) {
        const Result r = sample(std::string("--p '") + c.p + "' --q '" + c.q +
                                "' --method slerp --as-given --steps 1 --out -");
        ASSERT_EQ(r.code, 0) << c.p << " " << c.q << ": " << r.err;
        const auto ls = lines(r.out);
        ASSERT_EQ(ls.size(), 3u);
        const double want[2][4] = {{c.pw, c.px, c.py, c.pz}, {c.qw, c.qx, c.qy, c.qz}};
        for (int row = 0; row < 2; ++row) {
            const auto f = fields(ls[size_t(row) + 1]);
            for (int k = 0; k < 4; ++k) // the CSV has 12 significant digits
                EXPECT_NEAR(std::stod(f[size_t(k) + 2]), want[row][k], 1e-11) << c.p << " " << c.q << " row " << row;
        }
    }
}

TEST(SampleCommand, ExitCodesForBadInput) {
    const Failure cases[] = {
        {"--bogus --out -", 64, "--bogus"},
        {"--steps 10", 64, "--out"}, // --out is required
        {"--method squad --out -", 64, "unknown method 'squad'"},
        {"--steps 0 --out -", 64, "--steps must be in 1..1000000"},
        {"--steps 1000001 --out -", 64, "--steps must be in 1..1000000"},
        {"--steps abc --out -", 64, "--steps"},
        {"--shortest --as-given --out -", 64, "excludes"},
        {"--p 0,0,0,0 --out -", 65, "--p '0,0,0,0': zero-length quaternion"},
        {"--q nan,0,0,0 --out -", 65, "--q 'nan,0,0,0': not a finite number"},
        {"--p garbage --out -", 65, "--p 'garbage'"},
        {"--q 0,0,0@90 --out -", 65, "zero-length rotation axis"},
        {"--q w@90 --out -", 65, "--q 'w@90': unknown axis 'w' in 'w@90'"},
        {"--p euler:XYY:1,2,3 --out -", 65, "--p 'euler:XYY:1,2,3': Euler order 'XYY'"},
        {"--q z@90degx --out -", 65, "unknown angle unit 'degx'"},
        {"--scene /nonexistent/scene.json --out -", 66, "/nonexistent/scene.json: cannot open"},
        {"--out /dev/null/x.csv", 73, "/dev/null/x.csv"},
        {"--out /tmp", 73, "/tmp"}, // a directory
    };
    for (const Failure& c : cases) {
        const Result r = sample(c.args);
        EXPECT_EQ(r.code, c.code) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": \"" << r.err << "\"";
        EXPECT_TRUE(r.out.empty()) << c.args;
    }
}

} // namespace
