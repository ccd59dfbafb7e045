#include <cstdio>
#include <filesystem>

#include "cli/Commands.h"
#include "results/Export.h"
#include "experiment/OutputNames.h"
#include "execution/DurableFile.h"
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
    std::error_code ignored;
    if (fs::exists(args.outFile) && fs::equivalent(args.outFile, args.resultsFile, ignored)) {
        std::fprintf(stderr, "error: --out %s: is the results file itself; choose another name\n",
                     args.outFile.c_str());
        return kExitBadInput;
    }
    try {
        refuseNonRegularOutput(args.outFile);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: --out %s\n", e.what());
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
