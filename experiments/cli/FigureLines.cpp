#include "cli/FigureLines.h"

#include <filesystem>

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSnapshotFolder = "snapshots/";

bool isSnapshot(const std::string& name) { return name.rfind(kSnapshotFolder, 0) == 0; }

// "41 snapshots in OUT/snapshots/ (first ... last)", in the order drawn.
void printSnapshotLine(std::FILE* to, const std::string& outDir, const std::vector<std::string>& snapshots) {
    const auto bare = [](const std::string& name) { return name.substr(std::string(kSnapshotFolder).size()); };
    const std::string folder = (fs::path(outDir) / kSnapshotFolder).string();
    std::string names = bare(snapshots.front());
    if (snapshots.size() > 1) names += (snapshots.size() > 2 ? " ... " : ", ") + bare(snapshots.back());
    std::fprintf(to, "figures: %zu snapshot%s in %s (%s)\n", snapshots.size(), snapshots.size() == 1 ? "" : "s",
                 folder.c_str(), names.c_str());
}

}  // namespace

void printFigureLines(std::FILE* to, const std::string& outDir, const std::vector<std::string>& figures) {
    std::vector<std::string> snapshots;
    for (const std::string& name : figures)
        if (isSnapshot(name)) snapshots.push_back(name);
    if (!snapshots.empty()) printSnapshotLine(to, outDir, snapshots);
    for (const std::string& name : figures)
        if (!isSnapshot(name)) std::fprintf(to, "figure: %s\n", (fs::path(outDir) / name).string().c_str());
}

}  // namespace hopperlab
