// The subcommands of the slerpviz executable. Each parses its own flags (CLI11) and returns the
// process exit code (see exit_codes.hpp); argv[0] is the subcommand's name.
#pragma once

namespace slerpviz {

int runSampleCommand(int argc, char** argv);
int runReportCommand(int argc, char** argv); // the Readouts panel's numbers, as text or JSON
int runRenderCommand(int argc, char** argv);
int runWindowCommand(int argc, char** argv); // the interactive visualizer (default)

} // namespace slerpviz
