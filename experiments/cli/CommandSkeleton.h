#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "execution/OutputLock.h"
#include "execution/OutputPlan.h"
#include "execution/SampleJournal.h"
#include "experiment/Experiment.h"

// The piece every command that simulates or writes is built from, in the
// order a command uses it: the MPI ranks, the threads, the budget gate, the
// output folder, the journal, the renderer, the exit code. A command file
// then reads top to bottom.
namespace hopperlab {

namespace mpi {
class Session;      // execution/MpiRunner.h, in builds with MPI
class Coordinator;
}

// Exit codes of every command.
constexpr int kExitDone = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// --jobs accepts 1 .. kMaxJobsFlag; more threads than kThreadsPerCore per
// core (or than the tasks that can run at once) are not started: they would
// only share the same cores.
constexpr int kMaxJobsFlag = 65536;
constexpr int kThreadsPerCore = 4;
// The threads a command runs: `requested` (0: every core), at most
// kThreadsPerCore per core, with a note on stderr when capped.
int defaultJobs(int requested);

// The body of a command: its exit code, or "error: <what>" on stderr and
// kExitBadInput for an InputError, kExitFailure for any other exception.
int runCommandBody(const std::function<int()>& body);

// How a command's budget gate speaks and what the user allowed.
struct BudgetGate {
    std::string subject = "this run";       // "this run", "this search": how the refusal starts
    std::string hoursFlag = "--budget";     // the flag that sets the time budget
    std::optional<double> hours;            // its value; else HOPPERLAB_BUDGET_HOURS, else 24
    bool yes = false;                       // --yes: start whatever the estimate
    std::string howToLower;                 // the inputs that make it smaller
};

// Whether to start work whose estimate exceeds the time budget, the memory
// available or the free disk of its output folder: with --yes, always; on a
// terminal, the user says; in a script or a batch job, no (a mistake must
// not hold a node for days, nor fill a shared disk). Returns the exit code
// to stop with, or nothing to go on. `work` is what will run (for a search,
// its whole budget of samples of a typical scene), on `jobs` threads here
// (they hold the discs in memory) and `threads` in all (every MPI rank's).
std::optional<int> checkBudget(const Experiment& work, int jobs, int threads, const std::string& outDir,
                               const BudgetGate& gate);

// The output folder must be writable before hours of simulation start, and
// this command's: created, locked (OutputLock.h, held until the returned
// lock is dropped) and write-tested before anything else is written there.
// Throws InputError naming --out, or OutputInUse when another command holds it.
std::unique_ptr<OutputLock> prepareOutputFolder(const std::string& dir, const std::string& command);
// The same, for a command that has planned every file it will write
// (OutputPlan.h): the plan is checked before the folder is made or locked,
// so a refusal leaves no trace, and again under the lock, for what another
// command changed meanwhile. Throws the plan's InputError.
std::unique_ptr<OutputLock> prepareOutputFolder(const std::string& dir, const std::string& command,
                                                const OutputPlan& plan);

// The journal at `path` (SampleJournal.h) for work described by `header`:
// with `resume` its samples are kept, with `fresh` discarded; without
// either, finished samples stop the command rather than be lost. Prints
// why and returns nullptr (exit kExitBadInput) when it cannot be used;
// otherwise notes any damage and how many samples it restores.
std::unique_ptr<SampleJournal> openSampleJournal(const std::string& path, const std::string& header, bool resume,
                                                 bool fresh);

// The renderer loaded before the simulation, not after it: "" when it is
// ready, else why it cannot be loaded.
std::string rendererProblem();

// Under mpirun/srun with several ranks: MPI starts here, before any thread,
// and `body` gets the session; alone, `body` gets nullptr. Several copies
// each believing it is alone are refused (they would all write the same files).
int withMpiRanks(const std::function<int(mpi::Session* session)>& body);

// The ranks of one job, as rank 0 reports them.
struct RankTeam {
    std::vector<std::string> hosts;
    std::vector<int> threadsByRank;
    int threads = 0;  // in all
};
// Collective, on every rank after loading: when any rank could not load
// its input, all stop (none is left waiting) and the error is printed
// once; returns that exit code. Otherwise sets this rank's `jobs` (by
// default the cores mpirun bound it to), fills `team` and warns about
// oversubscribed ranks. Only in builds with MPI.
std::optional<int> joinRanks(mpi::Session& session, const std::string& loadError, int requestedJobs, int& jobs,
                             RankTeam& team);
// Rank 0, after a failure: a worker may still wait for an answer that will
// not come, so every rank ends at once (the journal keeps every finished
// sample for --resume). Nothing when no worker waits (or without MPI).
void endRanksAfterFailure(mpi::Session* session, const mpi::Coordinator* coordinator);

// Rank 0, at the end: "rank R (host): N sample(s) on T thread(s)" for each
// rank; rank 0's are the `computed` samples less those the others sent
// back (`remote`, by rank; missing entries count 0).
void printSamplesByRank(const RankTeam& team, int computed, const std::vector<int>& remote);

}  // namespace hopperlab
