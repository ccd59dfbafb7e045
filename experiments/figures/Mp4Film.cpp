#include "figures/Mp4Film.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"

extern char** environ;

namespace hopperlab {

namespace fs = std::filesystem;

// ffmpeg on PATH, or "" (it is found at run time, never required). Only a
// regular file this process may execute is taken: a folder named ffmpeg on
// PATH is passed over as the shell would pass it over.
std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
        struct stat st;
        if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
            return candidate.string();
    }
    return "";
}

namespace {

// ffmpeg's descriptor for the partial film: the file this command created,
// which ffmpeg opens as /dev/fd/3, so it opens no name in the folder where
// a link could have been planted meanwhile (and can seek in it, as
// +faststart needs).
constexpr int kFilmDescriptor = 3;

// The frames come in on ffmpeg's stdin, one PNG after another, each one
// video frame at `fps` (image2pipe), passed through without any frame
// dropped or repeated whatever the rate (-vsync passthrough: its newer
// name, -fps_mode, is unknown to ffmpeg before 5.1); +faststart puts the
// index (moov) before the data, so a player starts before it has it all.
std::vector<std::string> ffmpegArguments(const std::string& ffmpeg, int fps, const std::string& comment) {
    return {ffmpeg, "-nostdin", "-y", "-loglevel", "error",
            "-f", "image2pipe", "-c:v", "png", "-framerate", std::to_string(fps), "-i", "-",
            "-vsync", "passthrough", "-c:v", "libx264", "-pix_fmt", "yuv420p",
            // H.264 needs even sides.
            "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart", "-metadata", "comment=" + comment,
            "-f", "mp4", "/dev/fd/" + std::to_string(kFilmDescriptor)};
}

// What ffmpeg did wrong, and the way around it.
std::runtime_error ffmpegFailed(const std::string& why) {
    return std::runtime_error(why + "; an animated PNG (.png, --format apng) needs no ffmpeg");
}

// How ffmpeg ended, from waitpid's status: "" when it succeeded.
std::string ffmpegFailure(int status) {
    if (WIFSIGNALED(status))
        return "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
               strsignal(WTERMSIG(status)) + ")";
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        return "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    return "";
}

// Starts ffmpeg with `frames` (a pipe's read end) as its stdin and `filmFd`
// as its descriptor 3. Returns its pid; throws naming why it did not start.
pid_t startFfmpeg(std::vector<std::string> args, int frames, int filmFd) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, frames, STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, filmFd, kFilmDescriptor);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) throw ffmpegFailed("cannot start ffmpeg (" + args[0] + "): " + std::strerror(error));
    return pid;
}

// Feeds the frames to ffmpeg's stdin; false when ffmpeg stopped reading
// them (it ended early: its status says why). SIGPIPE is ignored meanwhile,
// so an ffmpeg that ends early does not end this command with it.
bool feedFrames(int framesPipe, const std::vector<std::string>& pngs) {
    struct sigaction ignore {}, previous {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &previous);
    bool fed = true;
    for (const std::string& png : pngs)
        if (!(fed = writeWhole(framesPipe, png))) break;
    ::sigaction(SIGPIPE, &previous, nullptr);
    return fed;
}

// waitpid's status of the child `pid` once it has ended.
int statusOf(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error(std::string("cannot wait for ffmpeg: ") + std::strerror(errno));
    return status;
}

// An ffmpeg that ends well but writes no MP4 (a stand-in, a broken build)
// leaves no film: an MP4 begins with its ftyp box. `fd` is write-only, so
// the film is read back as ffmpeg wrote it, through /dev/fd.
void refuseNonMp4(int fd) {
    char head[8] = {};
    const int reader = ::open(("/dev/fd/" + std::to_string(fd)).c_str(), O_RDONLY | O_CLOEXEC);
    const bool read = reader >= 0 && ::pread(reader, head, sizeof head, 0) == ssize_t(sizeof head);
    if (reader >= 0) ::close(reader);
    if (!read || std::memcmp(head + 4, "ftyp", 4) != 0) throw ffmpegFailed("ffmpeg ended well but wrote no MP4");
}

}  // namespace

void writeMp4(const std::string& ffmpeg, const std::vector<std::string>& pngs, int fps, const std::string& comment,
              int filmFd) {
    int frames[2];
    if (::pipe2(frames, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    // Descriptor 3 may be one of ours already: ffmpeg gets a copy above it,
    // which dup2 onto 3 hands over (a descriptor dup2'd onto itself would
    // keep its close-on-exec).
    const int filmCopy = ::fcntl(filmFd, F_DUPFD_CLOEXEC, kFilmDescriptor + 1);
    pid_t pid = -1;
    try {
        if (filmCopy < 0)
            throw std::runtime_error(std::string("cannot pass the film to ffmpeg: ") + std::strerror(errno));
        pid = startFfmpeg(ffmpegArguments(ffmpeg, fps, comment), frames[0], filmCopy);
    } catch (...) {
        ::close(frames[0]), ::close(frames[1]);
        if (filmCopy >= 0) ::close(filmCopy);
        throw;
    }
    ::close(frames[0]), ::close(filmCopy);
    const bool fed = feedFrames(frames[1], pngs);
    ::close(frames[1]);
    if (const std::string failure = ffmpegFailure(statusOf(pid)); !failure.empty()) throw ffmpegFailed(failure);
    if (!fed) throw ffmpegFailed("ffmpeg stopped reading the frames before the last one");
    refuseNonMp4(filmFd);
}

}  // namespace hopperlab
