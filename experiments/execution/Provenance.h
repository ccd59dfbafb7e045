#pragma once
#include <string>
#include <vector>

namespace hopperlab {

// Where a results file came from: the build that wrote it (version, git
// commit, compiler and flags, from BuildInfo.h at build time) and the run
// (when, on which host, with which command line). With the per-sample seeds
// of /samples/seed it is what "bit-identical" is checked against: the same
// commit, flags and seed give the same numbers (sim/README.md, "Time step").
struct Provenance {
    std::string version;      // CMake's project version, "0.15.0"
    std::string commit;       // 12 hex digits, "unknown" outside git
    bool dirty = false;       // the tree had uncommitted changes when built
    std::string compiler;     // "GNU 12.2.0"
    std::string buildType;    // "Release"
    std::string flags;        // the C++ flags ("-O3 -DNDEBUG ... -march=native")
    bool mpi = false;         // built with MPI task sharing
    std::string created;      // UTC, ISO 8601: "2026-12-15T08:40:00Z"
    std::string host;
    std::string commandLine;  // argv joined, each word quoted where the shell would need it
};

// This build's provenance, stamped with the current time and host and the
// given command line. `mpi` is the executable's (only it links MPI).
Provenance provenanceOfThisRun(const std::vector<std::string>& arguments, bool mpi);

// `hopperlab --version`: the version, commit, compiler, flags and MPI.
std::string versionText(const Provenance& p);

// A command line as a shell would take it back: words with spaces or
// quotes in single quotes.
std::string shellQuoted(const std::vector<std::string>& arguments);

}  // namespace hopperlab
