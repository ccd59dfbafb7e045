#pragma once
#include <string>
#include <vector>

namespace hopperlab {

// ffmpeg on PATH, or "" (it is found at run time, never required). Only a
// regular file this process may execute is taken: a folder named ffmpeg on
// PATH is passed over as the shell would pass it over.
std::string findFfmpeg();

// An H.264 MP4 of `pngs` (checked PNG frames of one size) through the
// program `ffmpeg`, written into `filmFd`, an empty file the caller created
// and opened for writing: each PNG exactly one video frame at `fps`, in the
// given order, the index first (+faststart), `comment` in its metadata.
// ffmpeg opens no name (it writes to its descriptor 3, a copy of `filmFd`).
// Throws std::runtime_error saying how ffmpeg failed: not started (errno),
// killed by a signal, an exit status, frames not read, or no MP4 written.
void writeMp4(const std::string& ffmpeg, const std::vector<std::string>& pngs, int fps, const std::string& comment,
              int filmFd);

}  // namespace hopperlab
