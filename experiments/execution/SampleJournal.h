#pragma once
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "sim/Sample.h"

namespace hopperlab {

// Every finished sample, on disk the moment it finishes: an append-only file
// of checksummed records, each written with one write() and made durable
// with fsync(), so a run killed at any instant (SIGKILL, a node lost) loses
// at most the samples still running. `run --resume` reads it back and
// recomputes only what is missing; the numbers are restored bit for bit.
//
// Layout: the header "HOPPERLAB-JOURNAL 1\n" and a 64-bit hash of the
// resolved experiment; then records of [uint32 point, uint32 sample,
// uint64 length, payload, uint64 checksum of the payload]. A torn last
// record (killed mid-write) fails its length or checksum and is dropped; a
// damaged record in the middle (a bit flip) is skipped, the reader finds
// the next whole record after it, and the journal is rewritten with the
// records kept (damage() says how many were skipped and why).
// The payload (serializeSample) holds failed, failure, flowrate, refills,
// the band densities and velocities, refillsAtSecond, wall seconds, steps,
// dt and last refillsAtSnapshot, which records of hopperlab 0.15 lack (read
// back empty).
class SampleJournal {
public:
    // Opens `path`; with resume, keeps the records of a journal written for
    // the same experiment (throws std::runtime_error naming the file if it
    // belongs to another); otherwise starts it empty.
    SampleJournal(const std::string& path, const std::string& resolvedExperiment, bool resume);
    ~SampleJournal();
    SampleJournal(const SampleJournal&) = delete;
    SampleJournal& operator=(const SampleJournal&) = delete;

    // A sample the journal already holds, or false.
    bool restore(int point, int sample, SampleResult& out) const;
    // Appends and syncs one finished sample; thread-safe. Throws on a write error.
    void record(int point, int sample, const SampleResult& result);
    std::size_t restoredCount() const { return restored_.size(); }
    // What reading it back found wrong: "" for nothing, else one line such as
    // "skipped 1 damaged record(s) (a checksum mismatch at byte 1234); kept 5".
    const std::string& damage() const { return damage_; }
    // The finished samples an existing journal at `path` holds for the same
    // experiment or another (0 when there is none): a run without --resume
    // must not discard them silently.
    static std::size_t finishedSamples(const std::string& path);
    // Whether the journal at `path` was written for another experiment than
    // `resolvedExperiment` (its hash differs; false when there is none, or
    // it is no journal): such a journal is another run's, which neither
    // --resume nor --fresh may take over.
    static bool ofAnotherExperiment(const std::string& path, const std::string& resolvedExperiment);
    // Deletes the journal once the results file is complete.
    void remove();

    const std::string& path() const { return path_; }

private:
    std::string path_;
    int fd_ = -1;
    std::map<std::pair<int, int>, SampleResult> restored_;
    std::string damage_;
    std::mutex mutex_;
};

// The byte form of a SampleResult (also what travels between MPI ranks).
std::vector<std::uint8_t> serializeSample(const SampleResult& s);
bool deserializeSample(const std::uint8_t* data, std::size_t size, SampleResult& out);

}  // namespace hopperlab
