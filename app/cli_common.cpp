// Shared CLI plumbing for the subcommands.
#include "cli_common.hpp"

#include "io/output_file.hpp"
#include "io/quote.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace slerpviz {

namespace {
const char* activity = "starting";
bool quietNotes = false;
bool progressLineOpen = false;

void endProgressLine() {
    if (progressLineOpen) std::fputc('\n', stderr);
    progressLineOpen = false;
}
} // namespace

void setProgressLineOpen(bool open) {
    progressLineOpen = open;
}

namespace {
// A number too large for a double ("1e400") is a bad flag value (64), like any text that is no
// number: CLI11 reads it through strtold and would hand on an infinity, which the flags' checks
// then called a non-finite number (65). "inf" itself is no overflow and still meets those checks.
std::string overflowCheck(const std::string& text) {
    errno = 0;
    const double v = std::strtod(text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(v))
        return quotedValue(text) + " is out of range (a number of magnitude at most 1.8e308)";
    return {};
}

void checkNumbersFit(CLI::App& app) {
    for (CLI::Option* o : app.get_options())
        if (o->get_type_name() == "FLOAT") o->check(CLI::Validator(overflowCheck, ""));
}
} // namespace

int parseCli(CLI::App& app, int argc, char** argv) {
    checkNumbersFit(app);
    app.set_version_flag("--version", std::string("slerpviz ") + SLERPVIZ_VERSION);
    app.add_flag("--quiet", quietNotes,
                 "no notes on stderr (a normalised rotation, a setting not saved)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        return printOut(app.get_name(), app.help());
    } catch (const CLI::CallForVersion&) {
        return printOut(app.get_name(), std::string("slerpviz ") + SLERPVIZ_VERSION + "\n");
    } catch (const CLI::CallForAllHelp&) {
        return printOut(app.get_name(), app.help("", CLI::AppFormatMode::All));
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
        return kExitUsage;
    }
    return -1;
}

int standardOutputFailed(const std::string& who, const std::string& why) {
    endProgressLine();
    std::fprintf(stderr, "%s: standard output: write failed (%s)\n", who.c_str(), why.c_str());
    return kExitCantCreate;
}

int printOut(const std::string& who, const std::string& text) {
    // Through the one writer, as `--out -` is: its error is "-: write failed (no space left on
    // device)", in the words it gives every output.
    std::fflush(stdout); // anything stdio holds goes first
    const std::string e = writeFileAtomic("-", text, false);
    if (e.empty()) return kExitOk;
    const size_t open = e.find('('), close = e.rfind(')');
    return standardOutputFailed(who, open != std::string::npos && close > open
                                         ? e.substr(open + 1, close - open - 1)
                                         : e);
}

void setActivity(const char* what) {
    activity = what;
}
const char* currentActivity() {
    return activity;
}

int fail(const char* command, int code, const std::string& message) {
    endProgressLine();
    std::fprintf(stderr, "slerpviz %s: %s\n", command, message.c_str());
    return code;
}

void note(const char* command, const std::string& message) {
    if (quietNotes) return;
    endProgressLine();
    std::fprintf(stderr, "slerpviz %s: note: %s\n", command, message.c_str());
}
bool quiet() {
    return quietNotes;
}

std::string orList(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += i + 1 == items.size() ? " or " : ", ";
        out += items[i];
    }
    return out;
}

std::string parseThemeFlag(const std::string& text, Theme& out) {
    const std::optional<Theme> t = parseTheme(text);
    if (!t) return "--theme " + quotedValue(text) + ": expected " + themeNameList();
    out = *t;
    return {};
}

std::string sizeFlagHelp(const SizeRule& r) {
    return std::string(r.what) + " size WxH, " + std::to_string(r.minW) + "x" +
           std::to_string(r.minH) + " to " + std::to_string(r.maxSide) + "x" +
           std::to_string(r.maxSide) + " (default " + std::to_string(r.defaultW) + "x" +
           std::to_string(r.defaultH) + r.defaultNote + ")";
}

namespace {
void skipBlanks(const std::string& s, size_t& i) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
        ++i;
}
// 1 to 5 digits at i (so no overflow), else -1; i moves past every digit there.
int dimensionAt(const std::string& s, size_t& i) {
    const size_t from = i;
    int v = 0;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i)
        if (i - from < 5) v = 10 * v + (s[i] - '0');
    return i > from && i - from <= 5 ? v : -1;
}
} // namespace

std::string parseSizeFlag(const std::string& text, const SizeRule& r, int& w, int& h) {
    // "W x H", blanks allowed around the numbers, read in one pass: libstdc++'s std::regex
    // recursed once a character and overflowed the stack on a --size of 40,000 blanks.
    size_t i = 0;
    skipBlanks(text, i);
    const int a = dimensionAt(text, i);
    skipBlanks(text, i);
    const bool x = i < text.size() && (text[i] == 'x' || text[i] == 'X');
    if (x) ++i;
    skipBlanks(text, i);
    const int b = x && a >= 0 ? dimensionAt(text, i) : -1;
    skipBlanks(text, i);
    if (a < 0 || b < 0 || i != text.size())
        return "--size " + quotedValue(text) + ": expected WxH, e.g. 1280x720";
    if (a < r.minW || b < r.minH || a > r.maxSide || b > r.maxSide)
        return "--size " + quotedValue(text) + ": must be " + std::to_string(r.minW) + "x" +
               std::to_string(r.minH) + " to " + std::to_string(r.maxSide) + "x" +
               std::to_string(r.maxSide);
    w = a;
    h = b;
    return {};
}

bool parseRotationFlag(const char* command, const char* flag, const std::string& text, Quatd& out,
                       std::string& error) {
    const ParsedRotation r = parseRotation(text);
    if (!r.ok) {
        error = std::string(flag) + " " + quotedValue(text) + ": " + r.error;
        return false;
    }
    if (r.normalised) note(command, std::string(flag) + " " + r.note);
    out = r.q;
    return true;
}

std::string methodNameList() {
    std::vector<std::string> names;
    for (Method m : kMethods)
        names.emplace_back(methodName(m));
    return orList(names);
}

bool parseMethodFlags(const std::vector<std::string>& names, std::vector<Method>& out,
                      std::string& error) {
    out.clear();
    for (const std::string& n : names) {
        const auto m = parseMethod(n);
        if (!m) {
            error = "--method: unknown method " + quotedValue(n) + " (expected " +
                    methodNameList() + ")";
            return false;
        }
        // Named twice is shown once (5,000 --method slerp: one curve, not 5,000).
        if (std::find(out.begin(), out.end(), *m) == out.end()) out.push_back(*m);
    }
    return true;
}

std::string parseViewsFlag(const std::string& text, ViewSet& views) {
    std::string error;
    const std::optional<ViewSet> v = viewsFromList(text, views, error);
    if (!v) return "--views " + quotedValue(text) + ": " + error;
    views = *v;
    return "";
}

} // namespace slerpviz
