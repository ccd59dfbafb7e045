#include "execution/SampleJournal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"

namespace hopperlab {

namespace {

constexpr char kMagic[] = "HOPPERLAB-JOURNAL 1\n";

std::uint64_t fnv1a(const std::uint8_t* data, std::size_t size) {
    std::uint64_t h = 1469598103934665603ULL;
    for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 1099511628211ULL;
    return h;
}

struct Writer {
    std::vector<std::uint8_t> bytes;
    template <class T>
    void put(const T& v) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    template <class T>
    void putVector(const std::vector<T>& v) {
        put<std::uint64_t>(v.size());
        if (v.empty()) return;
        const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
        bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
    }
};

struct Reader {
    const std::uint8_t* data;
    std::size_t size, at = 0;
    bool ok = true;
    template <class T>
    T get() {
        T v{};
        if (at + sizeof(T) > size) {
            ok = false;
            return v;
        }
        std::memcpy(&v, data + at, sizeof(T));
        at += sizeof(T);
        return v;
    }
    template <class T>
    std::vector<T> getVector() {
        const std::uint64_t n = get<std::uint64_t>();
        if (!ok || n > (size - at) / sizeof(T)) {
            ok = false;
            return {};
        }
        std::vector<T> v(n);
        if (n) std::memcpy(v.data(), data + at, n * sizeof(T));
        at += n * sizeof(T);
        return v;
    }
};

void writeAll(int fd, const std::uint8_t* data, std::size_t size, const std::string& path) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error(path + ": cannot write the sample journal: " + std::strerror(errno));
        }
        data += n;
        size -= std::size_t(n);
    }
}

// The whole records of a journal's bytes after its header, in order, and
// what did not parse. A record that fails (a bit flip in its length,
// payload or checksum) is skipped by looking for the next offset where a
// whole record with a matching checksum starts.
struct Scan {
    std::vector<std::pair<std::pair<int, int>, SampleResult>> records;
    std::vector<std::pair<std::size_t, std::size_t>> records_at;  // [offset, end) of each kept record
    std::size_t skipped = 0;        // damaged stretches followed by a whole record
    std::size_t firstDamage = 0;    // byte offset of the first
    std::size_t tornTail = 0;       // bytes at the end that are no whole record
};

bool recordAt(const std::uint8_t* data, std::size_t size, std::size_t at, std::size_t& end, int& point, int& sample,
              SampleResult& s) {
    Reader r{data, size, at};
    const std::uint32_t p = r.get<std::uint32_t>(), q = r.get<std::uint32_t>();
    const std::uint64_t length = r.get<std::uint64_t>();
    if (!r.ok || length > size - r.at || p > 0x7fffffffu || q > 0x7fffffffu) return false;
    const std::uint8_t* payload = data + r.at;
    r.at += length;
    const std::uint64_t checksum = r.get<std::uint64_t>();
    if (!r.ok || checksum != fnv1a(payload, length) || !deserializeSample(payload, length, s)) return false;
    end = r.at;
    point = int(p);
    sample = int(q);
    return true;
}

Scan scanRecords(const std::string& bytes, std::size_t from) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    Scan scan;
    std::size_t at = from;
    while (at < bytes.size()) {
        std::size_t end = 0;
        int point = 0, sample = 0;
        SampleResult s;
        if (recordAt(data, bytes.size(), at, end, point, sample, s)) {
            scan.records.push_back({{point, sample}, std::move(s)});
            scan.records_at.push_back({at, end});
            at = end;
            continue;
        }
        // Damaged here: the next offset where a whole record starts.
        std::size_t next = at + 1;
        for (; next < bytes.size(); ++next) {
            SampleResult probe;
            if (recordAt(data, bytes.size(), next, end, point, sample, probe)) break;
        }
        if (next >= bytes.size()) {
            scan.tornTail = bytes.size() - at;
            break;
        }
        if (scan.skipped++ == 0) scan.firstDamage = at;
        at = next;
    }
    return scan;
}

}  // namespace

std::size_t SampleJournal::finishedSamples(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return 0;
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::size_t magic = sizeof(kMagic) - 1;
    if (bytes.size() < magic + 8 || bytes.compare(0, magic, kMagic) != 0) return 0;
    std::size_t finished = 0;
    for (const auto& [key, s] : scanRecords(bytes, magic + 8).records) finished += s.failed ? 0 : 1;
    return finished;
}

std::vector<std::uint8_t> serializeSample(const SampleResult& s) {
    Writer w;
    w.put<std::uint8_t>(s.failed);
    w.putVector(std::vector<char>(s.failure.begin(), s.failure.end()));
    w.put(s.flowrate);
    w.put(s.refills);
    w.putVector(s.bandDensity);
    w.putVector(s.bandVelocity);
    w.putVector(s.refillsAtSecond);
    w.put(s.wallSeconds);
    w.put(s.steps);
    w.put(s.dt);
    w.putVector(s.refillsAtSnapshot);
    return w.bytes;
}

bool deserializeSample(const std::uint8_t* data, std::size_t size, SampleResult& s) {
    Reader r{data, size};
    s.failed = r.get<std::uint8_t>() != 0;
    const std::vector<char> failure = r.getVector<char>();
    s.failure.assign(failure.begin(), failure.end());
    s.flowrate = r.get<double>();
    s.refills = r.get<long long>();
    s.bandDensity = r.getVector<double>();
    s.bandVelocity = r.getVector<double>();
    s.refillsAtSecond = r.getVector<long long>();
    s.wallSeconds = r.get<double>();
    s.steps = r.get<long long>();
    s.dt = r.get<double>();
    // Records of hopperlab 0.15 end here: no discharge curve.
    if (r.ok && r.at < size) s.refillsAtSnapshot = r.getVector<long long>();
    return r.ok && r.at == size;
}

namespace {

std::uint64_t experimentHash(const std::string& resolvedExperiment) {
    return fnv1a(reinterpret_cast<const std::uint8_t*>(resolvedExperiment.data()), resolvedExperiment.size());
}

}  // namespace

bool SampleJournal::ofAnotherExperiment(const std::string& path, const std::string& resolvedExperiment) {
    std::ifstream in(path, std::ios::binary);
    const std::size_t magic = sizeof(kMagic) - 1;
    std::string head(magic + 8, '\0');
    if (!in.read(head.data(), std::streamsize(head.size())) || head.compare(0, magic, kMagic) != 0) return false;
    Reader r{reinterpret_cast<const std::uint8_t*>(head.data()), head.size()};
    r.at = magic;
    return r.get<std::uint64_t>() != experimentHash(resolvedExperiment);
}

SampleJournal::SampleJournal(const std::string& path, const std::string& resolvedExperiment, bool resume)
    : path_(path) {
    const std::uint64_t hash = experimentHash(resolvedExperiment);
    std::size_t keep = 0;  // bytes of the existing journal that are whole records
    if (resume) {
        std::ifstream in(path, std::ios::binary);
        if (in) {
            const std::string bytes((std::istreambuf_iterator<char>(in)), {});
            const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
            Reader r{data, bytes.size()};
            const std::size_t magic = sizeof(kMagic) - 1;
            if (bytes.size() < magic + 8 || bytes.compare(0, magic, kMagic) != 0)
                throw std::runtime_error(path + ": not a hopperlab sample journal");
            r.at = magic;
            if (r.get<std::uint64_t>() != hash)
                throw std::runtime_error(path + ": the journal belongs to another experiment, whose finished "
                                                "samples it keeps; choose another --out, or remove it yourself");
            keep = r.at;
            Scan scan = scanRecords(bytes, r.at);
            for (auto& [key, sample] : scan.records) restored_[key] = std::move(sample);
            if (!scan.records_at.empty()) keep = scan.records_at.back().second;
            if (scan.skipped > 0) {
                damage_ = "skipped " + std::to_string(scan.skipped) +
                          " damaged record(s) (the first at byte " + std::to_string(scan.firstDamage) +
                          ": its length or checksum does not match; a disk or copy error) and kept the " +
                          std::to_string(scan.records.size()) + " whole one(s)";
                // Rewrite the journal with the whole records only (beside, then
                // renamed over), so appending after them is safe.
                std::string kept(bytes, 0, magic + 8);
                for (const auto& [from, to] : scan.records_at) kept.append(bytes, from, to - from);
                const std::string temporary = path + ".rewrite-" + std::to_string(getpid());
                ::unlink(temporary.c_str());  // a link or file left under this pid's name, never followed
                const int fd = createNewFile(temporary);
                try {
                    writeAll(fd, reinterpret_cast<const std::uint8_t*>(kept.data()), kept.size(), temporary);
                } catch (...) {
                    ::close(fd);
                    ::unlink(temporary.c_str());
                    throw;
                }
                if (::fsync(fd) != 0 || ::close(fd) != 0 || ::rename(temporary.c_str(), path.c_str()) != 0) {
                    const int error = errno;
                    ::unlink(temporary.c_str());
                    throw std::runtime_error(path + ": cannot rewrite the sample journal: " + std::strerror(error));
                }
                keep = kept.size();
            }
            if (scan.tornTail > 0)
                damage_ += (damage_.empty() ? "" : "; ") + std::string("dropped a torn last record (") +
                           std::to_string(scan.tornTail) + " bytes, a run killed mid-write)";
        }
    }
    try {
        fd_ = openOwnFile(path, O_WRONLY);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string(e.what()) + " (the sample journal)");
    }
    if (keep == 0) {
        // A new journal: header only. Truncation drops a torn tail as well.
        if (::ftruncate(fd_, 0) != 0) throw std::runtime_error(path + ": " + std::strerror(errno));
        Writer w;
        w.bytes.assign(kMagic, kMagic + sizeof(kMagic) - 1);
        w.put(hash);
        writeAll(fd_, w.bytes.data(), w.bytes.size(), path_);
    } else if (::ftruncate(fd_, off_t(keep)) != 0) {
        throw std::runtime_error(path + ": " + std::strerror(errno));
    }
    ::lseek(fd_, 0, SEEK_END);
    ::fsync(fd_);
}

SampleJournal::~SampleJournal() {
    if (fd_ >= 0) ::close(fd_);
}

bool SampleJournal::restore(int point, int sample, SampleResult& out) const {
    const auto it = restored_.find({point, sample});
    if (it == restored_.end()) return false;
    out = it->second;
    return true;
}

void SampleJournal::record(int point, int sample, const SampleResult& result) {
    const std::vector<std::uint8_t> payload = serializeSample(result);
    Writer w;
    w.put<std::uint32_t>(point);
    w.put<std::uint32_t>(sample);
    w.put<std::uint64_t>(payload.size());
    w.bytes.insert(w.bytes.end(), payload.begin(), payload.end());
    w.put(fnv1a(payload.data(), payload.size()));
    std::lock_guard<std::mutex> lock(mutex_);
    writeAll(fd_, w.bytes.data(), w.bytes.size(), path_);
    if (::fsync(fd_) != 0) throw std::runtime_error(path_ + ": cannot sync the sample journal: " + std::strerror(errno));
}

void SampleJournal::remove() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::unlink(path_.c_str());
}

}  // namespace hopperlab
