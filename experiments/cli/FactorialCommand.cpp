#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/Commands.h"
#include "execution/DurableFile.h"
#include "execution/OutputLock.h"
#include "execution/OutputPlan.h"
#include "figures/FactorialReport.h"
#include "results/FactorialRecord.h"
#include "results/ResultsFile.h"
#include "results/VerdictFactorial.h"

namespace hopperlab {

namespace fs = std::filesystem;

int factorialCommand(const FactorialCommandArgs& args) {
    FactorialReportInput report;
    report.scanFiles = args.scans.size();
    report.confirmationFiles = args.confirmations.size();
    if (args.scans.empty() && args.recorded.empty()) {
        std::fprintf(stderr, "error: give the scans' results.h5, or an earlier summary's factorial.csv with --recorded "
                             "(hopperlab factorial --help)\n");
        return kExitBadInput;
    }
    try {
        std::vector<StoredResults> scans, confirmations;
        for (const std::string& p : args.scans) scans.push_back(readResults(p));
        for (const std::string& p : args.confirmations) confirmations.push_back(readResults(p));
        report.cells = gainCells(scans, args.scans);
        std::vector<GainCell> recorded;
        for (const std::string& p : args.recorded) {
            const std::vector<GainCell> table = readFactorialCsv(p);
            recorded.insert(recorded.end(), table.begin(), table.end());
            report.recordedTables += (report.recordedTables.empty() ? "" : ", ") + p;
        }
        if (!args.recorded.empty()) {
            const int added = addRecordedCells(report.cells, recorded);
            std::printf("%d cell(s) from %zu recorded table(s), %zu replaced by the scans given\n", added,
                        args.recorded.size(), recorded.size() - std::size_t(added));
        }
        applyConfirmations(report.cells, confirmations, args.confirmations);
        if (args.halfFraction != 0) {
            report.cells = halfFraction(report.cells, args.halfFraction, &report.outside);
            report.fraction = halfFractionName(args.halfFraction);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    std::unique_ptr<OutputLock> lock;  // held to the end
    try {
        // Every file it will write, checked before it writes any: none may be
        // one of the files it reads, another run's record, a folder or a link.
        const fs::path out(args.outDir);
        OutputPlan plan("--out");
        for (const auto* files : {&args.scans, &args.confirmations, &args.recorded})
            for (const std::string& f : *files) plan.input(f);
        for (const std::string& name : factorialReportFiles()) plan.file((out / name).string());
        plan.folder((out / "confirm").string());
        for (const GainCell& c : report.cells)
            if (!c.confirmed && !c.recorded) plan.file((out / "confirm" / (c.slug + ".yaml")).string());
        lock = prepareOutputFolder(args.outDir, "factorial", plan);
        createFolder((out / "confirm").string());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        const fs::path out(args.outDir);
        std::printf("%s", factorialCellTable(report.cells).c_str());
        if (!report.fraction.empty())
            std::printf("(the half fraction %s; %zu measured cell(s) outside it)\n", report.fraction.c_str(),
                        report.outside.size());
        // Every scanned cell of the fraction not yet confirmed gets its
        // confirmation file; a recorded one has no scan to write it from.
        int unconfirmed = 0;
        for (const GainCell& c : report.cells) {
            if (c.confirmed) continue;
            if (c.recorded) {
                std::printf("\ncell %s is recorded unconfirmed: run its scan again to confirm it\n", c.label.c_str());
                continue;
            }
            ++unconfirmed;
            writeFileReplacing((out / "confirm" / (c.slug + ".yaml")).string(),
                               confirmationYaml(c, "verdict_factorial_confirm_" + c.slug));
        }
        if (unconfirmed)
            std::printf("\n%d cell(s) to confirm: hopperlab run %s/confirm/CELL.yaml, then pass each results.h5 "
                        "with --confirmed\n", unconfirmed, args.outDir.c_str());
        const std::string notYet = writeFactorialReport(report, args.outDir);
        if (!notYet.empty()) std::printf("%s\n", notYet.c_str());
        std::printf("wrote %s/factorial.md and factorial.csv\n", args.outDir.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    return kExitDone;
}

}  // namespace hopperlab
