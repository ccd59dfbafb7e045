#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "execution/Runner.h"

// Sharing one experiment's (point, sample) tasks among MPI ranks. Rank 0
// coordinates: its main thread hands tasks to the other ranks one at a time
// as they ask (dynamic load balancing: a slow sample never holds up a
// queue), while its own threads work too, and it alone writes the results.
// Every rank runs --jobs threads. A sample's numbers depend only on
// (experiment, point, sample), so the file is bit-identical to a
// single-process run. Only MpiRunner.cpp includes mpi.h; only the main
// thread of each rank calls MPI.
//
// Messages, worker -> 0: [int32 task or -1][int32 wants another task]
// [uint64 hash of the resolved experiment][serialized SampleResult if task
// >= 0]; 0 -> worker: int32 task, or -1 for "no more". A worker asks once per
// free thread, then once per result it sends back, until it is told -1; it
// has then no task left to ask for and stops when its running samples are
// sent. Rank 0 serves until every worker was told -1 and every task it
// handed out came back.
namespace hopperlab::mpi {

// True when started by mpirun/mpiexec/srun with more than one rank.
bool launchedWithSeveralRanks();

class Session {
public:
    // MPI_Init_thread (MPI_THREAD_FUNNELED); argc/argv may be null.
    Session(int* argc = nullptr, char*** argv = nullptr);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }
    // This rank's host (MPI_Get_processor_name).
    std::string host() const;
    // Every rank's `value`, in rank order (collective: every rank must call it).
    std::vector<int> allGather(int value) const;
    std::vector<std::string> allGather(const std::string& value) const;
    // Rank 0's `text` on every rank (collective); waits polling gently, so
    // a rank idle between a search's batches leaves the cores to the samples.
    void broadcast(std::string& text) const;
    // Ends every rank at once (a failure on one would leave the others waiting).
    [[noreturn]] void abort(int code);

private:
    int rank_ = 0, size_ = 1;
};

// Rank 0's side, for RunOptions::remote.
class Coordinator : public RemoteWorkers {
public:
    Coordinator(const Session& session, const Experiment& experiment);
    void serve(const std::function<int()>& take,
               const std::function<void(int task, SampleResult&& result)>& finish) override;
    // Tells every worker there is nothing to do: for a run that does not
    // start (budget, output folder), so that no rank is left waiting.
    void dismiss();
    // False while some worker may still be waiting for an answer (serve
    // or dismiss did not complete): the caller must then abort the job.
    bool workersReleased() const { return released_; }
    // Samples each rank's results came back for (index 0 stays 0: rank 0's
    // own samples are not counted here).
    const std::vector<int>& samplesByRank() const { return samples_; }

private:
    int ranks_;
    int tasks_;
    std::uint64_t hash_;
    bool released_ = false;
    std::vector<int> samples_;
};

// Every other rank: asks rank 0 for tasks, runs them on `threads` threads
// and sends back the results until told to stop. Prints and writes nothing.
void serveAsWorker(const Experiment& experiment, int threads);

}  // namespace hopperlab::mpi
