// slerpviz: the interactive visualizer of SLERP vs LERP, its headless renderer and its sampler.
// `slerpviz` alone opens the window; `slerpviz render ...` and `slerpviz sample ...` never need a
// display.
#include "commands.hpp"
#include "cli_common.hpp"
#include "exit_codes.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

namespace {

void printUsage(std::FILE* out) {
    std::fputs("usage: slerpviz [window] [options]   open the interactive visualizer (the default command)\n"
               "       slerpviz render [options]     render frames, a GIF or an MP4 with no display\n"
               "       slerpviz sample [options]     write sampled curves as CSV\n"
               "       slerpviz report [options]     every number the Readouts panel shows, as text or JSON\n"
               "       slerpviz help [COMMAND]       this list, or the options of one command\n"
               "       slerpviz --version            the version\n"
               "Run 'slerpviz help COMMAND' or 'slerpviz COMMAND --help' for a command's options.\n",
               out);
}

// The commands and what runs them; "window" is the default when the first word is a flag.
using Command = int (*)(int, char**);
Command commandNamed(const char* name) {
    if (std::strcmp(name, "window") == 0) return slerpviz::runWindowCommand;
    if (std::strcmp(name, "render") == 0) return slerpviz::runRenderCommand;
    if (std::strcmp(name, "sample") == 0) return slerpviz::runSampleCommand;
    if (std::strcmp(name, "report") == 0) return slerpviz::runReportCommand;
    return nullptr;
}

int run(int argc, char** argv) {
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        printUsage(stdout);
        return slerpviz::kExitOk;
    }
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
        std::printf("slerpviz %s\n", SLERPVIZ_VERSION);
        return slerpviz::kExitOk;
    }
    if (argc >= 2 && std::strcmp(argv[1], "help") == 0) {
        if (argc == 2) {
            printUsage(stdout);
            return slerpviz::kExitOk;
        }
        const Command c = commandNamed(argv[2]);
        if (!c) {
            std::fprintf(stderr, "slerpviz help: unknown command %s (commands: window, render, sample, report)\n",
                         slerpviz::quotedValue(argv[2]).c_str());
            return slerpviz::kExitUsage;
        }
        char help[] = "--help";
        char* args[] = {argv[2], help, nullptr};
        return c(2, args);
    }
    if (argc >= 2 && argv[1][0] != '-') {
        if (const Command c = commandNamed(argv[1])) return c(argc - 1, argv + 1);
    }
    if (argc >= 2) {
        const char* cmd = argv[1];
        if (cmd[0] != '-') {
            std::fprintf(stderr,
                         "slerpviz: unknown command %s (commands: window, render, sample, report, help; "
                         "see 'slerpviz help')\n",
                         slerpviz::quotedValue(cmd).c_str());
            return slerpviz::kExitUsage;
        }
    }
    // No command (or only flags): the window, which takes the flags.
    argv[0] = const_cast<char*>("slerpviz");
    return slerpviz::runWindowCommand(argc, argv);
}

} // namespace

int main(int argc, char** argv) {
    // Before any thread exists: the umask is read once, and SIGINT/SIGTERM remove temporaries.
    slerpviz::installInterruptCleanup();
    const char* command = argc >= 2 && argv[1][0] != '-' ? argv[1] : "window";
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "slerpviz %s: out of memory while %s\n", slerpviz::clipped(command).c_str(),
                     slerpviz::currentActivity());
        return slerpviz::kExitSoftware;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slerpviz %s: internal error while %s: %s\n", slerpviz::clipped(command).c_str(),
                     slerpviz::currentActivity(), slerpviz::clipped(e.what()).c_str());
        return slerpviz::kExitSoftware;
    }
}
