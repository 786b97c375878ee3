// The GL subcommands in a build configured with SLERPVIZ_WITH_GL=OFF (core-only machines).
#include "cli_common.hpp"
#include "commands.hpp"

namespace slerpviz {

int runRenderCommand(int, char**) {
    return fail("render", kExitUnavailable, "this build has no renderer (configured with SLERPVIZ_WITH_GL=OFF)");
}

int runWindowCommand(int, char**) {
    return fail("window", kExitUnavailable, "this build has no window (configured with SLERPVIZ_WITH_GL=OFF)");
}

} // namespace slerpviz
