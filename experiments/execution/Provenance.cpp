#include "execution/Provenance.h"

#include <unistd.h>

#include <ctime>

#include "BuildInfo.h"

namespace hopperlab {

namespace {

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

std::string hostName() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0) return "unknown";
    return name;
}

}  // namespace

Provenance provenanceOfThisRun(const std::vector<std::string>& arguments, bool mpi) {
    Provenance p;
    p.version = HOPPERLAB_VERSION;
    // BuildInfo.cmake writes "<commit>, dirty", "<commit>, clean" or "unknown".
    const std::string commit = HOPPERLAB_GIT_COMMIT;
    const auto comma = commit.find(',');
    p.commit = commit.substr(0, comma);
    p.dirty = comma != std::string::npos && commit.find("dirty", comma) != std::string::npos;
    p.compiler = HOPPERLAB_COMPILER;
    p.buildType = HOPPERLAB_BUILD_TYPE;
    p.flags = HOPPERLAB_CXX_FLAGS;
    p.mpi = mpi;
    p.created = utcNow();
    p.host = hostName();
    p.commandLine = shellQuoted(arguments);
    return p;
}

std::string versionText(const Provenance& p) {
    const std::string state = p.commit == "unknown" ? "" : p.dirty ? ", dirty" : ", clean";
    std::string text = "hopperlab " + p.version + " (git " + p.commit + state + ")\n";
    text += "compiler: " + p.compiler + "\n";
    text += "build type: " + p.buildType + ", flags: " + p.flags + "\n";
    text += std::string("MPI: ") + (p.mpi ? "yes" : "no") + "\n";
    return text;
}

std::string shellQuoted(const std::vector<std::string>& arguments) {
    std::string line;
    for (const std::string& word : arguments) {
        if (!line.empty()) line += ' ';
        const bool plain = !word.empty() && word.find_first_not_of(
                                                "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                "-_./=:,+@%") == std::string::npos;
        if (plain) {
            line += word;
            continue;
        }
        line += '\'';
        for (char c : word) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
        line += '\'';
    }
    return line;
}

}  // namespace hopperlab
