// README's command-line examples, run as written: every ```sh block under "## Command line"
// (a block right after a line "<!-- not run -->" is left out), each line a command, in a scratch
// folder that holds assets/ (a link to the checkout's), with slerpviz on the PATH. Each must exit
// 0 and write what its --out names, in the format its extension names; the window's (with no
// display here) must get as far as the display, 69: every flag taken, every file read. So README
// and the program cannot drift apart.
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using slerpviz::test::ProcessResult;
using slerpviz::test::runShell;
using slerpviz::test::shellQuote;

struct Example {
    std::string command;
    int line = 0; // in README.md
};

std::vector<Example> readmeExamples() {
    std::ifstream in(SLERPVIZ_SOURCE_DIR "/README.md");
    std::vector<Example> out;
    bool section = false, block = false, skip = false;
    std::string previous;
    int n = 0;
    for (std::string line; std::getline(in, line); previous = line) {
        ++n;
        if (line.rfind("## ", 0) == 0) section = line == "## Command line";
        if (!section) continue;
        if (!block && line == "```sh") {
            block = true;
            skip = previous == "<!-- not run -->";
        } else if (block && line == "```") {
            block = false;
        } else if (block && !skip && !line.empty()) {
            out.push_back({line, n});
        }
    }
    return out;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Whether the bytes are what the name's extension says.
bool looksLike(const fs::path& p, std::string& why) {
    std::string ext = p.extension().string();
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    const std::string b = slurp(p);
    why = ext + " file " + p.string() + " starts with " +
          std::to_string(b.size() ? int(static_cast<unsigned char>(b[0])) : -1);
    if (ext == ".png") return b.rfind("\x89PNG\r\n\x1a\n", 0) == 0;
    if (ext == ".jpg" || ext == ".jpeg") return b.rfind("\xff\xd8\xff", 0) == 0;
    if (ext == ".gif") return b.rfind("GIF8", 0) == 0;
    if (ext == ".mp4") return b.size() > 8 && b.compare(4, 4, "ftyp") == 0;
    if (ext == ".webm") return b.rfind("\x1a\x45\xdf\xa3", 0) == 0;
    if (ext == ".csv") return b.rfind("h,", 0) == 0 || b.rfind("time,", 0) == 0;
    if (ext == ".json") return b.rfind("{", 0) == 0;
    why = "no check for " + ext;
    return false;
}

// A PNG's width and height from its IHDR chunk; {0, 0} when it is none.
std::pair<int, int> pngSize(const fs::path& p) {
    const std::string b = slurp(p);
    if (b.size() < 24 || b.compare(12, 4, "IHDR") != 0) return {0, 0};
    auto be32 = [&](size_t at) {
        int v = 0;
        for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
        return v;
    };
    return {be32(16), be32(20)};
}

// The integer after a flag in a command line ("--frames 30" -> 30), -1 when the flag is absent.
int intFlag(const std::string& command, const std::string& flag) {
    std::smatch m;
    if (!std::regex_search(command, m, std::regex(flag + R"( (\d+))"))) return -1;
    return std::stoi(m[1].str());
}

// What the command says its picture is: --size WxH, else render's default 1280x720.
std::pair<int, int> sizeOf(const std::string& command) {
    std::smatch m;
    if (std::regex_search(command, m, std::regex(R"(--size (\d+)x(\d+))")))
        return {std::stoi(m[1].str()), std::stoi(m[2].str())};
    return {1280, 720};
}

// The value of --out in a command line (single quotes taken off), empty when none.
std::string outOf(const std::string& command) {
    std::smatch m;
    if (!std::regex_search(command, m, std::regex(R"(--out (?:'([^']*)'|(\S+)))"))) return {};
    return m[1].matched ? m[1].str() : m[2].str();
}

bool onPath(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(ReadmeExamples, RunAsWritten) {
    const std::vector<Example> examples = readmeExamples();
    ASSERT_GE(examples.size(), 9u)
        << "README's Command line section lost its examples (or this parser lost them)";
    const fs::path dir =
        fs::temp_directory_path() / ("slerpviz-readme-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "bin");
    fs::create_directories(dir / "work");
    fs::create_symlink(SLERPVIZ_EXE, dir / "bin" / "slerpviz");
    fs::create_directory_symlink(SLERPVIZ_SOURCE_DIR "/assets", dir / "work" / "assets");
    const std::string env = "cd " + shellQuote((dir / "work").string()) +
                            " && PATH=" + shellQuote((dir / "bin").string()) +
                            ":\"$PATH\" XDG_CONFIG_HOME=" + shellQuote((dir / "config").string()) +
                            " ";
    int windows = 0, renders = 0;
    for (const Example& e : examples) {
        SCOPED_TRACE("README.md:" + std::to_string(e.line) + ": " + e.command);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(e.command, m, std::regex(R"(^slerpviz( (\S+))?)")))
            << "not a slerpviz command";
        const std::string first = m[2].str();
        const bool window = first.empty() || first[0] == '-' || first == "window";
        const std::string out = outOf(e.command);
        if (std::regex_search(out, std::regex(R"(\.(gif|mp4|webm)$)")) && !onPath("ffmpeg")) {
            std::fprintf(stderr, "README.md:%d: skipped, no ffmpeg\n", e.line);
            continue;
        }
        if (window) {
            ++windows;
            const ProcessResult r =
                runShell(env + "env -u DISPLAY -u WAYLAND_DISPLAY sh -c " + shellQuote(e.command));
            EXPECT_EQ(r.exitCode, 69) << r.err;
            EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
            continue;
        }
        renders += first == "render";
        const ProcessResult r = runShell(env + "sh -c " + shellQuote(e.command));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::string why;
        if (out.empty() || out == "-") {
            EXPECT_FALSE(r.out.empty()) << "nothing on standard output";
            continue;
        }
        // A numbered pattern: some file of the folder fits it; else the file itself.
        std::smatch num;
        if (std::regex_search(out, num, std::regex(R"(\{\d*\}|%\d*d)"))) {
            const fs::path pattern = dir / "work" / out;
            const std::string prefix = fs::path(std::string(num.prefix())).filename().string();
            const std::string suffix = num.suffix();
            int found = 0;
            for (const auto& f : fs::directory_iterator(pattern.parent_path())) {
                const std::string name = f.path().filename().string();
                if (name.rfind(prefix, 0) != 0 || name.size() < suffix.size() ||
                    name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
                    continue;
                ++found;
                EXPECT_TRUE(looksLike(f.path(), why)) << why;
                if (f.path().extension() == ".png") {
                    EXPECT_EQ(pngSize(f.path()), sizeOf(e.command)) << f.path();
                }
            }
            EXPECT_GE(found, 2) << "the frames of " << out;
            // --frames N makes N pictures (a deck: one a slide, as many as it has).
            if (const int n = intFlag(e.command, "--frames"); n > 0) {
                EXPECT_EQ(found, n) << "the frames of " << out;
            }
        } else {
            ASSERT_TRUE(fs::exists(dir / "work" / out)) << out;
            EXPECT_TRUE(looksLike(dir / "work" / out, why)) << why;
            // The picture is the size the command asks for.
            if (fs::path(out).extension() == ".png") {
                EXPECT_EQ(pngSize(dir / "work" / out), sizeOf(e.command)) << out;
            }
            // A CSV: one row a step (steps + 1 samples) for each method named.
            if (fs::path(out).extension() == ".csv") {
                const std::string csv = slurp(dir / "work" / out);
                const int steps = intFlag(e.command, "--steps");
                int methods = 0;
                for (size_t at = 0; (at = e.command.find("--method ", at)) != std::string::npos; ++at)
                    ++methods;
                if (steps > 0 && methods > 0) {
                    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + (steps + 1) * methods)
                        << out << ": a header and " << steps + 1 << " rows for each of " << methods
                        << " methods";
                }
            }
        }
    }
    EXPECT_GE(windows, 2);
    EXPECT_GE(renders, 4);
    fs::remove_all(dir);
}

} // namespace
