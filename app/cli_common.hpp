// Small helpers every subcommand shares: CLI11 parsing with our exit codes (and the --version and
// --quiet every command takes), one-line errors and notes, and the parsers of single flags.
#pragma once

#include "exit_codes.hpp"

#include "core/interpolate.hpp"
#include "core/rotation.hpp"
#include "scene/scene.hpp"
#include "scene/theme.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace slerpviz {

// Declares --version and --quiet, then parses; returns -1 to go on, or the exit code to return
// now (0 after --help or --version, 64 on bad flags).
int parseCli(CLI::App& app, int argc, char** argv);

// Text for standard output (--help, --version), written now through OutputFile("-"). A failed
// write (a full disk, a closed stdout, a reader gone) is "<who>: standard output: write failed
// (no space left on device)" on stderr and 73, as for an `--out -` that cannot be written; else 0.
int printOut(const std::string& who, const std::string& text);
// That message, with the reason given; returns 73.
int standardOutputFailed(const std::string& who, const std::string& why);

// What the command is doing now ("drawing frame 3 of 60"), for the message main prints when
// memory runs out: "slerpviz render: out of memory while drawing ...". A string literal or a
// buffer that lives as long as the activity.
void setActivity(const char* what);
const char* currentActivity();

// Prints "slerpviz <command>: <message>" on stderr and returns code.
int fail(const char* command, int code, const std::string& message);

// Prints "slerpviz <command>: note: <message>" on stderr, unless --quiet was given.
void note(const char* command, const std::string& message);
bool quiet();
// A progress line is being rewritten in place on the terminal (progress.hpp): fail() and note()
// end it first, so that their message has a line of its own.
void setProgressLineOpen(bool open);

// A command's --size: its range (a window and an image differ) and default, said once as data;
// its help and its messages quote them.
struct SizeRule {
    const char* what; // "image", "window"
    int minW, minH, maxSide;
    int defaultW, defaultH;
    const char* defaultNote; // after the default in the help ("" or ", or the size it last had")
};
// "--size 'big': expected WxH, e.g. 1280x720", "--size '10x10': must be 16x16 to 8192x8192";
// empty on success ("WxH": x or X, spaces allowed around the numbers).
std::string parseSizeFlag(const std::string& text, const SizeRule& rule, int& w, int& h);
// "image size WxH, 16x16 to 8192x8192 (default 1280x720)"
std::string sizeFlagHelp(const SizeRule& rule);

// --theme for the window and render: a name from kThemeNames. Returns an error message
// ("--theme 'purple': expected dark, light or high-contrast"), empty on success.
std::string parseThemeFlag(const std::string& text, Theme& out);

// --views for the window and render: a comma-separated list of viewNames() without the panels
// ("scene,s3,graph"); exactly those views shown, the panels kept. Returns an error message
// ("--views 'scene,foo': unknown view 'foo' (expected scene, object, ...)"), empty on success.
std::string parseViewsFlag(const std::string& text, ViewSet& views);

// Parses a rotation flag; on success prints the normalisation notice (if any) on stderr.
bool parseRotationFlag(const char* command, const char* flag, const std::string& text, Quatd& out,
                       std::string& error);

// "lerp, nlerp, slerp, ... or nlerp-retimed": every method's name, from kMethods.
std::string methodNameList();
// Parses repeated --method names into out (cleared first); on an unknown name returns false with
// error "--method: unknown method 'x' (expected lerp, nlerp, ...)" (a usage error, 64).
bool parseMethodFlags(const std::vector<std::string>& names, std::vector<Method>& out,
                      std::string& error);

// "a, b or c"
std::string orList(const std::vector<std::string>& items);

} // namespace slerpviz
