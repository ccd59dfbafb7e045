#include <cstdio>
#include <filesystem>

#include "cli/Commands.h"
#include "results/Export.h"
#include "execution/DurableFile.h"
#include "execution/OutputPlan.h"
#include "results/ResultsFile.h"

namespace hopperlab {

namespace fs = std::filesystem;

// A results file as CSV, on standard output or into --out (written beside
// and renamed, never through a link, never over the results file itself).
int exportCommand(const ExportCommandArgs& args) {
    StoredResults results;
    try {
        results = readResults(args.resultsFile);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    const std::string csv = args.perPoint ? pointsCsv(results) : samplesCsv(results);
    if (args.outFile.empty() || args.outFile == "-") {
        if (std::fwrite(csv.data(), 1, csv.size(), stdout) != csv.size() || std::fflush(stdout) != 0) {
            std::perror("error: cannot write the table to standard output");
            return kExitFailure;
        }
        return kExitDone;
    }
    // Never over the results file itself, another run's record, a folder
    // or through a link.
    try {
        OutputPlan plan("--out");
        plan.input(args.resultsFile);
        plan.file(args.outFile);
        plan.check();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        writeFileReplacing(args.outFile, csv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    std::fprintf(stderr, "wrote %s\n", args.outFile.c_str());
    return kExitDone;
}

}  // namespace hopperlab
