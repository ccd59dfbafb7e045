#include "OutputFiles.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "Experiment.h"
#include "Figures.h"

namespace hopperlab {

void validateOutputNames(const Experiment& e) {
    auto markOf = [&](const std::string& path) {
        const auto it = e.marks.find(path);
        return it != e.marks.end() ? it->second : SourceMark{};
    };
    auto fail = [&](const std::string& path, const std::string& message) {
        throw InputError(e.sourcePath, markOf(path), path, message);
    };
    // Every name in the folder, and the field that asked for it.
    std::map<std::string, std::string> owner;
    auto claim = [&](const std::string& name, const std::string& field, const std::string& path) {
        const auto [it, added] = owner.emplace(name, field);
        if (!added)
            fail(path, "writes " + name + ", which " + it->second + " writes too; choose another name");
    };
    const std::string& results = e.outputs.resultsFile;
    claim("report.md", "the run's report", "outputs.results");
    if (e.outputs.snapshots) claim("snapshots", "outputs.snapshots (its folder)", "outputs.snapshots.times");
    if (e.outputs.trajectory) claim("trajectories", "outputs.trajectory (its folder)", "outputs.trajectory.every");
    claim(results, "outputs.results", "outputs.results");
    claim(results + ".journal", "the journal of outputs.results", "outputs.results");
    claim(results + ".partial", "the partial file of outputs.results", "outputs.results");
    for (std::size_t k = 0; k < e.outputs.plots.size(); ++k) {
        const std::string path = "outputs.plots[" + std::to_string(k) + "]";
        const std::string field = e.marks.count(path + ".file") ? path + ".file" : path;
        for (const std::string& name : plotFiles(e.outputs.plots[k])) claim(name, field, field);
    }
    for (std::size_t k = 0; k < e.outputs.panels.size(); ++k) {
        const PanelOutputs& p = e.outputs.panels[k];
        const std::string path = "outputs.panels[" + std::to_string(k) + "].time";
        char sample[32];
        std::snprintf(sample, sizeof sample, "sample%03d", p.sample);
        claim("panel_" + std::string(sample) + "_" + figureTimeTag(p.time) + ".png", path, path);
    }
    if (const auto& s = e.outputs.snapshots) {
        // The names of one point and sample; every other pair repeats them.
        std::map<std::string, double> tags;
        for (double t : s->resolvedTimes(e.run.duration)) {
            const auto [it, added] = tags.emplace(figureTimeTag(t), t);
            if (!added) {
                char message[256];
                std::snprintf(message, sizeof message,
                              "frames at t = %.9g s and t = %.9g s would both be written as ..._%s.png; file names "
                              "keep 1 ms, so times must be at least 1 ms apart",
                              it->second, t, it->first.c_str());
                fail("outputs.snapshots.times", message);
            }
        }
    }
    auto listedOnce = [&](const std::vector<int>& list, const std::string& path, const char* what) {
        std::set<int> seen;
        for (int i : list)
            if (!seen.insert(i).second) fail(path, std::to_string(i) + " is listed twice (its " + what + " would be written twice)");
    };
    if (const auto& s = e.outputs.snapshots) {
        listedOnce(s->samples, "outputs.snapshots.samples", "frames");
        listedOnce(s->points, "outputs.snapshots.points", "frames");
    }
    if (const auto& t = e.outputs.trajectory) {
        listedOnce(t->samples, "outputs.trajectory.samples", "trajectory");
        listedOnce(t->points, "outputs.trajectory.points", "trajectory");
    }
}

void refuseNonRegularOutput(const std::string& path) {
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) return;  // not there: fine
    if (S_ISLNK(st.st_mode))
        throw std::runtime_error(path + ": is a symbolic link where an output belongs; hopperlab does not write "
                                 "through links (remove it, or choose another --out)");
    if (S_ISDIR(st.st_mode))
        throw std::runtime_error(path + ": is a folder where an output file belongs (remove it, or choose another --out)");
    if (!S_ISREG(st.st_mode))
        throw std::runtime_error(path + ": is not a regular file (remove it, or choose another --out)");
}

void writeFileReplacing(const std::string& path, const std::string& content) {
    refuseNonRegularOutput(path);
    const std::string::size_type slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::string temporary = dir + "." + name + ".new-" + std::to_string(getpid());
    auto fail = [&](const std::string& what, int error) {
        ::unlink(temporary.c_str());
        throw std::runtime_error(path + ": " + what + ": " + std::strerror(error));
    };
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : EIO;
            ::close(fd);
            fail("cannot write", error);
        }
        done += std::size_t(n);
    }
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        fail("cannot write", error);
    }
    if (::close(fd) != 0) fail("cannot write", errno);
    refuseNonRegularOutput(path);
    if (::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot replace", errno);
}

}  // namespace hopperlab
