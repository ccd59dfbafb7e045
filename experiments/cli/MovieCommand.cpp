#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "figures/AnimatedPng.h"
#include "figures/Mp4Film.h"
#include "cli/Commands.h"
#include "experiment/Experiment.h"
#include "experiment/OutputNames.h"
#include "execution/DurableFile.h"
#include "execution/OutputLock.h"
#include "execution/OutputPlan.h"

extern char** environ;

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

// One snapshot of the series: its file and the time its name gives.
struct Snapshot {
    fs::path file;
    double time = 0;
};

// Everything a film is made from, settled and checked before a byte of it
// is written.
struct Film {
    std::vector<Snapshot> snapshots;
    std::vector<std::string> pngs;  // the snapshots' bytes, checked as PNG frames
    std::string format;             // "mp4" or "apng"
    std::string ffmpeg;             // the program, for mp4
    std::string out, partial;       // the film, and where it is made before it is renamed there
};

// "point003_sample001_t", how every snapshot name of the series begins
// (OutputNames.h), followed by its time and ".png".
std::string seriesPrefix(int point, int sample) {
    const std::string first = fs::path(snapshotFileName(point, sample, 0)).filename().string();
    return first.substr(0, first.rfind("_t") + 2);
}

// The snapshots of (point, sample) in DIR/snapshots, in time order. Names
// sort in time order only while the zero-padded tag keeps its width (up to
// 9999.999 s), so the order is that of the times the names give.
std::vector<Snapshot> snapshotSeries(const MovieCommandArgs& args) {
    const fs::path dir = fs::path(args.runDir) / "snapshots";
    const std::string prefix = seriesPrefix(args.point, args.sample);
    std::vector<Snapshot> series;
    std::error_code error;
    if (fs::is_directory(dir, error))
        for (const auto& entry : fs::directory_iterator(dir, error)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind(prefix, 0) != 0 || entry.path().extension() != ".png" || !entry.is_regular_file()) continue;
            const std::string tag = name.substr(prefix.size(), name.size() - prefix.size() - 4);
            char* end = nullptr;
            const double t = std::strtod(tag.c_str(), &end);
            if (!tag.empty() && *end == '\0') series.push_back({entry.path(), t});
        }
    if (series.empty())
        throw InputError(args.runDir, {}, "",
                         "no snapshots of point " + std::to_string(args.point) + ", sample " +
                             std::to_string(args.sample) + " (snapshots/" + prefix +
                             "*.png; the run's outputs.snapshots chooses them)");
    std::sort(series.begin(), series.end(), [](const Snapshot& a, const Snapshot& b) { return a.time < b.time; });
    return series;
}

// What a film's name says it is: "mp4" for .mp4, "apng" for .png or .apng
// (any case), "" for any other name.
std::string formatNamed(const std::string& film) {
    std::string extension = fs::path(film).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (extension == ".mp4") return "mp4";
    if (extension == ".png" || extension == ".apng") return "apng";
    return "";
}

// The film's format is --format, or else what its name says: a film is
// what its name says, so a name that says another format than --format,
// or none while --format is not given, is refused.
std::string filmFormat(const std::string& out, const std::string& asked) {
    const std::string named = formatNamed(out);
    if (!asked.empty() && !named.empty() && named != asked)
        throw InputError(out, {}, "",
                         "-o names " + std::string(named == "mp4" ? "an MP4" : "an animated PNG") +
                             " but --format asks for " + (asked == "mp4" ? "an MP4" : "an animated PNG") +
                             "; name it ." + (asked == "mp4" ? "mp4" : "png") + ", or leave --format out");
    if (asked.empty() && named.empty())
        throw InputError(out, {}, "",
                         "-o names no film format; name it .mp4 (MP4) or .png or .apng (animated PNG), or give "
                         "--format");
    return asked.empty() ? named : asked;
}

// DIR/movie_point<P>_sample<S>.mp4 or .png: the film's place when -o is not given.
std::string defaultFilm(const MovieCommandArgs& args, const std::string& format) {
    char name[64];
    std::snprintf(name, sizeof name, "movie_point%03d_sample%03d.%s", args.point, args.sample,
                  format == "mp4" ? "mp4" : "png");
    return (fs::path(args.runDir) / name).string();
}

// Where the film is made: hidden beside it and tagged with this process
// (no other command's file, none a name of the run's), so the rename that
// puts the film in place stays within one file system.
std::string partialFilm(const std::string& out) {
    const fs::path film(out);
    // Appended piece by piece: GCC 12 warns (-Wrestrict, its bug 105329) on
    // "." + a string inlined here.
    std::string name = ".";
    name += film.filename().string();
    name += ".partial-" + std::to_string(::getpid());
    return (film.parent_path() / name).string();
}

std::string readFrame(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    if (!in.good() && !in.eof()) throw InputError(file.string(), {}, "", "cannot be read");
    return bytes;
}

// The snapshots' bytes, every one a whole PNG of the first one's size and
// pixel format: a damaged frame is refused, naming it, before either
// format's film is begun (ffmpeg would take it in silently).
std::vector<std::string> readFrames(const std::vector<Snapshot>& snapshots) {
    std::vector<std::string> pngs, names;
    for (const Snapshot& s : snapshots) {
        pngs.push_back(readFrame(s.file));
        names.push_back(s.file.string());
    }
    checkPngFrames(pngs, names);
    return pngs;
}

// The film of `args`, or the reason there can be none (any exception: bad
// input). Nothing the command reads is in the way of what it writes: the
// snapshots are its inputs, and the film and its partial file are checked
// as outputs (never a snapshot, a run's record, a folder or a link).
Film planFilm(const MovieCommandArgs& args) {
    Film film;
    film.snapshots = snapshotSeries(args);
    film.ffmpeg = findFfmpeg();
    std::string format = args.format;
    if (args.outFile.empty() && format.empty()) {
        format = film.ffmpeg.empty() ? "apng" : "mp4";
        if (film.ffmpeg.empty()) std::fprintf(stderr, "note: ffmpeg is not on PATH: writing an animated PNG\n");
    }
    // By default the film goes into the run folder: the one write there.
    if (args.outFile.empty() && ::access(args.runDir.c_str(), W_OK) != 0)
        throw InputError(args.runDir, {}, "", "is not writable; give -o elsewhere (the film goes there by default)");
    film.out = args.outFile.empty() ? defaultFilm(args, format) : args.outFile;
    film.partial = partialFilm(film.out);
    OutputPlan plan("-o");
    for (const Snapshot& s : film.snapshots) plan.input(s.file.string());
    plan.file(film.out);
    plan.file(film.partial);
    plan.check();
    film.format = filmFormat(film.out, format);
    if (film.format == "mp4" && film.ffmpeg.empty())
        throw InputError(film.out, {}, "",
                         "an MP4 needs the ffmpeg program on PATH (apt-get install ffmpeg); an animated PNG "
                         "(.png, --format apng) needs nothing");
    film.pngs = readFrames(film.snapshots);
    return film;
}

// What the MP4 holds, for its comment: "hopperlab movie of /runs/a: point
// 0, sample 1, 5 snapshots from t = 0 s to t = 1.2 s".
std::string filmComment(const Film& film, const MovieCommandArgs& args) {
    char text[160];
    std::snprintf(text, sizeof text, "point %d, sample %d, %zu snapshots from t = %g s to t = %g s", args.point,
                  args.sample, film.snapshots.size(), film.snapshots.front().time, film.snapshots.back().time);
    std::error_code ignored;
    return "hopperlab movie of " + fs::absolute(args.runDir, ignored).lexically_normal().string() + ": " + text;
}

// The film's bytes into `fd`, the partial film, made to last.
void fillFilm(const Film& film, int fd, const MovieCommandArgs& args) {
    if (film.format == "mp4") {
        writeMp4(film.ffmpeg, film.pngs, args.fps, filmComment(film, args), fd);
    } else if (!writeWhole(fd, animatedPng(film.pngs, {}, args.fps))) {
        throw std::runtime_error(std::string("cannot write: ") + std::strerror(errno));
    }
    if (::fsync(fd) != 0) throw std::runtime_error(std::string("cannot write: ") + std::strerror(errno));
}

// The film into the partial file, which is then renamed over `out`: a film
// is whole or not there, and `out` is never written through a link.
void makeFilm(const Film& film, const MovieCommandArgs& args) {
    const int fd = createNewFile(film.partial);
    auto fail = [&](const std::string& why) {
        ::unlink(film.partial.c_str());
        throw std::runtime_error(film.out + ": " + why);
    };
    try {
        fillFilm(film, fd, args);
    } catch (const std::exception& e) {
        ::close(fd);
        fail(e.what());
    }
    if (::close(fd) != 0) fail(std::string("cannot write: ") + std::strerror(errno));
    // A link or folder put at `out` while the film was made is not replaced.
    try {
        refuseNonRegularOutput(film.out);
    } catch (...) {
        ::unlink(film.partial.c_str());
        throw;
    }
    if (::rename(film.partial.c_str(), film.out.c_str()) != 0)
        fail(std::string("cannot replace: ") + std::strerror(errno));
}

}  // namespace

// A snapshot series of one (point, sample) of a finished run as a film.
int movieCommand(const MovieCommandArgs& args) {
    // A run still writing its snapshots there holds the folder; this
    // command only reads it (a shared lock, no lock file made).
    std::unique_ptr<FolderReadLock> reading;
    Film film;
    try {
        reading = std::make_unique<FolderReadLock>(args.runDir);
        film = planFilm(args);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        makeFilm(film, args);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    std::printf("movie: %s (%zu frames at %d per second, %g s)\n", film.out.c_str(), film.snapshots.size(), args.fps,
                double(film.snapshots.size()) / args.fps);
    return kExitDone;
}

}  // namespace hopperlab
