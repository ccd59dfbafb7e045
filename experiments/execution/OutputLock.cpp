#include "execution/OutputLock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <sstream>
#include <thread>

#include "experiment/OutputNames.h"

#include "execution/DurableFile.h"
#include "execution/ThisHost.h"

namespace hopperlab {

namespace {

std::string readAll(int fd) {
    std::string text;
    char buf[512];
    for (off_t at = 0;;) {
        const ssize_t n = ::pread(fd, buf, sizeof buf, at);
        if (n <= 0 || text.size() > 4096) break;
        text.append(buf, std::size_t(n));
        at += n;
    }
    return text;
}

// "pid 1234\nhost node07\n..." as key -> value.
std::map<std::string, std::string> fieldsOf(const std::string& text) {
    std::map<std::string, std::string> fields;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        const auto space = line.find(' ');
        if (space != std::string::npos) fields[line.substr(0, space)] = line.substr(space + 1);
    }
    return fields;
}

// "hopperlab run (pid 1234 on node07, since ...)" from what the holder of
// the lock file at `path` (open as `fd`) wrote into it; a reader writes
// nothing, so a file left empty is held by a command reading the folder.
std::string holderOf(int fd, const std::string& path) {
    // The holder writes who it is just after locking: give it a moment.
    std::map<std::string, std::string> holder;
    for (int attempt = 0; attempt < 20; ++attempt) {
        holder = fieldsOf(readAll(fd));
        if (holder.count("pid")) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!holder.count("pid")) return "a command reading it, or another process (it holds " + path + ")";
    return "hopperlab " + (holder.count("command") ? holder["command"] : std::string("?")) + " (pid " +
           holder["pid"] + " on " + (holder.count("host") ? holder["host"] : std::string("unknown host")) +
           (holder.count("started") ? ", since " + holder["started"] : std::string()) + ")";
}

std::string lockPath(const std::string& dir) {
    return (dir.empty() ? std::string(".") : dir) + "/" + OutputLock::kFileName;
}

}  // namespace

OutputLock::OutputLock(const std::string& dir, const std::string& command) {
    const std::string path = lockPath(dir);
    // Never through a link, never a fifo or device (O_NONBLOCK: opening a
    // fifo must not wait for a writer).
    fd_ = openOwnFile(path, O_RDWR | O_NONBLOCK);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        if (error != EWOULDBLOCK) {
            ::close(fd_);
            throw std::runtime_error(path + ": cannot lock the output folder: " + std::strerror(error));
        }
        const std::string who = holderOf(fd_, path);
        ::close(fd_);
        throw OutputInUse(dir + " is in use by " + who + "; wait for it to finish, or choose another --out");
    }
    const std::string text = "pid " + std::to_string(::getpid()) + "\nhost " + hostName() + "\ncommand " + command +
                             "\nstarted " + utcNow() + "\n";
    // What an earlier holder wrote goes first; a failure to say who holds
    // the lock does not stop the command (the lock itself is what counts).
    if (::ftruncate(fd_, 0) == 0) {
        const ssize_t written = ::pwrite(fd_, text.data(), text.size(), 0);
        (void)written;
    }
}

OutputLock::~OutputLock() {
    if (fd_ < 0) return;
    // A finished command leaves an empty file: no stale pid to mislead.
    const int ignored = ::ftruncate(fd_, 0);
    (void)ignored;
    ::close(fd_);
}

FolderReadLock::FolderReadLock(const std::string& dir) {
    const std::string path = lockPath(dir);
    fd_ = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) return;  // no run has locked the folder: nothing to wait for
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode) || ::flock(fd_, LOCK_SH | LOCK_NB) == 0) return;
    const std::string who = holderOf(fd_, path);
    ::close(fd_);
    fd_ = -1;
    throw OutputInUse(dir + " is being written by " + who + "; wait for it to finish before reading it");
}

FolderReadLock::~FolderReadLock() {
    if (fd_ >= 0) ::close(fd_);
}

}  // namespace hopperlab
