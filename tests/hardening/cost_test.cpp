// Cost bounded by the input's size (issue 28, "Nothing lost, round 3"): inputs at the documented
// limits are read and planned in time linear in their size, on the real executable. Each input
// is made here, in the test's own folder (never committed). Time is bounded only by CTest's
// generous TIMEOUT (a quadratic path takes hours at these sizes, a linear one seconds); the
// figures measured are in README's Performance section.
#include "run_process.hpp"

#include "scene/deck.hpp"
#include "scene/scene_io.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using slerpviz::test::runProcess;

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

// README's table of limits (Scene files: Limits) states each constant's value, and names them
// all: a limit changed in the code and not in the README fails here.
TEST(CliCost, ReadmesLimitsAreTheCodes) {
    const std::map<std::string, size_t> limits = {
        {"kMaxKeys", slerpviz::kMaxKeys},
        {"kMaxJsonDepth", size_t(slerpviz::kMaxJsonDepth)},
        {"kMaxDeckSteps", slerpviz::kMaxDeckSteps},
        {"kMaxRevealStages", slerpviz::kMaxRevealStages},
        {"kMaxDeckKeys", slerpviz::kMaxDeckKeys},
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
