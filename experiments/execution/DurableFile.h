#pragma once
#include <string>

namespace hopperlab {

// Outputs are never written through a name that exists as something else:
// a symbolic link, a folder or a special file where an output belongs is
// an error (std::runtime_error naming the path), never followed.
void refuseNonRegularOutput(const std::string& path);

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
