#include "execution/StagingFolder.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "execution/DurableFile.h"

namespace hopperlab {

namespace fs = std::filesystem;

// Figures are drawn into a hidden folder beside the results and moved into
// place only when every figure and the results file are complete, so a
// failure halfway leaves the earlier set as it was. Renames within one
// folder tree are atomic.
void moveFigures(const fs::path& staging, const fs::path& outDir) {
    for (const auto& entry : fs::recursive_directory_iterator(staging)) {
        if (!entry.is_regular_file()) continue;
        const fs::path target = outDir / fs::relative(entry.path(), staging);
        createFolder(target.parent_path().string());
        fs::rename(entry.path(), target);
    }
}

// Staging folders and half-written files an earlier run left when it was
// killed (its pid is gone): removed, with a note.
void removeLeftoversOfKilledRuns(const fs::path& outDir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(outDir, ec)) {
        const std::string name = entry.path().filename().string();
        std::string::size_type at = std::string::npos;
        if (name.rfind(".hopperlab-staging-", 0) == 0)
            at = name.rfind('-') + 1;
        else if (name.rfind(".report.md.new-", 0) == 0)
            at = name.rfind('-') + 1;
        if (at == std::string::npos || at >= name.size()) continue;
        char* end = nullptr;
        const long pid = std::strtol(name.c_str() + at, &end, 10);
        if (*end != '\0' || pid <= 0 || pid == long(getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // still running (or not ours to judge)
        std::error_code removed;
        fs::remove_all(entry.path(), removed);
        if (!removed)
            std::fprintf(stderr, "note: removed %s, left by an earlier run that was killed (pid %ld)\n",
                         entry.path().string().c_str(), pid);
    }
}

// Frames, panels and trajectories of an earlier run that this run did not
// write (other times, points or samples): removed, so the folder holds one
// run's, and said so. Other files are left alone.
void removeStaleFrames(const fs::path& outDir, const std::vector<std::string>& written) {
    const std::set<std::string> kept(written.begin(), written.end());
    std::vector<fs::path> stale;
    auto isFrame = [](const std::string& name, const char* prefix) {
        return name.rfind(prefix, 0) == 0 && name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0 &&
               name.find("_t") != std::string::npos;
    };
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(outDir / "snapshots", ec))
        if (entry.is_regular_file() && isFrame(entry.path().filename().string(), "point") &&
            !kept.count("snapshots/" + entry.path().filename().string()))
            stale.push_back(entry.path());
    // Trajectories: trajectories/point<P>_sample<S>.h5, .xyz or .lammpstrj.
    for (const auto& entry : fs::directory_iterator(outDir / "trajectories", ec)) {
        const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
        if (entry.is_regular_file() && name.rfind("point", 0) == 0 && (ext == ".h5" || ext == ".xyz" || ext == ".lammpstrj") &&
            !kept.count("trajectories/" + name))
            stale.push_back(entry.path());
    }
    for (const auto& entry : fs::directory_iterator(outDir, ec))
        if (entry.is_regular_file() && isFrame(entry.path().filename().string(), "panel_sample") &&
            !kept.count(entry.path().filename().string()))
            stale.push_back(entry.path());
    std::size_t removed = 0;
    for (const fs::path& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
    if (removed > 0)
        std::fprintf(stderr, "note: removed %zu snapshot, panel or trajectory file(s) of an earlier run from %s (first: %s)\n",
                     removed, outDir.string().c_str(), stale.front().filename().string().c_str());
}

}  // namespace hopperlab
