#pragma once
#include <memory>

#include "Experiment.h"
#include "Runner.h"

// Sharing one experiment's (point, sample) tasks among MPI ranks. Rank 0
// coordinates: its main thread hands tasks to the other ranks one at a time
// as they ask (dynamic load balancing: a slow sample never holds up a
// queue), while its own threads work too, and it alone writes the results.
// A sample's numbers depend only on (experiment, point, sample), so the file
// is bit-identical to a single-process run. Only MpiRunner.cpp includes mpi.h.
namespace hopperlab::mpi {

// True when started by mpirun/srun with more than one rank.
bool launchedWithSeveralRanks();

class Session {
public:
    Session(int* argc, char*** argv);
    ~Session();
    int rank() const { return rank_; }
    int size() const { return size_; }
    // Ends every rank at once (a failure on one would leave the others waiting).
    [[noreturn]] void abort(int code);

private:
    int rank_ = 0, size_ = 1;
};

// Rank 0's side, for RunOptions::remote.
std::unique_ptr<RemoteWorkers> coordinator(const Session& session);

// Every other rank: asks rank 0 for tasks and sends back results until told to stop.
void serveAsWorker(const Experiment& experiment);

}  // namespace hopperlab::mpi
