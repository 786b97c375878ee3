// slerpviz: the interactive visualizer of SLERP vs LERP, its headless renderer and its sampler.
// `slerpviz` alone opens the window; `slerpviz render ...` and `slerpviz sample ...` never need a
// display.
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "motion_command.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

namespace {

// The commands, what each does (a line of --help) and what runs it; "window" is the default
// when the first word is a flag. Every list of commands in a message comes from here.
struct Command {
    const char* name;
    const char* usage;
    const char* summary;
    int (*run)(int, char**);
};
constexpr Command kCommands[] = {
    {"window", "[window] [options]", "open the interactive visualizer (the default command)",
     slerpviz::runWindowCommand},
    {"render", "render [options]", "draw an image, numbered frames or a video with no display",
     slerpviz::runRenderCommand},
    {"sample", "sample [options]", "write sampled curves as CSV", slerpviz::runSampleCommand},
    {"report", "report [options]", "every number the Readouts panel shows, as text or JSON",
     slerpviz::runReportCommand},
    {"export", "export [options]", "a motion reduced to its kept keys, as glTF or BVH",
     slerpviz::runMotionExportCommand},
};

std::string commandList(const char* andAlso = nullptr) {
    std::vector<std::string> names;
    for (const Command& c : kCommands)
        names.emplace_back(c.name);
    if (andAlso) names.emplace_back(andAlso);
    return slerpviz::orList(names);
}

std::string usageText() {
    std::string out;
    auto line = [&](const char* first, const char* usage, const char* what) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s slerpviz %-19s %s\n", first, usage, what);
        out += buf;
    };
    const char* first = "usage:";
    for (const Command& c : kCommands) {
        line(first, c.usage, c.summary);
        first = "      ";
    }
    line(first, "help [COMMAND]", "this list, or the options of one command");
    line(first, "--version", "the version (also after a command)");
    return out +
           "Run 'slerpviz help COMMAND' or 'slerpviz COMMAND --help' for a command's options.\n";
}

const Command* commandNamed(const char* name) {
    for (const Command& c : kCommands)
        if (std::strcmp(name, c.name) == 0) return &c;
    return nullptr;
}

int run(int argc, char** argv) {
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        return slerpviz::printOut("slerpviz", usageText());
    }
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0)
        return slerpviz::printOut("slerpviz", std::string("slerpviz ") + SLERPVIZ_VERSION + "\n");
    if (argc >= 2 && std::strcmp(argv[1], "help") == 0) {
        if (argc == 2) return slerpviz::printOut("slerpviz help", usageText());
        const Command* c = commandNamed(argv[2]);
        if (!c) {
            std::fprintf(stderr, "slerpviz help: unknown command %s (commands: %s)\n",
                         slerpviz::quotedValue(argv[2]).c_str(), commandList().c_str());
            return slerpviz::kExitUsage;
        }
        char help[] = "--help";
        char* args[] = {argv[2], help, nullptr};
        return c->run(2, args);
    }
    if (argc >= 2 && argv[1][0] != '-') {
        if (const Command* c = commandNamed(argv[1])) return c->run(argc - 1, argv + 1);
        std::fprintf(stderr, "slerpviz: unknown command %s (commands: %s; see 'slerpviz help')\n",
                     slerpviz::quotedValue(argv[1]).c_str(), commandList("help").c_str());
        return slerpviz::kExitUsage;
    }
    // No command (or only flags): the window, which takes the flags.
    argv[0] = const_cast<char*>("slerpviz");
    return slerpviz::runWindowCommand(argc, argv);
}

// Whatever else went to standard output through stdio (the window's status line and moves) must
// have got there too: a command that succeeded but lost its text is 73.
int checkStandardOutput(const char* command, int rc) {
    errno = 0;
    const bool lost = std::ferror(stdout) != 0;
    if (std::fflush(stdout) == 0 && !lost) return rc;
    if (rc != slerpviz::kExitOk) return rc; // the command failed, and said why
    // After an earlier failure errno tells of something else.
    return slerpviz::standardOutputFailed("slerpviz " + slerpviz::clipped(command),
                                          lost || !errno ? "an earlier write failed"
                                                         : std::strerror(errno));
}

} // namespace

int main(int argc, char** argv) {
    // Before any thread exists: the umask is read once, and SIGINT/SIGTERM remove temporaries.
    slerpviz::installInterruptCleanup();
    const char* command = argc >= 2 && argv[1][0] != '-' ? argv[1] : "window";
    try {
        return checkStandardOutput(command, run(argc, argv));
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "slerpviz %s: out of memory while %s\n",
                     slerpviz::clipped(command).c_str(), slerpviz::currentActivity());
        return slerpviz::kExitSoftware;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slerpviz %s: internal error while %s: %s\n",
                     slerpviz::clipped(command).c_str(), slerpviz::currentActivity(),
                     slerpviz::clipped(e.what()).c_str());
        return slerpviz::kExitSoftware;
    }
}
