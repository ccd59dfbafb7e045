#pragma once
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {

// A finished run to point the later commands at: two points (no obstacle,
// D = 2 m), 2 samples of 2.5 s, two snapshots of point 0 sample 0 and the
// flowrate plot; a few seconds on 2 threads.
inline std::string finishedRunYaml(const std::string& name, const std::string& rest = "") {
    return "name: " + name + R"(
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
outputs:
  snapshots: {times: [1.5, 2], points: [0], samples: [0], size: [128, 200]}
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter}
)" + rest;
}

// The record `angles` reads of a finished scan (`scanResults`, its
// results.h5), as a study makes it: the factorial into `record`, its one
// cell confirmed by running the confirmation file it wrote into
// `confirmed`, the factorial again with it, and the per-point table.
inline void recordConfirmedScan(const std::filesystem::path& scanResults, const std::filesystem::path& record,
                                const std::filesystem::path& confirmed) {
    ASSERT_EQ(runHopperlab({"factorial", scanResults.string(), "--out", record.string()}).exitCode, 0);
    const std::filesystem::path confirmation = *std::filesystem::directory_iterator(record / "confirm");
    ASSERT_EQ(runHopperlab({"run", confirmation.string(), "--out", confirmed.string(), "--quiet"}).exitCode, 0);
    ASSERT_EQ(runHopperlab({"factorial", scanResults.string(), "--confirmed", (confirmed / "results.h5").string(),
                            "--out", record.string()})
                  .exitCode,
              0);
    ASSERT_EQ(
        runHopperlab({"export", scanResults.string(), "--per-point", "-o", (record / "points.csv").string()}).exitCode,
        0);
}

// Every file under `dir` (recursively) with its whole content, to compare
// a folder before and after a command byte for byte.
inline std::map<std::string, std::string> folderContents(const std::filesystem::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.is_regular_file())
            files[std::filesystem::relative(entry.path(), dir).string()] = readFile(entry.path().string());
    return files;
}

// A run folder no ordinary user may write into (the files in it as well),
// for commands started with Launch::unprivileged; readable by everyone.
inline void makeReadOnly(const std::filesystem::path& dir) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        ::chmod(entry.path().c_str(), entry.is_directory() ? 0555 : 0444);
    ::chmod(dir.c_str(), 0555);
}

}  // namespace hopperlab::testing
