// Small helpers every subcommand shares: CLI11 parsing with our exit codes, one-line errors, and
// rotation flags parsed with their notice.
#pragma once

#include "exit_codes.hpp"

#include "core/interpolate.hpp"
#include "core/rotation.hpp"
#include "scene/theme.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace slerpviz {

// Parses; returns -1 to go on, or the exit code to return now (0 after --help, 64 on bad flags).
int parseCli(CLI::App& app, int argc, char** argv);

// What the command is doing now ("drawing frame 3 of 60"), for the message main prints when
// memory runs out: "slerpviz render: out of memory while drawing ...". A string literal or a
// buffer that lives as long as the activity.
void setActivity(const char* what);
const char* currentActivity();

// Prints "slerpviz <command>: <message>" on stderr and returns code.
int fail(const char* command, int code, const std::string& message);

// --size for every command: "WxH" (x or X, spaces allowed around the numbers) with each side in
// [minW, maxSide] x [minH, maxSide]. Returns an error message ("--size 'big': expected WxH, e.g.
// 1280x720", "--size 10x10: each side must be in 16..8192"), empty on success.
std::string parseSizeFlag(const std::string& text, int minW, int minH, int maxSide, int& w, int& h);

// --theme for the window and render: a name from kThemeNames. Returns an error message
// ("--theme 'purple': expected dark, light or high-contrast"), empty on success.
std::string parseThemeFlag(const std::string& text, Theme& out);

// Parses a rotation flag; on success prints the normalisation notice (if any) on stderr.
bool parseRotationFlag(const char* command, const char* flag, const std::string& text, Quatd& out,
                       std::string& error);

// Parses repeated --method names into out (cleared first); on an unknown name returns false with
// error "--method: unknown method 'x' (see --help)" (a usage error, 64).
bool parseMethodFlags(const std::vector<std::string>& names, std::vector<Method>& out,
                      std::string& error);

} // namespace slerpviz
