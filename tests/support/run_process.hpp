// Runs a program with arguments and an optional environment, capturing its exit code, stdout and
// stderr: what a course's own test suite sees when it calls slerpviz. The one process runner of
// the test suites (cli, render, app, hardening).
#pragma once

#include <string>
#include <vector>

namespace slerpviz::test {

struct ProcessResult {
    int exitCode = -1;   // -1: did not exit normally (signal)
    int signal = 0;      // the terminating signal, if any
    std::string out, err;
};

// env entries "NAME=value" are added to (or replace in) the current environment.
ProcessResult runProcess(const std::vector<std::string>& argv,
                         const std::vector<std::string>& env = {});

// The same through /bin/sh -c: for tests that want redirections, `cd`, or variables set before
// the command ("NAME=value cmd"). The caller quotes (shellQuote).
ProcessResult runShell(const std::string& command, const std::vector<std::string>& env = {});

// s in single quotes for /bin/sh, quotes inside it escaped.
std::string shellQuote(const std::string& s);

// The whole file's bytes; empty when it cannot be read.
std::string readWholeFile(const std::string& path);

// CI=true: where a check that needs root or a namespace must fail instead of skipping.
bool onCi();

} // namespace slerpviz::test
