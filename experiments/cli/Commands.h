#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cli/CommandSkeleton.h"
#include "execution/Provenance.h"
#include "experiment/Validation.h"

// Every command's flags (one *Args struct each) and its entry point; the
// exit codes and the pieces every command is built from are in
// CommandSkeleton.h.
namespace hopperlab {

struct RunCommandArgs {
    std::string experimentFile;
    std::string outDir;          // default: out/<experiment name>
    int jobs = 0;                // 0: all cores
    RunOverrides overrides;      // --samples, --duration
    bool quiet = false;
    std::optional<double> budgetHours;  // --budget; else HOPPERLAB_BUDGET_HOURS, else 24
    bool yes = false;                   // start even beyond the time or memory budget
    bool resume = false;                // keep the samples journalled by an interrupted run
    bool fresh = false;                 // discard them (without either, a journal with samples stops the run)
    // --point P --sample S: rerun that one sample alone, with its seed.
    std::optional<int> point;
    std::optional<int> sample;
    Provenance provenance;              // stamped into results.h5
};
int runCommand(const RunCommandArgs& args);

struct CheckCommandArgs {
    std::string experimentFile;
    RunOverrides overrides;  // --samples, --duration
    int jobs = 0;
    std::optional<double> budgetHours;
    int probes = 0;  // --probe K: measure the cost on K full samples (0: calibration only)
    std::string outDir;  // whose free disk the estimate compares with; default out/<experiment name>
};
int checkCommand(const CheckCommandArgs& args);

struct PlotCommandArgs {
    std::string resultsFile;
    std::string outDir;  // default: the results file's folder
    // An experiment file describing the same run (scene, run settings and
    // sweep equal to the stored ones) whose plots replace the stored
    // experiment's; "": draw the stored ones.
    std::string plotsFrom;
};
int plotCommand(const PlotCommandArgs& args);

// `accuracy`: the time-step accuracy study of an experiment file (studies/Accuracy.h).
struct AccuracyCommandArgs {
    std::string experimentFile;
    std::string outDir;  // default: out/<experiment name>
    int jobs = 0;        // 0: all cores
    RunOverrides overrides;  // --samples, --duration
    bool quiet = false;
};
int accuracyCommand(const AccuracyCommandArgs& args);

// `hopperlab factorial`: the verdict factorial from finished runs
// (VerdictFactorial.h). Reads the scans' and the confirmations' results
// files, prints and writes the cell table (factorial.md, factorial.csv),
// writes confirm/<cell slug>.yaml for every cell not yet confirmed, and, once
// the design is complete and confirmed, the main effects and two-factor
// interactions on the open flowrate and on the gains, with the figures.
struct FactorialCommandArgs {
    std::vector<std::string> scans;          // results.h5 of the scan files
    std::vector<std::string> confirmations;  // results.h5 of the confirmation files
    // factorial.csv of earlier summaries (FactorialRecord.h): the cells whose
    // results files are not at hand, with their numbers as recorded.
    std::vector<std::string> recorded;
    std::string outDir = "out/verdict_factorial";
    // --half-fraction minus|plus: -1 or +1, the cells of I = -ABCDE or
    // +ABCDE alone (VerdictFactorial.h halfFraction); 0: every cell.
    int halfFraction = 0;
};
int factorialCommand(const FactorialCommandArgs& args);

// `hopperlab angles`: a reading's best obstacle against the hopper angle
// from the records of its parts (AngleStudy.h), one experiment file per
// reading and angle: angles.md, angles.csv and the figures (AngleReport.h).
struct AnglesCommandArgs {
    std::vector<std::string> parts;  // the parts' experiment files
    // The folder holding each part's record, <stem>/points.csv and
    // <stem>/factorial.csv; "": record/ beside each part's file.
    std::string recordsDir;
    std::string referencesFile;      // published values for the figures (loadReferenceSet); "": none
    std::string outDir = "out/angles";
};
int anglesCommand(const AnglesCommandArgs& args);

// `optimize`: the obstacle diameter or height with the highest flowrate
// within a budget of samples, against no obstacle (OptimizeCommand.cpp).
struct OptimizeCommandArgs {
    std::string experimentFile;
    std::string over = "diameter";  // or "height"
    std::string range;              // "LO:HI" in m; empty: 1:3 for D, 1.5:6 for H, narrowed to what fits
    int budget = 64;                // samples in all, the no-obstacle reference included
    int samplesPerPoint = 4;
    std::optional<double> duration;
    std::optional<double> angle;    // overrides hopper.angle
    int jobs = 0;                   // 0: all cores
    std::string outDir;             // default: out/<experiment name>/optimize-<over>
    bool quiet = false;
    std::optional<double> maxHours; // time budget as for run's --budget
    bool yes = false;
    bool resume = false;            // keep the samples journalled by an interrupted search
    bool fresh = false;             // discard them (without either, a journal with samples stops the search)
    Provenance provenance;          // stamped into optimize.h5
};
int optimizeCommand(const OptimizeCommandArgs& args);

// `export`: a results file as a CSV table (Export.h).
struct ExportCommandArgs {
    std::string resultsFile;
    bool perPoint = false;  // one row per point instead of per (point, sample)
    std::string outFile;    // empty or "-": standard output
};
int exportCommand(const ExportCommandArgs& args);

// `movie`: a run's snapshot series of one (point, sample) as a film
// (MovieCommand.cpp; AnimatedPng.h).
struct MovieCommandArgs {
    std::string runDir;   // the run's --out, holding snapshots/
    int point = 0;
    int sample = 0;
    int fps = 25;
    std::string format;   // "mp4" (through ffmpeg) or "apng"; empty: mp4 when ffmpeg is on PATH
    std::string outFile;  // default: <runDir>/movie_point<P>_sample<S>.{mp4,png}
};
int movieCommand(const MovieCommandArgs& args);

struct BenchCommandArgs {
    double duration = 60.0;
};
int benchCommand(const BenchCommandArgs& args);

}  // namespace hopperlab
