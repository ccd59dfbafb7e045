#pragma once
#include <string>
#include <utility>
#include <vector>

namespace hopperlab::testing {

// The real hopperlab binary run as a child process, stdin from /dev/null
// (never a terminal, so it cannot ask), stdout and stderr kept apart.
struct Launch {
    std::string workingDir;                                   // empty: this process's
    std::vector<std::pair<std::string, std::string>> env;     // added to the environment
    long long fileSizeLimit = -1;                             // RLIMIT_FSIZE in bytes; SIGXFSZ ignored
    double killAfterSeconds = -1.0;                           // SIGKILL then, if still running
    // Run as user and group 65534 (nobody) when this process is root, so
    // that permission bits apply (root writes into a folder chmod a-w).
    bool unprivileged = false;
};

struct Outcome {
    int exitCode = -1;  // -1: killed by a signal
    std::string out, err;
};

Outcome runHopperlab(const std::vector<std::string>& args, const Launch& launch = {});

// Whether user nobody (Launch::unprivileged) can start the binary and read
// `folder`: not where a folder above either is closed to other users (a
// clone under /root); the tests that need it skip then, saying why.
bool unprivilegedCanRun(const std::string& folder);

// The whole file, or "" when missing.
std::string readFile(const std::string& path);

}  // namespace hopperlab::testing
