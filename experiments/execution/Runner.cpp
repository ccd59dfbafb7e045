#include "execution/Runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <exception>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <unistd.h>

#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/TimeStep.h"

namespace hopperlab {

std::string formatClock(double seconds) {
    if (!std::isfinite(seconds)) return "?";
    char buf[32];
    const long s = long(seconds + 0.5);
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
    else if (s >= 60)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%lds", s);
    return buf;
}

namespace {

// Prints "points a/b, samples c/d, x sim s per wall s, ETA" on stderr: in
// place on a terminal, one line every 10 s otherwise (logs of cluster jobs).
class ProgressLine {
public:
    // `tasksOfPoint`: the samples each point runs (0 for a point outside the batch).
    ProgressLine(std::vector<int> tasksOfPoint, double simulatedTotal)
        : tasksOfPoint_(std::move(tasksOfPoint)), total_(simulatedTotal), tty_(isatty(STDERR_FILENO)),
          start_(std::chrono::steady_clock::now()) {
        for (int n : tasksOfPoint_) {
            points_ += n > 0 ? 1 : 0;
            tasks_ += n;
        }
    }

    void addSimulated(double s) {
        double old = simulated_.load();
        while (!simulated_.compare_exchange_weak(old, old + s)) {}
    }
    void sampleDone(int point) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++samplesDone_;
        if (++perPoint_[point] == tasksOfPoint_[std::size_t(point)]) ++pointsDone_;
    }
    // A sample read back instead of run: done, and no longer in the ETA.
    void restored(int point, double simulated) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            total_ -= simulated;
        }
        sampleDone(point);
    }
    void start() {
        perPoint_.assign(tasksOfPoint_.size(), 0);
        thread_ = std::thread([this] {
            std::unique_lock<std::mutex> lock(mutex_);
            const auto period = std::chrono::seconds(tty_ ? 1 : 10);
            while (!cv_.wait_for(lock, period, [this] { return stop_; })) print(false);
            print(true);
        });
    }
    void finish() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        cv_.notify_all();
        thread_.join();
    }

private:
    void print(bool last) {
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double sim = simulated_.load();  // total_ is read under mutex_, held by the caller
        const double rate = wall > 0 ? sim / wall : 0.0;
        const double eta = rate > 0 ? (total_ - sim) / rate : INFINITY;
        std::fprintf(stderr, "%spoints %d/%d, samples %d/%d, %.1f sim s per wall s, %s %s%s",
                     tty_ ? "\r" : "", pointsDone_, points_, samplesDone_, tasks_,
                     rate, last ? "took" : "ETA", formatClock(last ? wall : eta).c_str(),
                     tty_ && !last ? "   " : "\n");
        std::fflush(stderr);
    }

    std::vector<int> tasksOfPoint_;
    int points_ = 0, tasks_ = 0;
    double total_;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
    std::atomic<double> simulated_{0.0};
    std::mutex mutex_;
    std::condition_variable cv_;
    bool stop_ = false;
    int samplesDone_ = 0, pointsDone_ = 0;
    std::vector<int> perPoint_;
    std::thread thread_;
};

}  // namespace

ExperimentResult runExperiment(const Experiment& e, const RunOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    ExperimentResult result;
    result.jobs = std::max(1, options.jobs);
    const int points = e.pointCount(), samples = e.run.samples;
    for (int k = 0; k < points; ++k) {
        PointResult p;
        p.scene = e.sceneAt(k);
        p.label = e.pointLabel(k);
        const Hopper hopper(p.scene.hopper);
        p.aperture = hopper.aperture();
        p.clearAperture = hopper.clearAperture();
        p.dt = resolveTimeStep(p.scene, e.run);
        p.samples.resize(samples);
        result.points.push_back(std::move(p));
    }

    std::vector<int> tasks;
    if (options.tasks.empty())
        for (int task = 0; task < points * samples; ++task) tasks.push_back(task);
    for (const auto& [point, sample] : options.tasks) {
        if (point < 0 || point >= points || sample < 0 || sample >= samples)
            throw std::invalid_argument("internal: task (" + std::to_string(point) + ", " + std::to_string(sample) +
                                        ") is not one of the experiment's");
        tasks.push_back(point * samples + sample);
    }
    std::vector<int> tasksOfPoint(std::size_t(points), 0);
    for (int task : tasks) ++tasksOfPoint[std::size_t(task / samples)];
    ProgressLine progress(tasksOfPoint, double(tasks.size()) * e.run.duration);
    if (options.progress) progress.start();

    // Tasks with frame hooks (figures, trajectories) run here: their frames stay in this process;
    // the rest may also go to other processes through options.remote.
    std::vector<int> localOnly, shared;
    for (int task : tasks) {
        SampleHooks probe;
        if (options.configureHooks) options.configureHooks(task / samples, task % samples, probe);
        (probe.frames.empty() ? shared : localOnly).push_back(task);
    }
    std::atomic<std::size_t> nextLocal{0}, nextShared{0};
    std::atomic<bool> stop{false};
    std::mutex errorMutex;
    std::exception_ptr firstError;
    auto fail = [&] {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!firstError) firstError = std::current_exception();
        stop = true;  // stop handing out work
    };
    auto finish = [&](int task, SampleResult&& r) {
        const int point = task / samples, sample = task % samples;
        result.points[point].samples[sample] = std::move(r);
        if (options.onSampleDone) {
            try {
                options.onSampleDone(point, sample, result.points[point].samples[sample]);
            } catch (...) {
                fail();
            }
        }
        if (options.progress) progress.sampleDone(point);
    };
    // The next shared task that is not already restored, or -1.
    auto takeShared = [&]() -> int {
        while (!stop) {
            const std::size_t k = nextShared.fetch_add(1);
            if (k >= shared.size()) return -1;
            const int task = shared[k], point = task / samples, sample = task % samples;
            if (options.restore && options.restore(point, sample, result.points[point].samples[sample])) {
                if (options.progress) progress.restored(point, e.run.duration);
                continue;
            }
            return task;
        }
        return -1;
    };
    auto worker = [&] {
        while (!stop) {
            int task = -1;
            const std::size_t k = nextLocal.fetch_add(1);
            if (k < localOnly.size())
                task = localOnly[k];
            else if ((task = takeShared()) < 0)
                break;
            const int point = task / samples, sample = task % samples;
            SampleHooks hooks;
            if (options.progress) hooks.onProgress = [&](double s) { progress.addSimulated(s); };
            if (options.configureHooks) options.configureHooks(point, sample, hooks);
            SampleResult out;
            try {
                out = runSample(result.points[point].scene, e.run, e.seedOf(point, sample), hooks);
            } catch (const std::exception& ex) {
                out = SampleResult{};
                out.failed = true;
                out.failure = ex.what();
            }
            finish(task, std::move(out));
        }
    };
    std::vector<std::thread> threads;
    // A thread the system will not start leaves its share to the others
    // (never std::terminate with threads left unjoined).
    auto startWorkers = [&](int count) {
        for (int t = 0; t < count; ++t) {
            try {
                threads.emplace_back(worker);
            } catch (const std::system_error&) {
                break;
            }
        }
    };
    if (options.remote) {
        startWorkers(result.jobs);
        try {
            options.remote->serve(takeShared, [&](int task, SampleResult&& r) {
                if (options.progress) progress.addSimulated(e.run.duration);
                finish(task, std::move(r));
            });
        } catch (...) {
            fail();
        }
    } else {
        // No more threads than tasks that can run at once.
        result.jobs = std::max(1, std::min(result.jobs, int(tasks.size())));
        startWorkers(result.jobs - 1);
        worker();
    }
    for (auto& t : threads) t.join();
    if (options.progress) progress.finish();
    if (firstError) std::rethrow_exception(firstError);
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace hopperlab
