// Shared CLI plumbing for the subcommands.
#include "cli_common.hpp"

#include "io/quote.hpp"

#include <algorithm>
#include <cstdio>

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
