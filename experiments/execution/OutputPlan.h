#pragma once
#include <functional>
#include <string>
#include <vector>

namespace hopperlab {

// What a command will write, checked as a whole before it writes anything,
// so that a refusal replaces nothing. An output is refused when it is
//  - a symbolic link, a folder or a special file (DurableFile.h);
//  - one of the command's own inputs (the same file, by inode: a hard link
//    or another spelling of the path is caught too);
//  - a record of a run: a results, optimize or trajectory file (HDF5), a
//    sample journal or an output folder's lock file, found by what the file
//    holds, not by its name. Only the command that made such a record may
//    replace it, when its `ownRecord` check says the record is its own.
// Refusals are InputError (exit 2) naming the path and the flag that chose it.
class OutputPlan {
public:
    // `flag`: the option that chose where the outputs go ("--out", "-o").
    explicit OutputPlan(std::string flag) : flag_(std::move(flag)) {}

    // A file the command reads.
    void input(const std::string& path) { inputs_.push_back(path); }

    // "" when the record at `path` is the command's own to replace (the
    // same run's earlier results), else why it is another's.
    using RecordOwner = std::function<std::string(const std::string& path)>;
    // A file the command will create or replace.
    void file(const std::string& path, RecordOwner ownRecord = {});
    // A folder the command will create or write into: it must not be a
    // link, a file, or one of the inputs.
    void folder(const std::string& path);

    // Throws InputError at the first output in the way.
    void check() const;

private:
    struct Output {
        std::string path;
        bool folder = false;
        RecordOwner ownRecord;
    };
    std::string flag_;
    std::vector<std::string> inputs_;
    std::vector<Output> outputs_;
};

// What kind of run record the file at `path` is, from its first bytes:
// "an HDF5 file (a run's results, an optimize file or a trajectory)",
// "a sample journal", "an output folder's lock file"; "" for anything else
// (or nothing there).
std::string runRecordKind(const std::string& path);

}  // namespace hopperlab
