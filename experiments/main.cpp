#include <CLI/CLI.hpp>

#include "AccuracyCommand.h"
#include "Commands.h"
#include "FactorialCommand.h"

// The command line (CLI11: subcommands, --help on each, typed options and
// their validation come for free and read the same as every other CLI11 tool).
int main(int argc, char** argv) {
    using namespace hopperlab;
    CLI::App app{"hopperlab: 2D DEM experiments of discs flowing through a hopper"};
    app.require_subcommand(1);

    RunCommandArgs run;
    auto* runCmd = app.add_subcommand("run", "Run an experiment and write results.h5 and its table");
    runCmd->add_option("file", run.experimentFile, "Experiment YAML file")->required();
    runCmd->add_option("--out", run.outDir, "Output folder (default: out/<experiment name>)");
    runCmd->add_option("--jobs,-j", run.jobs, "Threads (default: all cores); results do not depend on it")
        ->check(CLI::PositiveNumber);
    runCmd->add_option("--samples", run.samples, "Override run.samples")->check(CLI::PositiveNumber);
    runCmd->add_option("--duration", run.duration, "Override run.duration (s)")->check(CLI::PositiveNumber);
    runCmd->add_flag("--quiet,-q", run.quiet, "No progress line");
    runCmd->add_option("--budget", run.budgetHours,
                       "Refuse a run estimated to take longer (hours; default $HOPPERLAB_BUDGET_HOURS or 24)")
        ->check(CLI::PositiveNumber);
    runCmd->add_flag("--resume", run.resume,
                     "Keep the samples an interrupted run of the same experiment finished; run the rest");
    runCmd->add_flag("--yes,-y", run.yes, "Start even if the time or memory estimate exceeds the budget");

    CheckCommandArgs check;
    auto* checkCmd = app.add_subcommand(
        "check", "Validate an experiment; print the resolved scene, A, A/d, t_c, dt, steps and cost");
    checkCmd->add_option("file", check.experimentFile, "Experiment YAML file")->required();
    checkCmd->add_option("--samples", check.samples, "Override run.samples")->check(CLI::PositiveNumber);
    checkCmd->add_option("--duration", check.duration, "Override run.duration (s)")->check(CLI::PositiveNumber);
    checkCmd->add_option("--jobs,-j", check.jobs, "Threads the estimate assumes")->check(CLI::PositiveNumber);
    checkCmd->add_option("--budget", check.budgetHours, "Time budget to compare with (hours), as for run")
        ->check(CLI::PositiveNumber);
    checkCmd->add_option("--probe", check.probes,
                         "Measure the cost: run sample 0 of K points spread over the sweep in full, on --jobs "
                         "threads, and scale their cost per particle-step to every point and sample")
        ->check(CLI::Range(1, 100000));

    PlotCommandArgs plot;
    auto* plotCmd = app.add_subcommand("plot", "Redraw every plot of a results file, without simulating");
    plotCmd->add_option("results", plot.resultsFile, "results.h5 written by hopperlab run")->required();
    plotCmd->add_option("--out", plot.outDir, "Output folder (default: the results file's folder)");

    AccuracyCommandArgs accuracy;
    auto* accuracyCmd = app.add_subcommand(
        "accuracy", "Flowrate and collision error against dt, integrator and cost (the file's accuracy: section)");
    accuracyCmd->add_option("file", accuracy.experimentFile, "Experiment YAML file with an accuracy: section")
        ->required();
    accuracyCmd->add_option("--out", accuracy.outDir, "Output folder (default: out/<experiment name>)");
    accuracyCmd->add_option("--jobs,-j", accuracy.jobs, "Threads (default: all cores)")->check(CLI::PositiveNumber);
    accuracyCmd->add_option("--samples", accuracy.samples, "Override run.samples")->check(CLI::PositiveNumber);
    accuracyCmd->add_option("--duration", accuracy.duration, "Override run.duration (s)")->check(CLI::PositiveNumber);
    accuracyCmd->add_flag("--quiet,-q", accuracy.quiet, "No progress line");

    OptimizeCommandArgs optimize;
    auto* optimizeCmd = app.add_subcommand(
        "optimize", "Search the obstacle diameter or height for the highest flowrate within a budget of samples, "
                    "and compare the best with no obstacle");
    optimizeCmd->add_option("file", optimize.experimentFile, "Experiment YAML file (its scene; an obstacle sweep is ignored)")
        ->required();
    optimizeCmd->add_option("--over", optimize.over, "The parameter searched (default: diameter)")
        ->check(CLI::IsMember({"diameter", "height"}));
    optimizeCmd->add_option("--range", optimize.range,
                            "LO:HI in m (default 1:3 for the diameter, 1.5:6 for the height, narrowed to obstacles that fit)");
    optimizeCmd->add_option("--budget", optimize.budget,
                            "Samples in all, the no-obstacle reference included; never exceeded (default 64)")
        ->check(CLI::PositiveNumber);
    optimizeCmd->add_option("--samples-per-point", optimize.samplesPerPoint,
                            "Samples of each new point (default 4, at least 2)")
        ->check(CLI::Range(2, 1000000));
    optimizeCmd->add_option("--duration", optimize.duration, "Override run.duration (s)")->check(CLI::PositiveNumber);
    optimizeCmd->add_option("--angle", optimize.angle, "Override hopper.angle (degrees from the vertical)");
    optimizeCmd->add_option("--jobs,-j", optimize.jobs, "Threads (default: all cores); results do not depend on it")
        ->check(CLI::PositiveNumber);
    optimizeCmd->add_option("--out", optimize.outDir, "Output folder (default: out/<experiment name>/optimize-<over>)");
    optimizeCmd->add_flag("--quiet,-q", optimize.quiet, "No progress lines");
    optimizeCmd->add_option("--max-hours", optimize.maxHours,
                            "Refuse a search estimated to take longer (hours; default $HOPPERLAB_BUDGET_HOURS or 24)")
        ->check(CLI::PositiveNumber);
    optimizeCmd->add_flag("--yes,-y", optimize.yes, "Start even if the time estimate exceeds --max-hours");

    BenchCommandArgs bench;
    auto* benchCmd = app.add_subcommand(
        "bench", "Particle-steps per second on the default scene, one thread, and one sample's wall time");
    benchCmd->add_option("--duration", bench.duration, "Simulated seconds (default 60)")
        ->check(CLI::PositiveNumber);

    FactorialCommandArgs factorial;
    auto* factorialCmd = app.add_subcommand(
        "factorial", "The verdict factorial from finished scans: per cell the gain of the best obstacle over none, "
                     "the confirmation files to re-measure it with fresh seeds, and the effects of each detail");
    factorialCmd->add_option("scans", factorial.scans, "results.h5 of the scan files")->required();
    factorialCmd->add_option("--confirmed", factorial.confirmations, "results.h5 of finished confirmation runs");
    factorialCmd->add_option("--out", factorial.outDir, "Output folder (default: out/verdict_factorial)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitDone : kExitBadInput;
    }
    if (*runCmd) return runCommand(run);
    if (*checkCmd) return checkCommand(check);
    if (*plotCmd) return plotCommand(plot);
    if (*accuracyCmd) return accuracyCommand(accuracy);
    if (*optimizeCmd) return optimizeCommand(optimize);
    if (*factorialCmd) return factorialCommand(factorial);
    return benchCommand(bench);
}
