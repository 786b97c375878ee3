// The one command-line front (app/scene_flags.hpp) as the user meets it in every command: the
// same flags with the same help, the same defaults (the default scene's), the same rules (--p and
// --q on a sequence, --h's range), the same messages (an unknown method lists the methods, an
// out-of-range value says the range), --quiet, and the front door's help. The built executable;
// no display and no GL needed (the window and render fail before either where a flag is bad).
#include "run_process.hpp"

#include "core/rotation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using slerpviz::test::ProcessResult;
using slerpviz::test::runProcess;

const std::string kSquad = SLERPVIZ_SOURCE_DIR "/assets/lessons/squad_sequence.json";

// The window without a display: it checks every flag, reads its files, then stops with 69.
ProcessResult run(std::vector<std::string> args) {
    std::vector<std::string> argv{SLERPVIZ_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv, {"DISPLAY=", "WAYLAND_DISPLAY="});
}

// The commands that take the scene flags, with what each needs besides to run.
struct Cmd {
    std::string name;
    std::vector<std::string> tail; // e.g. --out
    bool gl;                       // absent from a core-only build (69 there)
};
const std::vector<Cmd> kCmds = {{"sample", {"--out", "-"}, false},
                                {"report", {}, false},
                                {"render", {"--out", "/nonexistent/x.png"}, true},
                                {"window", {}, true}};
bool available(const Cmd& c) {
    return !c.gl || SLERPVIZ_TEST_WITH_GL;
}

std::vector<std::string> with(const Cmd& c, std::vector<std::string> args) {
    args.insert(args.begin(), c.name);
    args.insert(args.end(), c.tail.begin(), c.tail.end());
    return args;
}

// The help line of a flag ("  --p TEXT   start rotation p ..."), up to the next flag's.
std::string helpOf(const std::string& help, const std::string& flag) {
    std::istringstream in(help);
    std::string found;
    for (std::string line; std::getline(in, line);) {
        const bool flagLine = line.rfind("  --", 0) == 0 || line.rfind("  -h,", 0) == 0;
        if (!found.empty() && flagLine) break;
        if (line.rfind("  " + flag + " ", 0) == 0)
            found = line;
        else if (!found.empty())
            found += "\n" + line;
    }
    return found;
}

std::vector<double> wxyz(const slerpviz::Quatd& q) {
    return {q.w, q.x, q.y, q.z};
}

std::string afterCommand(const std::string& err) { // "slerpviz render: x" -> "x"
    const size_t colon = err.find(": ");
    return colon == std::string::npos ? err : err.substr(colon + 2);
}

TEST(CliFront, TheSceneFlagsAreOneDeclaration) {
    std::string first;
    for (const Cmd& c : kCmds) {
        if (!available(c)) continue;
        const ProcessResult h = run({c.name, "--help"});
        ASSERT_EQ(h.exitCode, 0) << c.name << h.err;
        for (const char* flag :
             {"--scene", "--p", "--q", "--method", "--shortest", "--as-given", "--quiet"})
            EXPECT_FALSE(helpOf(h.out, flag).empty()) << c.name << " has no " << flag;
        std::string lines;
        for (const char* flag : {"--scene", "--p", "--q", "--method", "--as-given"})
            lines += helpOf(h.out, flag) + "\n";
        // report's --method defaults to all ten (the report is every number); the rest is one.
        const std::string report = "else all ten)", others = "else slerp nlerp)";
        const size_t at = lines.find(c.name == "report" ? report : others);
        EXPECT_NE(at, std::string::npos) << c.name << ": " << helpOf(h.out, "--method");
        if (at != std::string::npos && c.name == "report") lines.replace(at, report.size(), others);
        if (first.empty()) first = lines;
        EXPECT_EQ(lines, first) << c.name << "'s scene flags are not the others'";
    }
#if SLERPVIZ_TEST_WITH_GL
    // The display flags: the window's and render's are the same but for --size's range.
    const std::string w = run({"window", "--help"}).out, r = run({"render", "--help"}).out;
    for (const char* flag : {"--h", "--theme", "--ui-scale", "--tab", "--strip"})
        EXPECT_EQ(helpOf(w, flag), helpOf(r, flag)) << flag;
    EXPECT_NE(helpOf(w, "--size").find("200x150 to 8192x8192"), std::string::npos)
        << helpOf(w, "--size");
    EXPECT_NE(helpOf(r, "--size").find("16x16 to 8192x8192 (default 1280x720)"), std::string::npos);
#endif
}

// Without --scene every command starts from the default scene (SceneState): the same p, q, h and
// methods (report alone shows every method, its purpose being all the numbers).
TEST(CliFront, TheDefaultsAreTheDefaultScenes) {
    const slerpviz::SceneState d;
    const ProcessResult rep = run({"report", "--json"});
    ASSERT_EQ(rep.exitCode, 0) << rep.err;
    const json j = json::parse(rep.out);
    EXPECT_EQ(j["h"].get<double>(), d.h);
    ASSERT_EQ(j["keys"].size(), 2u);
    EXPECT_EQ(j["keys"][0]["quat"].get<std::vector<double>>(), wxyz(d.p()));
    EXPECT_EQ(j["keys"][1]["quat"].get<std::vector<double>>(), wxyz(d.q()));
    EXPECT_EQ(j["methods"].size(), 10u);
    const ProcessResult csv = run({"sample", "--steps", "1", "--out", "-"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    // h,method,w,x,y,z,...: rows h = 0 and 1 per method; the h = 1 row is q.
    std::istringstream rows(csv.out);
    std::vector<std::string> lines;
    for (std::string l; std::getline(rows, l);)
        lines.push_back(l);
    ASSERT_EQ(lines.size(), 1u + 2u * d.methods.size()) << csv.out;
    EXPECT_EQ(lines[1].substr(0, 8), "0,slerp,");
    EXPECT_EQ(lines[3].substr(0, 8), "0,nlerp,");
    double w, x, y, z;
    ASSERT_EQ(std::sscanf(lines[2].c_str(), "1,slerp,%lf,%lf,%lf,%lf", &w, &x, &y, &z), 4)
        << lines[2];
    EXPECT_NEAR(w, d.q().w, 1e-10);
    EXPECT_NEAR(z, d.q().z, 1e-10);
}

// --p sets the first key and --q the last, in every command: a sequence keeps its middle keys.
TEST(CliFront, PAndQOnASequenceSetTheEndKeys) {
    const json file = json::parse(std::ifstream(kSquad));
    const ProcessResult r =
        run({"report", "--json", "--scene", kSquad, "--p", "0,0,1@10", "--q", "1,0,0@20"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_EQ(j["keys"].size(), file["keys"].size());
    const slerpviz::Quatd p = slerpviz::parseRotation("0,0,1@10").q,
                          q = slerpviz::parseRotation("1,0,0@20").q;
    EXPECT_NEAR(j["keys"][0]["quat"][3].get<double>(), p.z, 1e-15);
    EXPECT_NEAR(j["keys"].back()["quat"][1].get<double>(), q.x, 1e-15);
    const ProcessResult plain = run({"report", "--json", "--scene", kSquad});
    for (size_t i = 1; i + 1 < file["keys"].size(); ++i)
        EXPECT_EQ(j["keys"][i], json::parse(plain.out)["keys"][i]) << "key " << i << " changed";
    // sample: the sequence's CSV (time column), its first row at key 0's time is p.
    const ProcessResult s =
        run({"sample", "--scene", kSquad, "--p", "0,0,1@10", "--steps", "3", "--out", "-"});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    EXPECT_EQ(s.out.rfind("time,", 0), 0u) << "no longer a sequence:\n" << s.out;
    double w, x, y, z;
    ASSERT_EQ(std::sscanf(s.out.c_str() + s.out.find('\n') + 1, "0,squad,%lf,%lf,%lf,%lf", &w, &x,
                          &y, &z),
              4)
        << s.out;
    EXPECT_NEAR(w, p.w, 1e-9);
    EXPECT_NEAR(z, p.z, 1e-9);
}

// --h: one range and one message everywhere; inside [-0.5, 1.5] two keys extrapolate.
TEST(CliFront, HHasOneRangeEverywhere) {
    std::set<std::string> messages;
    for (const Cmd& c : kCmds) {
        if (c.name == "sample" || !available(c)) continue; // sample samples all of h: no --h
        const ProcessResult r = run(with(c, {"--h", "2"}));
        EXPECT_EQ(r.exitCode, 64) << c.name << ": " << r.err;
        messages.insert(afterCommand(r.err));
        const ProcessResult seq = run(with(c, {"--scene", kSquad, "--h", "3.5"}));
        EXPECT_EQ(seq.exitCode, 64) << c.name << ": " << seq.err;
        EXPECT_NE(seq.err.find("--h must be a time in [0, 3], the scene's key times (got 3.5)"),
                  std::string::npos)
            << seq.err;
    }
    ASSERT_EQ(messages.size(), 1u) << "different messages for one rule";
    EXPECT_EQ(*messages.begin(), "--h must be in [0, 1], or [-0.5, 1.5] to extrapolate (got 2)\n");
    const ProcessResult x = run({"report", "--json", "--h", "1.25"});
    ASSERT_EQ(x.exitCode, 0) << x.err;
    EXPECT_EQ(json::parse(x.out)["h"].get<double>(), 1.25);
    EXPECT_EQ(run({"sample", "--h", "0.5", "--out", "-"}).exitCode, 64) << "sample has no --h";
}

// An unknown method names them all, in every command, from the one list (kMethods).
TEST(CliFront, AnUnknownMethodListsTheMethods) {
    for (const Cmd& c : kCmds) {
        if (!available(c)) continue;
        const ProcessResult r = run(with(c, {"--method", "sideways"}));
        EXPECT_EQ(r.exitCode, 64) << c.name;
        EXPECT_NE(r.err.find("--method: unknown method 'sideways' (expected lerp, nlerp, slerp, "
                             "euler, form1, form2, "
                             "form3, form4, form5 or nlerp-retimed)"),
                  std::string::npos)
            << c.name << ": " << r.err;
    }
}

// Every value out of its range is refused with a message that says the range.
TEST(CliFront, OutOfRangeValuesSayTheRange) {
    struct Case {
        std::vector<std::string> args;
        int code;
        const char* says;
        bool gl;
    };
    const std::string lecture = SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json";
    const Case cases[] = {
        {{"sample", "--steps", "0", "--out", "-"}, 64, "--steps must be in 1..1000000", false},
        {{"render", "--size", "10x10", "--out", "x.png"},
         64,
         "--size '10x10': must be 16x16 to 8192x8192",
         true},
        {{"window", "--size", "10x10"}, 64, "--size '10x10': must be 200x150 to 8192x8192", true},
        {{"render", "--frames", "0", "--out", "f_{04}.png"},
         64,
         "--frames must be in 1..100000",
         true},
        {{"render", "--ticks", "1001", "--out", "x.png"},
         64,
         "--ticks must be an integer from 0 to 1000 (got 1001)",
         true},
        {{"render", "--encode-threads", "99", "--out", "x.png"},
         64,
         "--encode-threads must be in 1..64",
         true},
        {{"render", "--msaa", "3", "--out", "x.png"},
         64,
         "--msaa 3: expected 0 (off), 2, 4 or 8",
         true},
        {{"render", "--ui-scale", "9", "--out", "x.png"},
         64,
         "--ui-scale must be in [0.5, 4] (got 9)",
         true},
        {{"window", "--ui-scale", "0.1"}, 64, "--ui-scale must be in [0.5, 4] (got 0.1)", true},
        {{"render", "--strip", "13", "--out", "x.png"},
         64,
         "--strip must be an integer from 0 to 12 (got 13)",
         true},
        {{"window", "--strip", "-1"}, 64, "--strip must be an integer from 0 to 12 (got -1)", true},
        {{"render", "--pitch", "90", "--out", "x.png"}, 64, "--pitch must be in [-89, 89]", true},
        {{"window", "--deck", lecture, "--auto", "0.5"}, 64, "--auto must be in 1..3600", true},
        {{"window", "--frames", "-1"}, 64, "--frames must be 0 (until closed) or more", true},
        {{"window", "--tab", "graphs"}, 64, "--tab 'graphs': expected live, equivalence or homework", true},
        {{"render", "--theme", "purple", "--out", "x.png"},
         64,
         "expected dark, light or high-contrast",
         true},
    };
    for (const Case& c : cases) {
        if (c.gl && !SLERPVIZ_TEST_WITH_GL) continue;
        const ProcessResult r = run(c.args);
        EXPECT_EQ(r.exitCode, c.code) << c.args[0] << " " << c.args[1] << ": " << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos)
            << c.args[0] << " " << c.args[1] << ": " << r.err;
    }
}

// README's --msaa row gives the values the message gives.
TEST(CliFront, MsaaMessageAndReadmeAgree) {
    if (!SLERPVIZ_TEST_WITH_GL) GTEST_SKIP() << "no render in a core-only build";
    const ProcessResult r = run({"render", "--msaa", "3", "--out", "x.png"});
    const std::regex number(R"(\d+)");
    const std::string list = r.err.substr(r.err.find("expected"));
    std::set<int> said, readme;
    for (auto it = std::sregex_iterator(list.begin(), list.end(), number);
         it != std::sregex_iterator(); ++it)
        said.insert(std::stoi(it->str()));
    std::ifstream in(SLERPVIZ_SOURCE_DIR "/README.md");
    std::string row;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("| `--msaa ", 0) == 0) row = line.substr(0, line.find("` |"));
    ASSERT_FALSE(row.empty()) << "README has no --msaa row";
    for (auto it = std::sregex_iterator(row.begin(), row.end(), number);
         it != std::sregex_iterator(); ++it)
        readme.insert(std::stoi(it->str()));
    EXPECT_EQ(said, readme) << r.err << " vs " << row;
}

// --quiet silences the notes (a normalised rotation here) in every command, and nothing else.
TEST(CliFront, QuietSilencesNotes) {
    for (const Cmd& c : kCmds) {
        if (!available(c)) continue;
        const ProcessResult loud = run(with(c, {"--p", "2,0,0,0"}));
        EXPECT_NE(loud.err.find("note: --p quaternion had norm 2"), std::string::npos)
            << c.name << ": " << loud.err;
        const ProcessResult quiet = run(with(c, {"--p", "2,0,0,0", "--quiet"}));
        EXPECT_EQ(quiet.err.find("note:"), std::string::npos) << c.name << ": " << quiet.err;
        EXPECT_EQ(quiet.exitCode, loud.exitCode) << c.name;
    }
}

// The front door: a line for each command; help COMMAND is COMMAND --help; messages that name
// commands name the documented ones; the no-display message promises only flags render has.
TEST(CliFront, HelpListsEachCommandOnceAndMessagesKeepTheirPromises) {
    const ProcessResult top = run({"--help"});
    ASSERT_EQ(top.exitCode, 0);
    for (const char* cmd : {"window", "render", "sample", "report", "export"}) {
        const std::regex line(std::string(R"((^|\n)(usage:)? +slerpviz \[?)") + cmd +
                              R"(\]? \[options\] +\S.*)");
        EXPECT_TRUE(std::regex_search(top.out, line)) << cmd << " has no line of its own:\n"
                                                      << top.out;
        const Cmd c{cmd, {}, std::string(cmd) == "window" || std::string(cmd) == "render"};
        if (!available(c)) continue;
        EXPECT_EQ(run({"help", cmd}).out, run({cmd, "--help"}).out) << cmd;
        const ProcessResult v = run({cmd, "--version"});
        EXPECT_EQ(v.exitCode, 0);
        EXPECT_EQ(v.out, run({"--version"}).out) << cmd;
    }
    const ProcessResult bad = run({"draw"});
    EXPECT_EQ(bad.exitCode, 64);
    EXPECT_NE(bad.err.find("(commands: window, render, sample, report, export or help;"), std::string::npos)
        << bad.err;
#if SLERPVIZ_TEST_WITH_GL
    const ProcessResult nodisplay = run({"--frames", "1"});
    ASSERT_EQ(nodisplay.exitCode, 69) << nodisplay.err;
    const std::string renderHelp = run({"render", "--help"}).out;
    const std::regex flag(R"(--[a-z][a-z-]*)");
    int promised = 0;
    for (auto it = std::sregex_iterator(nodisplay.err.begin(), nodisplay.err.end(), flag);
         it != std::sregex_iterator(); ++it, ++promised)
        EXPECT_FALSE(helpOf(renderHelp, it->str()).empty())
            << "the message promises " << it->str() << ": " << nodisplay.err;
    EXPECT_GE(promised, 3) << nodisplay.err;
#endif
}

} // namespace
