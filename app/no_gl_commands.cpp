// The GL subcommands in a build configured with SLERPVIZ_WITH_GL=OFF (core-only machines): they
// still tell their version, and say plainly that this build cannot draw.
#include "cli_common.hpp"
#include "commands.hpp"

#include <cstdio>
#include <cstring>

namespace slerpviz {
namespace {

int withoutGl(const char* cmd, const char* what, int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
        std::printf("slerpviz %s\n", SLERPVIZ_VERSION);
        return kExitOk;
    }
    return fail(cmd, kExitUnavailable, std::string("this build has no ") + what + " (configured with SLERPVIZ_WITH_GL=OFF)");
}

} // namespace

int runRenderCommand(int argc, char** argv) { return withoutGl("render", "renderer", argc, argv); }

int runWindowCommand(int argc, char** argv) { return withoutGl("window", "window", argc, argv); }

} // namespace slerpviz
