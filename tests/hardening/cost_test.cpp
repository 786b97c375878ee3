// Cost bounded by the input's size (issue 28, "Nothing lost, round 3"): inputs at the documented
// limits are read and planned in time linear in their size, on the real executable. Each input
// is made here, in the test's own folder (never committed). Time is bounded only by CTest's
// generous TIMEOUT (a quadratic path takes hours at these sizes, a linear one seconds); the
// figures measured are in README's Performance section.
#include "run_process.hpp"

#include "render/model.hpp"
#include "scene/deck.hpp"
#include "scene/scene_io.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using slerpviz::test::runProcess;
using slerpviz::test::runShell;
using slerpviz::test::shellQuote;

namespace {

struct Scratch {
    fs::path dir;
    Scratch() {
        dir = fs::temp_directory_path() /
              ("slerpviz_cost_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name, std::ios::binary) << text;
        return (dir / name).string();
    }
    static inline int counter = 0;
};

const std::string kTwoKeyScene =
    R"({"format": "slerpviz-scene", "version": 1, "keys": [{"time": 0, "quat": [1,0,0,0]},)"
    R"( {"time": 1, "quat": [0,0,0,1]}]})";

// 10^5 steps, each naming one scene file by a name of its own, which the last slide's name also
// names: `render --deck` must refuse (64) before drawing. Every frame name was checked against
// every step's scene (10^5 x 10^5 stats: hours; 10,000 steps took 4 min 20 s); now one stat a name.
TEST(CliCost, AHundredThousandStepDeckIsPlannedInLinearTime) {
    Scratch s;
    constexpr int kSteps = 100000;
    const std::string scene = "x_" + std::to_string(kSteps) + ".png"; // the last slide's name
    s.write(scene, kTwoKeyScene);
    // Each step spells the file its own way (a/../b/../x), so that the inputs are 10^5 names.
    constexpr int kFolders = 317; // 317^2 > 10^5
    auto folder = [](int i) {     // (appended: GCC 12's -Wrestrict misreads "d" + to_string(i))
        std::string f = "d";
        f += std::to_string(i);
        return f;
    };
    for (int i = 0; i < kFolders; ++i)
        fs::create_directory(s.dir / folder(i));
    std::string deck = R"({"format": "slerpviz-deck", "version": 1, "steps": [)";
    for (int i = 0; i < kSteps; ++i)
        deck += std::string(i ? "," : "") + R"({"title": "t", "scene": ")" + folder(i % kFolders) +
                "/../" + folder(i / kFolders) + "/../" + scene + "\"}";
    deck += "]}";
    const std::string path = s.write("deck.json", deck);
    const auto r = runProcess({SLERPVIZ_EXE, "render", "--deck", path, "--no-ui", "--size", "16x16",
                               "--out", (s.dir / "x_{}.png").string()});
    EXPECT_EQ(r.signal, 0) << r.err;
    EXPECT_EQ(r.exitCode, 64) << r.err;
    EXPECT_NE(r.err.find("is the input file"), std::string::npos) << r.err;
    std::ifstream in(s.dir / scene);
    const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, kTwoKeyScene) << "the input was overwritten";
}

// `render` of file (FLAGS) under ulimit -v kib: its exit code and stderr. (Unused under ASan,
// which reserves terabytes of address space: the test that calls it is skipped there.)
[[maybe_unused]] slerpviz::test::ProcessResult renderUnder(size_t kib, const std::string& flags) {
    return runShell("ulimit -v " + std::to_string(kib) + " && exec " + shellQuote(SLERPVIZ_EXE) +
                    " render " + flags);
}

// The documented maxima render within a stated memory (address space, ulimit -v) and CTest's
// generous TIMEOUT. Measured (Release, the 2-core machine, README Performance): kMaxKeys keys
// with all ten methods and every view, panels, 1280x720: 3.0 s, 291 MiB resident, and it needs
// 0.8 GB of address space (llvmpipe's threads and the GL libraries' mappings); before the
// curves were sampled by the pixel, 10^5 keys took over 6 GB. kMaxModelTriangles triangles (a
// sphere of 1000 x 500 quads): 8 s, 627 MiB, 1.3 GB of address space.
TEST(CliCost, TheDocumentedMaximaRenderWithinTheirMemory) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "ASan reserves terabytes of address space: ulimit -v cannot apply";
#else
    Scratch s;
    {
        std::ofstream out(s.dir / "keys.json");
        out << R"({"format": "slerpviz-scene", "version": 1, "methods": ["lerp", "nlerp", "slerp", )"
               R"("euler", "form1", "form2", "form3", "form4", "form5", "nlerp-retimed"], "view": )"
               R"({"views": ["scene", "s3", "graph", "components"]}, "keys": [)";
        for (size_t i = 0; i < slerpviz::kMaxKeys; ++i) {
            const double a = 0.7 * double(i);
            out << (i ? "," : "") << R"({"time": )" << 0.01 * double(i) << R"(, "quat": [)"
                << std::cos(a) << ", " << 0.6 * std::sin(a) << ", " << 0.48 * std::sin(a) << ", "
                << 0.64 * std::sin(a) << "]}";
        }
        out << "]}";
    }
    auto r = renderUnder(1500000, "--scene " + shellQuote((s.dir / "keys.json").string()) +
                                      " --out " + shellQuote((s.dir / "keys.png").string()));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(fs::file_size(s.dir / "keys.png"), 1000u);

    {
        // A sphere of 1000 x 500 quads, two triangles each: kMaxModelTriangles.
        constexpr int kRows = 500, kColumns = 1000;
        static_assert(size_t(2 * kRows * kColumns) == slerpviz::kMaxModelTriangles);
        std::ofstream out(s.dir / "sphere.obj");
        for (int i = 0; i <= kRows; ++i)
            for (int j = 0; j <= kColumns; ++j) {
                const double th = M_PI * i / kRows, ph = 2 * M_PI * j / kColumns;
                out << "v " << std::sin(th) * std::cos(ph) << ' ' << std::sin(th) * std::sin(ph)
                    << ' ' << std::cos(th) << '\n';
            }
        for (int i = 0; i < kRows; ++i)
            for (int j = 0; j < kColumns; ++j) {
                const int a = i * (kColumns + 1) + j + 1, b = a + 1, c = a + kColumns + 1,
                          d = c + 1;
                out << "f " << a << ' ' << c << ' ' << b << "\nf " << b << ' ' << c << ' ' << d
                    << '\n';
            }
    }
    r = renderUnder(2000000, "--model " + shellQuote((s.dir / "sphere.obj").string()) + " --out " +
                                 shellQuote((s.dir / "model.png").string()));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(fs::file_size(s.dir / "model.png"), 1000u);
#endif
}

// README's table of limits (Scene files: Limits) states each constant's value, and names them
// all: a limit changed in the code and not in the README fails here.
TEST(CliCost, ReadmesLimitsAreTheCodes) {
    const std::map<std::string, size_t> limits = {
        {"kMaxKeys", slerpviz::kMaxKeys},
        {"kMaxJsonDepth", size_t(slerpviz::kMaxJsonDepth)},
        {"kMaxDeckSteps", slerpviz::kMaxDeckSteps},
        {"kMaxRevealStages", slerpviz::kMaxRevealStages},
        {"kMaxDeckKeys", slerpviz::kMaxDeckKeys},
        {"kMaxCaptionLineChars", slerpviz::kMaxCaptionLineChars},
        {"kMaxModelTriangles", slerpviz::kMaxModelTriangles},
        {"kMaxFaceVertices", slerpviz::kMaxFaceVertices},
    };
    std::ifstream in(SLERPVIZ_README_PATH);
    ASSERT_TRUE(in) << SLERPVIZ_README_PATH;
    std::map<std::string, size_t> stated;
    const std::regex row(R"(^\| [^|]*\(`(k[A-Za-z]+)`\) \| ([0-9]+) \|)");
    bool inLimits = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("**Limits.**", 0) == 0) inLimits = true;
        std::smatch m;
        if (inLimits && std::regex_search(line, m, row)) stated[m[1]] = std::stoul(m[2]);
        if (inLimits && line.rfind("**Schema.**", 0) == 0) break;
    }
    EXPECT_EQ(stated, limits);
}

} // namespace
