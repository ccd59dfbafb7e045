#include "MpiRunner.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "Random.h"
#include "SampleJournal.h"

namespace hopperlab::mpi {

namespace {

constexpr int kTagResult = 1;  // worker -> 0: [int32 task or -1][serialized SampleResult]
constexpr int kTagTask = 2;    // 0 -> worker: int32 task, -1 to stop

int envInt(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : 0;
}

class Coordinator : public RemoteWorkers {
public:
    explicit Coordinator(int ranks) : ranks_(ranks) {}

    void serve(const std::function<int()>& take,
               const std::function<void(int, SampleResult&&)>& finish) override {
        int active = ranks_ - 1;
        std::vector<std::uint8_t> buffer;
        while (active > 0) {
            int flag = 0;
            MPI_Status status;
            MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
            if (!flag) {
                // Open MPI's blocking receive spins a core; rank 0's own
                // threads need it, so poll gently instead.
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
                continue;
            }
            int count = 0;
            MPI_Get_count(&status, MPI_BYTE, &count);
            buffer.resize(std::size_t(count));
            MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            std::int32_t task = -1;
            std::memcpy(&task, buffer.data(), sizeof task);
            if (task >= 0) {
                SampleResult r;
                if (!deserializeSample(buffer.data() + sizeof task, buffer.size() - sizeof task, r))
                    throw std::runtime_error("rank " + std::to_string(status.MPI_SOURCE) + " sent a corrupt result");
                finish(task, std::move(r));
            }
            const std::int32_t next = take();
            MPI_Send(&next, 1, MPI_INT32_T, status.MPI_SOURCE, kTagTask, MPI_COMM_WORLD);
            if (next < 0) --active;
        }
    }

private:
    int ranks_;
};

}  // namespace

bool launchedWithSeveralRanks() {
    return envInt("OMPI_COMM_WORLD_SIZE") > 1 || envInt("PMI_SIZE") > 1 || envInt("PMIX_SIZE") > 1;
}

Session::Session(int* argc, char*** argv) {
    int provided = 0;
    // Only the main thread calls MPI; the sample threads never do.
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

void Session::abort(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

std::unique_ptr<RemoteWorkers> coordinator(const Session& session) {
    return std::make_unique<Coordinator>(session.size());
}

void serveAsWorker(const Experiment& e) {
    std::vector<std::uint8_t> message(sizeof(std::int32_t));
    std::int32_t none = -1;
    std::memcpy(message.data(), &none, sizeof none);
    const int samples = e.run.samples;
    while (true) {
        MPI_Send(message.data(), int(message.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
        std::int32_t task = -1;
        MPI_Recv(&task, 1, MPI_INT32_T, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (task < 0) return;
        const int point = task / samples, sample = task % samples;
        SampleResult r;
        try {
            r = runSample(e.sceneAt(point), e.run, sampleSeed(e.run.seed, point, sample));
        } catch (const std::exception& ex) {
            r.failed = true;
            r.failure = ex.what();
        }
        const std::vector<std::uint8_t> payload = serializeSample(r);
        message.resize(sizeof task);
        std::memcpy(message.data(), &task, sizeof task);
        message.insert(message.end(), payload.begin(), payload.end());
    }
}

}  // namespace hopperlab::mpi
