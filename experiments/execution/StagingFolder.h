#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace hopperlab {

// Figures are drawn into a hidden folder beside the results and moved into
// place only when every figure and the results file are complete, so a
// failure halfway leaves the earlier set as it was. Renames within one
// folder tree are atomic.
void moveFigures(const std::filesystem::path& staging, const std::filesystem::path& outDir);

// Staging folders and half-written files an earlier run left when it was
// killed (its pid is gone): removed, with a note.
void removeLeftoversOfKilledRuns(const std::filesystem::path& outDir);

// Frames, panels and trajectories of an earlier run that this run did not
// write (`written`, relative to outDir): removed, so the folder holds one
// run's, and said so. Other files are left alone.
void removeStaleFrames(const std::filesystem::path& outDir, const std::vector<std::string>& written);

}  // namespace hopperlab
