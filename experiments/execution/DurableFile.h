#pragma once
#include <string>

namespace hopperlab {

// Every file and folder a command creates is made by createNewFile,
// openOwnFile or createFolder: none of them follows a symbolic link at the
// name it creates, so a link planted where an output or a temporary
// belongs is refused, never written through (std::runtime_error naming the
// path). The PNG writer of render/ does the same with its own O_EXCL open:
// that module links nothing of the application.

// A new regular file at `path`, opened for writing (O_CREAT | O_EXCL |
// O_NOFOLLOW): anything already at the name, a link included, is an error.
// Returns the descriptor, which the caller closes.
int createNewFile(const std::string& path);

// The regular file at `path`, created when missing, opened with `flags`
// (O_RDWR or O_WRONLY, plus O_NONBLOCK or O_APPEND): for the files a
// command keeps appending to or locking (the journal, the lock file). A
// link, folder or special file at the name is an error.
int openOwnFile(const std::string& path, int flags);

// The folder `path`, made when missing together with its missing parents.
// The folder itself must not be a symbolic link or anything but a folder
// (a link planted at snapshots/ or confirm/ is refused); folders above it
// that already exist are the user's, links among them included.
void createFolder(const std::string& path);

// The reason of a message "PATH: reason" thrown for `path`, for a caller
// that names the path itself; the whole message when it starts otherwise.
std::string withoutPath(const std::string& message, const std::string& path);

// Outputs are never written through a name that exists as something else:
// a symbolic link, a folder or a special file where an output belongs is
// an error (std::runtime_error naming the path), never followed.
void refuseNonRegularOutput(const std::string& path);

// Writes all of `bytes` to the descriptor `fd` (a file or a pipe),
// through short writes and interrupts; false, with errno set, when it cannot.
bool writeWhole(int fd, const std::string& bytes);

// Writes `content` to a new file beside `path` (O_EXCL | O_NOFOLLOW),
// flushes it to disk and renames it over `path`; on any failure the new
// file is removed, `path` is left as it was, and std::runtime_error names
// the path and the reason.
void writeFileReplacing(const std::string& path, const std::string& content);

// The whole of a small text file a summary reads back (a recorded table);
// std::invalid_argument "PATH: cannot be read" when it cannot be opened or
// read, which the commands report as bad input.
std::string readTableFile(const std::string& path);

}  // namespace hopperlab
