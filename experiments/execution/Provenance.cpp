#include "execution/Provenance.h"

#include "BuildInfo.h"
#include "execution/ThisHost.h"

namespace hopperlab {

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
