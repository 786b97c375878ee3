// Progress lines (see progress.hpp).
#include "progress.hpp"

#include "cli_common.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace slerpviz {
namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

std::string duration(double s) {
    char buf[32];
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%.0f s", std::ceil(s));
    else
        std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
    return buf;
}

} // namespace

bool progressShown(bool asked) {
    return asked || (::isatty(STDERR_FILENO) && !quiet());
}

Progress::Progress(const char* command, int total, bool shown)
    : command_(command), total_(total), shown_(shown), terminal_(::isatty(STDERR_FILENO) != 0),
      start_(now()) {}

void Progress::frameDone() {
    ++done_;
    if (!shown_) return;
    const double t = now();
    if (lastPrint_ >= 0 && t - lastPrint_ < (terminal_ ? 0.1 : 1.0)) return;
    lastPrint_ = t;
    print(false);
}

void Progress::finish() {
    if (shown_) print(true);
    shown_ = false;
}

void Progress::print(bool last) {
    const double elapsed = now() - start_;
    const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
    char line[160];
    if (last)
        std::snprintf(line, sizeof line, "slerpviz %s: %d frames in %.1f s, %.1f frames/s",
                      command_, done_, elapsed, rate);
    else
        std::snprintf(line, sizeof line, "slerpviz %s: frame %d of %d, %.1f frames/s, %s left",
                      command_, done_, total_, rate,
                      rate > 0 ? duration((total_ - done_) / rate).c_str() : "?");
    if (terminal_) {
        // Back to the line's start, and blanks over what a longer line before left.
        const std::string s(line);
        const size_t pad = lastLength_ > s.size() ? lastLength_ - s.size() : 0;
        std::fprintf(stderr, "\r%s%*s%s", line, int(pad), "", last ? "\n" : "");
        lastLength_ = s.size();
        setProgressLineOpen(!last);
    } else {
        std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
}

} // namespace slerpviz
