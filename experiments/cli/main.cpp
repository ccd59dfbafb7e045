#include <CLI/CLI.hpp>
#include <malloc.h>

#include <cstdio>
#include <map>
#include <string>

#include "cli/CommandLineChecks.h"
#include "cli/Commands.h"
#include "cli/ManPage.h"
#include "cli/QuietOutput.h"

namespace {

#ifdef HOPPERLAB_WITH_MPI
constexpr bool kBuiltWithMpi = true;
#else
constexpr bool kBuiltWithMpi = false;
#endif

}  // namespace

// The command line (CLI11: subcommands, --help on each, typed options and
// their validation come for free and read the same as every other CLI11 tool).
int main(int argc, char** argv) {
    using namespace hopperlab;
    // Every figure allocates its pixel buffers anew (a 700 x 1400 frame: 4 MB
    // RGBA, 3 MB RGB). Above glibc's default threshold (128 KiB, adapting
    // up to 32 MiB) each is mmapped and unmapped, so a 25-per-second series
    // spends a quarter of its drawing time faulting fresh pages in. Kept on
    // the heap, they are reused: 126,910 page faults and 6.9 s of CPU for
    // 201 default-scene frames became 12,722 and 5.3 s.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    CLI::App app{"hopperlab: 2D DEM experiments of discs flowing through a hopper"};
    app.require_subcommand(1);
    app.add_flag("--version")->description("Print the version, the git commit, the compiler and whether MPI is in");
    // Every parse error on one line, with where to read on.
    app.failure_message([](const CLI::App* a, const CLI::Error& e) {
        std::string where = "hopperlab";
        for (const CLI::App* sub : a->get_subcommands()) where += " " + sub->get_name();
        return "error: " + std::string(e.what()) + " (" + where + " --help)\n";
    });
    const CLI::Validator jobsRange = numberIn(1, kMaxJobsFlag, "a whole number of threads", true);
    const CLI::Validator samplesRange = numberIn(1, 1e6, "a whole number of samples", true);
    const CLI::Validator durationRange = numberIn(1e-6, 1e7, "a number of simulated seconds");
    const CLI::Validator hoursRange = numberIn(1e-9, 1e6, "a number of hours");
    // --samples and --duration, the same for every command that runs (or
    // estimates) an experiment file's samples.
    auto addOverrideOptions = [&](CLI::App* command, RunOverrides& overrides) {
        command->add_option("--samples", overrides.samples, "Override run.samples")->check(samplesRange);
        command->add_option("--duration", overrides.duration, "Override run.duration (s)")->check(durationRange);
    };

    RunCommandArgs run;
    auto* runCmd = app.add_subcommand("run", "Run an experiment and write results.h5 and its table");
    runCmd->add_option("file", run.experimentFile, "Experiment YAML file, or - to read it from standard input")
        ->required();
    runCmd->add_option("--out,-o", run.outDir, "Output folder (default: out/<experiment name>)");
    runCmd->add_option("--jobs,-j", run.jobs, "Threads (default: all cores); results do not depend on it")
        ->check(jobsRange);
    addOverrideOptions(runCmd, run.overrides);
    runCmd->add_flag("--quiet,-q", run.quiet, "Print nothing unless the run fails");
    runCmd->add_option("--budget", run.budgetHours,
                       "Refuse a run estimated to take longer (hours; default $HOPPERLAB_BUDGET_HOURS or 24)")
        ->check(hoursRange);
    runCmd->add_flag("--resume", run.resume,
                     "Keep the samples an interrupted run of the same experiment finished; run the rest");
    runCmd->add_flag("--fresh", run.fresh,
                     "Discard the samples an interrupted run finished (its journal) and start again")
        ->excludes("--resume");
    runCmd->add_flag("--yes,-y", run.yes, "Start even if the time or memory estimate exceeds the budget");
    runCmd->add_option("--point", run.point,
                       "With --sample: rerun sample S of point P alone, with its seed (default --out: "
                       "out/<experiment name>/point<P>_sample<S>)")
        ->check(numberIn(0, 1e9, "a point index from 0", true));
    runCmd->add_option("--sample", run.sample, "With --point: the sample to rerun")
        ->check(numberIn(0, 1e9, "a sample index from 0", true));
    runCmd->get_option("--point")->needs("--sample");
    runCmd->get_option("--sample")->needs("--point");

    CheckCommandArgs check;
    auto* checkCmd = app.add_subcommand(
        "check", "Validate an experiment; print the resolved scene, A, A/d, t_c, dt, steps and cost");
    checkCmd->add_option("file", check.experimentFile, "Experiment YAML file, or - to read it from standard input")
        ->required();
    addOverrideOptions(checkCmd, check.overrides);
    checkCmd->add_option("--jobs,-j", check.jobs, "Threads the estimate assumes")->check(jobsRange);
    checkCmd->add_option("--budget", check.budgetHours, "Time budget to compare with (hours), as for run")
        ->check(hoursRange);
    checkCmd->add_option("--out,-o", check.outDir,
                         "Output folder whose free disk space the estimate compares with (default: out/<experiment "
                         "name>); nothing is written there");
    checkCmd->add_option("--probe", check.probes,
                         "Measure the cost: run sample 0 of K points spread over the sweep in full, on --jobs "
                         "threads, and scale their cost per particle-step to every point and sample")
        ->check(numberIn(1, 100000, "a whole number of probes", true));

    PlotCommandArgs plot;
    auto* plotCmd = app.add_subcommand("plot", "Redraw every plot of a results file, without simulating");
    plotCmd->add_option("results", plot.resultsFile,
                       "results.h5 written by hopperlab run (a file: HDF5 is not read from standard input)")
        ->required()
        ->check(notStandardInput("a results.h5 file"));
    plotCmd->add_option("--out,-o", plot.outDir, "Output folder (default: the results file's folder)");
    plotCmd->add_option("--plots-from", plot.plotsFrom,
                        "An experiment file of the same run whose outputs.plots to draw instead of the stored ones "
                        "(e.g. with reference flowrates added after the run; '-': standard input)");

    AccuracyCommandArgs accuracy;
    auto* accuracyCmd = app.add_subcommand(
        "accuracy", "Flowrate and collision error against dt, integrator and cost (the file's accuracy: section)");
    accuracyCmd->add_option("file", accuracy.experimentFile,
                            "Experiment YAML file with an accuracy: section ('-': standard input)")
        ->required();
    accuracyCmd->add_option("--out,-o", accuracy.outDir, "Output folder (default: out/<experiment name>)");
    accuracyCmd->add_option("--jobs,-j", accuracy.jobs, "Threads (default: all cores)")->check(jobsRange);
    addOverrideOptions(accuracyCmd, accuracy.overrides);
    accuracyCmd->add_flag("--quiet,-q", accuracy.quiet, "Print nothing unless the study fails");

    OptimizeCommandArgs optimize;
    auto* optimizeCmd = app.add_subcommand(
        "optimize", "Search the obstacle diameter or height for the highest flowrate within a budget of samples, "
                    "and compare the best with no obstacle");
    optimizeCmd->add_option("file", optimize.experimentFile,
                            "Experiment YAML file (its scene; an obstacle sweep is ignored; '-': standard input)")
        ->required();
    optimizeCmd->add_option("--over", optimize.over, "The parameter searched (default: diameter)")
        ->check(CLI::IsMember({"diameter", "height"}));
    optimizeCmd->add_option("--range", optimize.range,
                            "LO:HI in m (default 1:3 for the diameter, 1.5:6 for the height, narrowed to obstacles that fit)");
    optimizeCmd->add_option("--budget", optimize.budget,
                            "Samples in all, the no-obstacle reference included; never exceeded (default 64)")
        ->check(numberIn(1, 1e7, "a whole number of samples", true));
    optimizeCmd->add_option("--samples-per-point", optimize.samplesPerPoint,
                            "Samples of each new point (default 4, at least 2)")
        ->check(numberIn(2, 1e6, "a whole number of samples", true));
    optimizeCmd->add_option("--duration", optimize.duration, "Override run.duration (s)")->check(durationRange);
    optimizeCmd->add_option("--angle", optimize.angle, "Override hopper.angle (degrees from the vertical)")
        ->check(numberIn(0, 90, "an angle in degrees from the vertical"));
    optimizeCmd->add_option("--jobs,-j", optimize.jobs, "Threads (default: all cores); results do not depend on it")
        ->check(jobsRange);
    optimizeCmd->add_option("--out,-o", optimize.outDir, "Output folder (default: out/<experiment name>/optimize-<over>)");
    optimizeCmd->add_flag("--quiet,-q", optimize.quiet, "Print nothing unless the search fails");
    optimizeCmd->add_option("--max-hours", optimize.maxHours,
                            "Refuse a search estimated to take longer (hours; default $HOPPERLAB_BUDGET_HOURS or 24)")
        ->check(hoursRange);
    optimizeCmd->add_flag("--yes,-y", optimize.yes, "Start even if the time estimate exceeds --max-hours");
    optimizeCmd->add_flag("--resume", optimize.resume,
                          "Keep the samples journalled by an interrupted search (OUT/optimize.h5.journal)");
    optimizeCmd->add_flag("--fresh", optimize.fresh, "Discard the samples journalled by an interrupted search")
        ->excludes("--resume");

    BenchCommandArgs bench;
    auto* benchCmd = app.add_subcommand(
        "bench", "Particle-steps per second on the default scene, one thread, and one sample's wall time");
    benchCmd->add_option("--duration", bench.duration,
                         "Simulated seconds, more than the 5 s warm-up (default 60)")
        ->check(numberAbove(5, 3600, "a number of simulated seconds"));

    ExportCommandArgs exportArgs;
    auto* exportCmd = app.add_subcommand(
        "export", "A results file as a CSV table: one row per (point, sample), or per point with --per-point");
    exportCmd->add_option("results", exportArgs.resultsFile,
                          "results.h5 written by hopperlab run (a file: HDF5 is not read from standard input)")
        ->required()
        ->check(notStandardInput("a results.h5 file"));
    exportCmd->add_flag("--csv")->description("The format (CSV, the only one; the default)");
    exportCmd->add_flag("--per-point", exportArgs.perPoint,
                        "One row per point: mean, standard error and band averages, as results.h5 stores them");
    exportCmd->add_option("--out,-o", exportArgs.outFile, "Write the table here (default: standard output)");

    MovieCommandArgs movie;
    auto* movieCmd = app.add_subcommand(
        "movie", "A run's snapshot series of one point and sample as a film: MP4 through ffmpeg, or an animated PNG");
    movieCmd->add_option("dir", movie.runDir, "The run's output folder (it holds snapshots/)")
        ->required()
        ->check(notStandardInput("a run's output folder"));
    movieCmd->add_option("--point", movie.point, "The point (default 0)")
        ->check(numberIn(0, 1e9, "a point index from 0", true));
    movieCmd->add_option("--sample", movie.sample, "The sample (default 0)")
        ->check(numberIn(0, 1e9, "a sample index from 0", true));
    movieCmd->add_option("--fps", movie.fps, "Frames per second, 1 to 1000, each snapshot one frame (default 25)")
        ->check(numberIn(1, 1000, "a whole number of frames per second", true));
    movieCmd->add_option("--format", movie.format,
                         "mp4 (needs ffmpeg) or apng (default: from --out's extension, else mp4 if ffmpeg is on PATH)")
        ->check(CLI::IsMember({"mp4", "apng"}));
    movieCmd->add_option("--out,-o", movie.outFile, "The film (default: DIR/movie_point<P>_sample<S>.mp4 or .png)");

    FactorialCommandArgs factorial;
    auto* factorialCmd = app.add_subcommand(
        "factorial", "The verdict factorial from finished scans: per cell the gain of the best obstacle over none, "
                     "the confirmation files to re-measure it with fresh seeds, and the effects of each detail");
    factorialCmd->add_option("scans", factorial.scans,
                             "results.h5 of the scan files (none: the cells of --recorded alone)");
    factorialCmd->add_option("--confirmed", factorial.confirmations, "results.h5 of finished confirmation runs");
    factorialCmd->add_option("--recorded", factorial.recorded,
                             "factorial.csv of an earlier summary: its cells stand in for scans not at hand (a scan "
                             "given replaces its cell's row)");
    factorialCmd->add_option("--out,-o", factorial.outDir, "Output folder (default: out/verdict_factorial)");
    factorialCmd
        ->add_option("--half-fraction", factorial.halfFraction,
                     "Estimate the effects from the half fraction I = -ABCDE (minus) or +ABCDE (plus) alone, A..E the "
                     "factors in order (wall thickness, wall friction, refill, disc friction, damping mass); the "
                     "other measured cells are listed apart")
        ->transform(CLI::CheckedTransformer(std::map<std::string, int>{{"minus", -1}, {"plus", 1}}));

    AnglesCommandArgs angles;
    auto* anglesCmd = app.add_subcommand(
        "angles", "A reading's best obstacle against the hopper angle from its parts' records (one experiment file "
                  "per angle, each with its points.csv and its confirmed factorial.csv): tables and figures");
    anglesCmd->add_option("parts", angles.parts, "The parts' experiment files")->required();
    anglesCmd->add_option("--records", angles.recordsDir,
                          "The folder of the records, one subfolder per part named as its file without .yaml "
                          "(default: record/ beside each part's file)");
    anglesCmd->add_option("--references", angles.referencesFile,
                          "A YAML file of published values to mark on the figures (lists optimum, gain, aperture)");
    anglesCmd->add_option("--out,-o", angles.outDir, "Output folder (default: out/angles)");

    const Provenance provenance = provenanceOfThisRun({argv, argv + argc}, kBuiltWithMpi);
    run.provenance = optimize.provenance = provenance;
    // Outside the command set, as --version is: the man page and the bash
    // completion, which `cmake --install` writes from these two.
    if (argc == 2 && std::string(argv[1]) == "--version") {
        std::fputs(versionText(provenance).c_str(), stdout);
        return kExitDone;
    }
    if (argc == 2 && std::string(argv[1]) == "--man") {
        std::fputs(manPage(app, provenance.version).c_str(), stdout);
        return kExitDone;
    }
    if (argc == 2 && std::string(argv[1]) == "--bash-completion") {
        std::fputs(bashCompletion(app).c_str(), stdout);
        return kExitDone;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (const std::string word = unknownWord(app, argc, argv); !word.empty()) {
            std::fprintf(stderr, "error: %s\n", word.c_str());
            return kExitBadInput;
        }
        const int code = app.exit(e);
        return code == 0 ? kExitDone : kExitBadInput;
    }
    auto chosenCommand = [&] {
        if (*runCmd) return runCommand(run);
        if (*checkCmd) return checkCommand(check);
        if (*plotCmd) return plotCommand(plot);
        if (*accuracyCmd) return accuracyCommand(accuracy);
        if (*optimizeCmd) return optimizeCommand(optimize);
        if (*factorialCmd) return factorialCommand(factorial);
        if (*anglesCmd) return anglesCommand(angles);
        if (*exportCmd) return exportCommand(exportArgs);
        if (*movieCmd) return movieCommand(movie);
        return benchCommand(bench);
    };
    QuietOutput output((*runCmd && run.quiet) || (*accuracyCmd && accuracy.quiet) || (*optimizeCmd && optimize.quiet));
    return output.finish(chosenCommand());
}
