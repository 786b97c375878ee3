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
    std::fputs("usage: slerpviz [window options]        open the interactive visualizer\n"
               "       slerpviz render [options] --out FILE.png   render a frame with no display\n"
               "       slerpviz sample [options] --out FILE.csv   write sampled curves as CSV\n"
               "       slerpviz report [options] [--json]   every number the Readouts panel shows\n"
               "Run 'slerpviz <command> --help' for the options of each command.\n",
               out);
}

int run(int argc, char** argv) {
    if (argc >= 2) {
        const char* cmd = argv[1];
        if (std::strcmp(cmd, "sample") == 0) return slerpviz::runSampleCommand(argc - 1, argv + 1);
        if (std::strcmp(cmd, "report") == 0) return slerpviz::runReportCommand(argc - 1, argv + 1);
        if (std::strcmp(cmd, "render") == 0) return slerpviz::runRenderCommand(argc - 1, argv + 1);
        if (std::strcmp(cmd, "window") == 0) return slerpviz::runWindowCommand(argc - 1, argv + 1);
        if (std::strcmp(cmd, "help") == 0) {
            printUsage(stdout);
            return slerpviz::kExitOk;
        }
        if (cmd[0] != '-') {
            std::fprintf(stderr,
                         "slerpviz: unknown command %s (commands: render, sample, report, window; "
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
