// Shared CLI plumbing for the subcommands.
#include "cli_common.hpp"

#include "io/quote.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>

namespace slerpviz {

int parseCli(CLI::App& app, int argc, char** argv) {
    app.set_version_flag("--version", std::string("slerpviz ") + SLERPVIZ_VERSION);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::fputs(app.help().c_str(), stdout);
        return kExitOk;
    } catch (const CLI::CallForVersion&) {
        std::printf("slerpviz %s\n", SLERPVIZ_VERSION);
        return kExitOk;
    } catch (const CLI::CallForAllHelp&) {
        std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
        return kExitUsage;
    }
    return -1;
}

namespace {
const char* activity = "starting";
} // namespace

void setActivity(const char* what) { activity = what; }
const char* currentActivity() { return activity; }

std::string parseThemeFlag(const std::string& text, Theme& out) {
    const std::optional<Theme> t = parseTheme(text);
    if (!t) return "--theme " + quotedValue(text) + ": expected " + themeNameList();
    out = *t;
    return {};
}

std::string parseSizeFlag(const std::string& text, int minW, int minH, int maxSide, int& w, int& h) {
    static const std::regex re(R"(^\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*$)");
    std::smatch m;
    if (!std::regex_match(text, m, re)) return "--size " + quotedValue(text) + ": expected WxH, e.g. 1280x720";
    const int a = std::stoi(m[1]), b = std::stoi(m[2]); // at most 5 digits: no overflow
    if (a < minW || b < minH || a > maxSide || b > maxSide)
        return "--size " + quotedValue(text) + ": must be " + std::to_string(minW) + "x" + std::to_string(minH) +
               " to " + std::to_string(maxSide) + "x" + std::to_string(maxSide);
    w = a;
    h = b;
    return {};
}

int fail(const char* command, int code, const std::string& message) {
    std::fprintf(stderr, "slerpviz %s: %s\n", command, message.c_str());
    return code;
}

bool parseRotationFlag(const char* command, const char* flag, const std::string& text, Quatd& out,
                       std::string& error) {
    const ParsedRotation r = parseRotation(text);
    if (!r.ok) {
        error = std::string(flag) + " " + quotedValue(text) + ": " + r.error;
        return false;
    }
    if (r.normalised) std::fprintf(stderr, "slerpviz %s: note: %s %s\n", command, flag, r.note.c_str());
    out = r.q;
    return true;
}

bool parseMethodFlags(const std::vector<std::string>& names, std::vector<Method>& out,
                      std::string& error) {
    out.clear();
    for (const std::string& n : names) {
        const auto m = parseMethod(n);
        if (!m) {
            error = "--method: unknown method " + quotedValue(n) + " (see --help)";
            return false;
        }
        // Named twice is shown once (5,000 --method slerp: one curve, not 5,000).
        if (std::find(out.begin(), out.end(), *m) == out.end()) out.push_back(*m);
    }
    return true;
}

} // namespace slerpviz
