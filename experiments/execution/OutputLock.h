#pragma once
#include <stdexcept>
#include <string>

namespace hopperlab {

// The output folder belongs to one command at a time. Two runs into one
// --out would interleave their journals and replace each other's results
// and figures, so every command that writes there (run, plot, accuracy,
// optimize, factorial) first takes an exclusive flock on OUT/.hopperlab.lock
// and writes its pid, host, command and start time into it. The kernel
// drops the lock when the process ends, however it ends, so a lock file
// left by a killed run has no holder and is simply locked again; the file
// itself is never removed (removing it while another process opens it
// would let two hold different files). flock is honoured across the nodes
// of an NFS mount (Linux maps it to an NFS lock), so ranks and jobs on a
// cluster see each other's.
class OutputLock {
public:
    // Locks `dir`, which must exist. Throws OutputInUse when another process
    // holds the lock, std::runtime_error naming the path when the lock file
    // cannot be made (a link or a folder where it belongs, no permission).
    OutputLock(const std::string& dir, const std::string& command);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    static constexpr const char* kFileName = ".hopperlab.lock";

private:
    int fd_ = -1;
};

// A command that only reads a run's folder (movie; plot and export writing
// elsewhere) takes no lock in it and writes nothing there, so a read-only
// folder reads as well as any. It holds a shared flock on the folder's lock
// file, opened read-only, when there is one: a run writing the folder holds
// it exclusively, so reading a half-written folder is refused (OutputInUse
// naming the run), and a run started while it reads waits for nothing but
// is refused in turn. No lock file: no run has written there to conflict with.
class FolderReadLock {
public:
    explicit FolderReadLock(const std::string& dir);
    ~FolderReadLock();
    FolderReadLock(const FolderReadLock&) = delete;
    FolderReadLock& operator=(const FolderReadLock&) = delete;

private:
    int fd_ = -1;
};

// "DIR is in use by hopperlab run (pid 1234 on node07, since ...); wait
// for it to finish, or choose another --out".
class OutputInUse : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace hopperlab
