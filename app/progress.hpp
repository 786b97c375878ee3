// The progress of a long job on stderr: frames done, frames a second and the time left. On a
// terminal one line rewritten in place (at most 10 times a second); elsewhere nothing, unless
// asked for (--progress), and then a line a second, for a log.
#pragma once

#include <string>

namespace slerpviz {

class Progress {
public:
    // shown: print at all (progressShown()); total: the frames the job makes.
    Progress(const char* command, int total, bool shown);
    void frameDone(); // one more frame made
    void finish();    // the closing line (on a terminal it ends the updated one)

private:
    void print(bool last);
    const char* command_;
    int total_, done_ = 0;
    bool shown_, terminal_;
    double start_, lastPrint_ = -1.0;
    size_t lastLength_ = 0;
};

// --progress, or stderr a terminal and no --quiet.
bool progressShown(bool asked);

} // namespace slerpviz
