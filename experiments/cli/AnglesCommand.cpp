#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/Commands.h"
#include "execution/OutputLock.h"
#include "execution/OutputPlan.h"
#include "experiment/ExperimentLoader.h"
#include "figures/AngleReport.h"
#include "results/FactorialRecord.h"
#include "results/PointsRecord.h"

namespace hopperlab {

namespace fs = std::filesystem;

// Each part's record is <records>/<part file's stem>/: its points.csv and
// factorial.csv, as experiments/study/best_reading/run.sh leaves them.
int anglesCommand(const AnglesCommandArgs& args) {
    std::vector<AnglePart> parts;
    ReferenceSet references;
    try {
        for (const std::string& file : args.parts) {
            const Experiment e = loadExperiment(file);
            const fs::path records = args.recordsDir.empty() ? fs::path(file).parent_path() / "record"
                                                             : fs::path(args.recordsDir);
            const fs::path record = records / fs::path(file).stem();
            const std::string points = (record / "points.csv").string(), cells = (record / "factorial.csv").string();
            // The points first: a missing record is named by its points.csv.
            const std::vector<PointRow> rows = readPointsCsv(points);
            parts.push_back(anglePart(e, rows, readFactorialCsv(cells), points, cells));
            parts.back().record = record.string();
        }
        parts = sortedParts(std::move(parts));
        if (!args.referencesFile.empty()) references = loadReferenceSet(args.referencesFile);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    std::unique_ptr<OutputLock> lock;  // held to the end
    try {
        // Every file it will write, checked before it writes any.
        OutputPlan plan("--out");
        for (const std::string& file : args.parts) plan.input(file);
        for (const AnglePart& p : parts) {
            plan.input((fs::path(p.record) / "points.csv").string());
            plan.input((fs::path(p.record) / "factorial.csv").string());
        }
        if (!args.referencesFile.empty()) plan.input(args.referencesFile);
        for (const std::string& name : angleReportFiles(parts)) plan.file((fs::path(args.outDir) / name).string());
        lock = prepareOutputFolder(args.outDir, "angles", plan);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        writeAngleReport(parts, references, args.outDir);
        std::printf("%zu part(s); wrote %s/angles.md, angles.csv and the figures\n", parts.size(),
                    args.outDir.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    return kExitDone;
}

}  // namespace hopperlab
