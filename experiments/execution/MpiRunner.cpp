#include "execution/MpiRunner.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "experiment/ExperimentLoader.h"
#include "sim/Random.h"
#include "execution/SampleJournal.h"

namespace hopperlab::mpi {

namespace {

constexpr int kTagResult = 1;  // worker -> 0: Header, then a serialized SampleResult when task >= 0
constexpr int kTagTask = 2;    // 0 -> worker: int32 task, -1 to stop

struct Header {
    std::int32_t task = -1;   // the task whose result follows, or -1: none
    std::int32_t wants = 0;   // 1: send me another task
    std::uint64_t hash = 0;   // of the worker's resolved experiment
};
static_assert(sizeof(Header) == 16);

// Open MPI's blocking calls spin a core while they wait; the sample threads
// need the cores, so waits poll gently instead.
constexpr auto kPoll = std::chrono::milliseconds(2);

int envInt(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : 0;
}

// Every rank must have read the same experiment (the same file on a shared
// filesystem, the same overrides), or its samples would be of another one.
std::uint64_t experimentHash(const Experiment& e) {
    const std::string text = resolvedYaml(e);
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
    return h;
}

void waitFor(MPI_Request& request) {
    int done = 0;
    while (true) {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        std::this_thread::sleep_for(kPoll);
    }
}

}  // namespace

bool launchedWithSeveralRanks() {
    // Open MPI's mpirun, MPICH/Hydra and Slurm's PMI, PMIx, Slurm's srun.
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_STEP_NUM_TASKS"})
        if (envInt(name) > 1) return true;
    return false;
}

Session::Session(int* argc, char*** argv) {
    int provided = 0;
    // Only the main thread calls MPI; the sample threads never do.
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
    // Workers are done long before rank 0 has written the results and drawn
    // the figures; MPI_Finalize would wait for it polling the CPU hard
    // (~10% of a core), a barrier polled gently does not.
    MPI_Request request;
    MPI_Ibarrier(MPI_COMM_WORLD, &request);
    waitFor(request);
    MPI_Finalize();
}

std::string Session::host() const {
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(name, &length);
    return std::string(name, std::size_t(length));
}

std::vector<int> Session::allGather(int value) const {
    std::vector<int> all(std::size_t(size_), 0);
    MPI_Allgather(&value, 1, MPI_INT, all.data(), 1, MPI_INT, MPI_COMM_WORLD);
    return all;
}

std::vector<std::string> Session::allGather(const std::string& value) const {
    constexpr int kWidth = 256;
    char mine[kWidth] = {};
    std::strncpy(mine, value.c_str(), kWidth - 1);
    std::vector<char> all(std::size_t(size_) * kWidth, '\0');
    MPI_Allgather(mine, kWidth, MPI_CHAR, all.data(), kWidth, MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (int r = 0; r < size_; ++r) out.emplace_back(all.data() + std::size_t(r) * kWidth);
    return out;
}

void Session::broadcast(std::string& text) const {
    std::uint64_t size = text.size();
    MPI_Request request;
    MPI_Ibcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request);
    waitFor(request);
    text.resize(std::size_t(size));
    if (size == 0) return;
    MPI_Ibcast(text.data(), int(size), MPI_CHAR, 0, MPI_COMM_WORLD, &request);
    waitFor(request);
}

void Session::abort(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

Coordinator::Coordinator(const Session& session, const Experiment& e)
    : ranks_(session.size()), tasks_(e.pointCount() * e.run.samples), hash_(experimentHash(e)),
      samples_(std::size_t(session.size()), 0) {}

void Coordinator::serve(const std::function<int()>& take,
                        const std::function<void(int, SampleResult&&)>& finish) {
    released_ = false;
    int dismissed = 0;        // workers told -1: they ask for nothing more
    long long outstanding = 0;  // tasks handed out whose results have not come back
    std::string error;        // the first bad message; from then on nothing more is handed out
    std::vector<std::uint8_t> buffer;
    while (dismissed < ranks_ - 1 || outstanding > 0) {
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
        if (!flag) {
            std::this_thread::sleep_for(kPoll);
            continue;
        }
        const int from = status.MPI_SOURCE;
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        buffer.resize(std::size_t(count));
        MPI_Recv(buffer.data(), count, MPI_BYTE, from, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        // Without a whole header the protocol is lost: the caller aborts the job.
        if (buffer.size() < sizeof(Header))
            throw std::runtime_error("rank " + std::to_string(from) + " sent a malformed message");
        Header h;
        std::memcpy(&h, buffer.data(), sizeof h);
        if (h.hash != hash_ && error.empty())
            error = "rank " + std::to_string(from) +
                    " read a different experiment (is the file the same on every node?); its samples are not used";
        if (h.task >= 0) {
            --outstanding;
            SampleResult r;
            if (h.task >= tasks_ || !deserializeSample(buffer.data() + sizeof h, buffer.size() - sizeof h, r)) {
                if (error.empty()) error = "rank " + std::to_string(from) + " sent a corrupt result";
            } else if (error.empty()) {
                ++samples_[std::size_t(from)];
                finish(h.task, std::move(r));
            }
        }
        if (h.wants) {
            const std::int32_t next = error.empty() ? take() : -1;
            MPI_Send(&next, 1, MPI_INT32_T, from, kTagTask, MPI_COMM_WORLD);
            if (next < 0)
                ++dismissed;
            else
                ++outstanding;
        }
    }
    released_ = true;
    if (!error.empty()) throw std::runtime_error(error);
}

void Coordinator::dismiss() {
    serve([] { return -1; }, [](int, SampleResult&&) {});
}

void serveAsWorker(const Experiment& e, int threads) {
    threads = std::max(1, threads);
    const std::uint64_t hash = experimentHash(e);
    const int samples = e.run.samples;

    std::mutex mutex;
    std::condition_variable cv;
    std::deque<int> queue;                         // tasks for the threads
    std::deque<std::pair<int, SampleResult>> done;  // results for the main thread
    bool closed = false;                            // no more tasks will come

    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            while (true) {
                int task = -1;
                {
                    std::unique_lock<std::mutex> lock(mutex);
                    cv.wait(lock, [&] { return closed || !queue.empty(); });
                    if (queue.empty()) return;
                    task = queue.front();
                    queue.pop_front();
                }
                const int point = task / samples, sample = task % samples;
                // As Runner.cpp's threads do: a scene that cannot be set up is a failed sample.
                SampleResult r;
                try {
                    r = runSample(e.sceneAt(point), e.run, e.seedOf(point, sample));
                } catch (const std::exception& ex) {
                    r = SampleResult{};
                    r.failed = true;
                    r.failure = ex.what();
                }
                std::lock_guard<std::mutex> lock(mutex);
                done.emplace_back(task, std::move(r));
                cv.notify_all();
            }
        });

    bool dismissed = false;
    int running = 0;
    std::vector<std::uint8_t> message;
    // Sends a header (and a result), and when still wanted, the next task to a thread.
    auto exchange = [&](int task, const SampleResult* result) {
        Header h;
        h.task = task;
        h.wants = dismissed ? 0 : 1;
        h.hash = hash;
        message.assign(sizeof h, 0);
        std::memcpy(message.data(), &h, sizeof h);
        if (result) {
            const std::vector<std::uint8_t> payload = serializeSample(*result);
            message.insert(message.end(), payload.begin(), payload.end());
        }
        MPI_Request request;
        MPI_Isend(message.data(), int(message.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD, &request);
        waitFor(request);
        if (!h.wants) return;
        std::int32_t next = -1;
        MPI_Irecv(&next, 1, MPI_INT32_T, 0, kTagTask, MPI_COMM_WORLD, &request);
        waitFor(request);
        if (next < 0) {
            dismissed = true;
            return;
        }
        ++running;
        std::lock_guard<std::mutex> lock(mutex);
        queue.push_back(next);
        cv.notify_all();
    };

    while (!dismissed && running < threads) exchange(-1, nullptr);
    while (running > 0) {
        std::pair<int, SampleResult> finished;
        {
            std::unique_lock<std::mutex> lock(mutex);
            cv.wait(lock, [&] { return !done.empty(); });
            finished = std::move(done.front());
            done.pop_front();
        }
        --running;
        exchange(finished.first, &finished.second);
    }
    {
        std::lock_guard<std::mutex> lock(mutex);
        closed = true;
    }
    cv.notify_all();
    for (std::thread& t : pool) t.join();
}

}  // namespace hopperlab::mpi
