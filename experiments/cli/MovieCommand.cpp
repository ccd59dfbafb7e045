#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "figures/AnimatedPng.h"
#include "cli/Commands.h"
#include "experiment/OutputNames.h"
#include "execution/DurableFile.h"
#include "execution/OutputLock.h"

extern char** environ;

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

// ffmpeg on PATH, or "" (it is found at run time, never required).
std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// An H.264 MP4 through ffmpeg (the frames as a concat list, each shown for
// 1/fps s), written beside `out` and renamed over it.
int writeMp4(const std::string& ffmpeg, const std::vector<fs::path>& frames, int fps, const std::string& out) {
    const std::string list = out + ".frames.txt", partial = out + ".partial.mp4";
    {
        std::ofstream l(list);
        for (const fs::path& f : frames) {
            std::string quoted;  // ffmpeg's concat syntax: '...' with ' as '\''
            for (char c : fs::absolute(f).string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
            l << "file '" << quoted << "'\nduration " << 1.0 / fps << "\n";
        }
    }
    const std::string rate = std::to_string(fps);
    std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-f", "concat", "-safe", "0", "-i", list,
                                     "-r", rate, "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                     // H.264 needs even sides.
                                     "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", partial};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    int status = 0;
    const bool ran = posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) == 0 &&
                     waitpid(pid, &status, 0) == pid;
    std::error_code ignored;
    fs::remove(list, ignored);
    if (!ran || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fs::remove(partial, ignored);
        std::fprintf(stderr, "error: ffmpeg could not write %s (exit status %d); --format apng needs no ffmpeg\n",
                     out.c_str(), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
        return kExitFailure;
    }
    fs::rename(partial, out);
    return kExitDone;
}

}  // namespace

// A snapshot series of one (point, sample) of a finished run as a film.
int movieCommand(const MovieCommandArgs& args) {
    const fs::path dir = fs::path(args.runDir) / "snapshots";
    char prefix[64];
    std::snprintf(prefix, sizeof prefix, "point%03d_sample%03d_t", args.point, args.sample);
    std::vector<fs::path> frames;
    std::error_code error;
    if (fs::is_directory(dir, error))
        for (const auto& entry : fs::directory_iterator(dir, error)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind(prefix, 0) == 0 && entry.path().extension() == ".png" && entry.is_regular_file())
                frames.push_back(entry.path());
        }
    if (frames.empty()) {
        std::fprintf(stderr,
                     "error: %s: no snapshots of point %d, sample %d (snapshots/%s*.png; the run's "
                     "outputs.snapshots chooses them)\n",
                     args.runDir.c_str(), args.point, args.sample, prefix);
        return kExitBadInput;
    }
    // A run still writing its snapshots there holds the folder.
    std::unique_ptr<OutputLock> lock;
    try {
        lock = std::make_unique<OutputLock>(args.runDir, "movie");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    // The time tag is zero-padded (t0012.340), so names sort in time order.
    std::sort(frames.begin(), frames.end());
    std::string format = args.format;
    const std::string ffmpeg = findFfmpeg();
    if (format.empty()) {
        format = ffmpeg.empty() ? "apng" : "mp4";
        if (ffmpeg.empty()) std::fprintf(stderr, "note: ffmpeg is not on PATH: writing an animated PNG\n");
    }
    if (format == "mp4" && ffmpeg.empty()) {
        std::fprintf(stderr, "error: --format mp4 needs the ffmpeg program on PATH (apt-get install ffmpeg); "
                             "--format apng needs nothing\n");
        return kExitBadInput;
    }
    char base[64];
    std::snprintf(base, sizeof base, "movie_point%03d_sample%03d.%s", args.point, args.sample,
                  format == "mp4" ? "mp4" : "png");
    const std::string out = args.outFile.empty() ? (fs::path(args.runDir) / base).string() : args.outFile;
    try {
        refuseNonRegularOutput(out);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    const int code = [&] {
        if (format == "mp4") return writeMp4(ffmpeg, frames, args.fps, out);
        try {
            std::vector<std::string> pngs, names;
            for (const fs::path& f : frames) {
                pngs.push_back(readFile(f));
                names.push_back(f.string());
            }
            writeFileReplacing(out, animatedPng(pngs, names, args.fps));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "error: %s\n", e.what());
            return kExitFailure;
        }
        return kExitDone;
    }();
    if (code == kExitDone)
        std::printf("movie: %s (%zu frames at %d per second, %.1f s)\n", out.c_str(), frames.size(), args.fps,
                    double(frames.size()) / args.fps);
    return code;
}

}  // namespace hopperlab
