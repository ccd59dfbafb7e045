#include "execution/OutputPlan.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "execution/OutputLock.h"
#include "experiment/Experiment.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

// The first bytes of the files a run keeps: HDF5's signature (results,
// optimize and H5MD files have no user block, so it is at offset 0) and the
// journal's header (SampleJournal.cpp).
constexpr char kHdf5Signature[] = "\x89HDF\r\n\x1a\n";
constexpr char kJournalMagic[] = "HOPPERLAB-JOURNAL ";

std::string firstBytes(const std::string& path, std::size_t count) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return "";
    std::string bytes(count, '\0');
    const ssize_t n = ::pread(fd, bytes.data(), count, 0);
    ::close(fd);
    bytes.resize(n > 0 ? std::size_t(n) : 0);
    return bytes;
}

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

std::string runRecordKind(const std::string& path) {
    struct stat st;
    if (lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return "";
    if (fs::path(path).filename() == OutputLock::kFileName) return "an output folder's lock file";
    const std::string head = firstBytes(path, 32);
    if (head.compare(0, sizeof kHdf5Signature - 1, kHdf5Signature) == 0)
        return "an HDF5 file (a run's results, an optimize file or a trajectory)";
    if (head.compare(0, sizeof kJournalMagic - 1, kJournalMagic) == 0) return "a sample journal";
    return "";
}

void OutputPlan::file(const std::string& path, RecordOwner ownRecord) {
    outputs_.push_back({path, false, std::move(ownRecord)});
}

void OutputPlan::folder(const std::string& path) { outputs_.push_back({path, true, {}}); }

void OutputPlan::check() const {
    auto refuse = [](const std::string& path, const std::string& why) { throw InputError(path, {}, "", why); };
    for (const Output& out : outputs_) {
        for (const std::string& in : inputs_)
            if (sameFile(out.path, in))
                refuse(out.path, std::string("is an input of this command") +
                                     (out.path == in ? "" : " (" + in + ")") + "; choose another " + flag_);
        struct stat st;
        if (out.folder) {
            if (lstat(out.path.c_str(), &st) != 0) continue;
            if (S_ISLNK(st.st_mode))
                refuse(out.path, "is a symbolic link where a folder belongs; hopperlab does not write through links "
                                 "(remove it, or choose another " + flag_ + ")");
            if (!S_ISDIR(st.st_mode))
                refuse(out.path, "is a file where a folder belongs (remove it, or choose another " + flag_ + ")");
            continue;
        }
        try {
            refuseNonRegularOutput(out.path);
        } catch (const std::exception& e) {
            refuse(out.path, withoutPath(e.what(), out.path));
        }
        const std::string kind = runRecordKind(out.path);
        if (kind.empty()) continue;
        const std::string whose =
            out.ownRecord ? out.ownRecord(out.path) : "it is not this command's to replace; choose another " + flag_;
        if (!whose.empty()) refuse(out.path, "is " + kind + ", which hopperlab never writes over: " + whose);
    }
}

}  // namespace hopperlab
