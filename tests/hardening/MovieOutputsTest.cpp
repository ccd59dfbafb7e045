// `hopperlab movie` writes its film and nothing else: never over one of its
// own frames or another run's record, never into a folder or through a
// link (its partial file included), nothing at all in the run folder when
// -o points elsewhere (a read-only run folder reads as well as any), and
// never a film that is not what its name says. Every refusal comes before
// ffmpeg is started, so these tests put a stand-in `ffmpeg` on PATH that
// leaves a marker file when it is called, and need no real ffmpeg; the
// stand-in also fails, is killed, or is no program at all, for the
// command's report of how ffmpeg failed.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Launch.h"
#include "ScratchFolder.h"
#include "figures/AnimatedPng.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const char* kFilm = R"(
name: film
scene:
  particles: {count: 120}
run: {duration: 1.2, warmup: 1, samples: 1, seed: 5, band: {snapshots: 4}}
outputs:
  snapshots: {every: 0.3, size: [128, 200]}
)";

// Every entry under `dir` (the folder itself included) with its bytes and
// modification time: equal before and after, nothing was written there,
// not even a file made and removed again.
std::map<std::string, std::string> stateOf(const fs::path& dir) {
    std::map<std::string, std::string> state;
    auto record = [&](const fs::path& p) {
        struct stat st {};
        lstat(p.c_str(), &st);
        state[p.string()] = std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec) + " " +
                            std::to_string(st.st_mode) + " " + (S_ISREG(st.st_mode) ? readFile(p.string()) : "");
    };
    record(dir);
    for (const auto& e : fs::recursive_directory_iterator(dir)) record(e.path());
    return state;
}

class MovieOutputs : public ::testing::Test {
protected:
    // One run with a snapshot series for the whole suite; each test gets a copy.
    static void SetUpTestSuite() {
        made = std::make_unique<ScratchFolder>("movie-outputs");
        std::ofstream(*made / "film.yaml") << kFilm;
        const Outcome o = runHopperlab(
            {"run", (*made / "film.yaml").string(), "--out", (*made / "run").string(), "--quiet", "--jobs", "1"});
        ASSERT_EQ(o.exitCode, 0) << o.err;
    }
    static void TearDownTestSuite() { made.reset(); }

    void SetUp() override {
        ASSERT_TRUE(fs::exists(*made / "run" / "snapshots"));
        fs::copy(*made / "run", run, fs::copy_options::recursive);
        for (const auto& e : fs::directory_iterator(run / "snapshots")) frames.push_back(e.path());
        std::sort(frames.begin(), frames.end());
        ASSERT_EQ(frames.size(), 5u);
        fs::create_directories(bin);
    }
    void TearDown() override {
        // A test that made the run folder read-only gives it back.
        fs::permissions(run, fs::perms::owner_all, fs::perm_options::add);
        for (const auto& e : fs::recursive_directory_iterator(run))
            fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add);
    }

    // A stand-in ffmpeg in bin/: a shell script that leaves `marker`, then
    // does `then` ("exit 0", "exit 3", "kill -9 $$"; PATH is bin/ alone).
    void fakeFfmpeg(const std::string& then) {
        std::ofstream(bin / "ffmpeg") << "#!/bin/sh\n: > '" << marker.string() << "'\n" << then << "\n";
        fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    }
    // `unprivileged`: as user nobody when this is root, so that a folder's
    // permission bits apply (Launch.h).
    Outcome movie(std::vector<std::string> args, const std::string& path = "", bool unprivileged = false) {
        args.insert(args.begin(), {"movie", run.string()});
        Launch launch{"", {{"PATH", path.empty() ? bin.string() : path}}};
        launch.unprivileged = unprivileged;
        return runHopperlab(args, launch);
    }
    // Nothing but `film` was made beside it: no partial file is left.
    void expectOnlyFilmsIn(const fs::path& folder, const std::vector<std::string>& films) {
        for (const auto& e : fs::directory_iterator(folder)) {
            const std::string name = e.path().filename().string();
            EXPECT_NE(std::find(films.begin(), films.end(), name), films.end()) << "left behind: " << e.path();
        }
    }

    static std::unique_ptr<ScratchFolder> made;
    ScratchFolder dir{"movie-outputs"};
    const fs::path run = dir / "run", bin = dir / "bin", marker = dir / "ffmpeg-was-called";
    std::vector<fs::path> frames;
};

std::unique_ptr<ScratchFolder> MovieOutputs::made;

TEST_F(MovieOutputs, TheResultsFileIsNeverReplacedByAFilm) {
    fakeFfmpeg("exit 0");
    const std::string results = readFile((run / "results.h5").string());
    ASSERT_FALSE(results.empty());
    for (const char* format : {"mp4", "apng"}) {
        const Outcome o = movie({"-o", (run / "results.h5").string(), "--format", format});
        EXPECT_EQ(o.exitCode, 2) << o.err;
        EXPECT_NE(o.err.find("results.h5: is an HDF5 file"), std::string::npos) << o.err;
        EXPECT_EQ(readFile((run / "results.h5").string()), results);
    }
    EXPECT_FALSE(fs::exists(marker));
}

TEST_F(MovieOutputs, AFrameOfTheFilmIsNeverReplacedByIt) {
    fakeFfmpeg("exit 0");
    const std::string frame = readFile(frames[2].string());
    Outcome o = movie({"-o", frames[2].string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("is an input of this command"), std::string::npos) << o.err;
    // Another name of the same file: a hard link, a path through "..".
    fs::create_hard_link(frames[2], dir / "same.png");
    o = movie({"-o", (dir / "same.png").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    o = movie({"-o", (run / "snapshots" / ".." / "snapshots" / frames[2].filename()).string(), "--format", "mp4"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(readFile(frames[2].string()), frame);
    EXPECT_FALSE(fs::exists(marker));
}

TEST_F(MovieOutputs, AFolderOrALinkAtTheOutputIsRefused) {
    fakeFfmpeg("exit 0");
    fs::create_directories(dir / "film.png");
    Outcome o = movie({"-o", (dir / "film.png").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("is a folder where an output file belongs"), std::string::npos) << o.err;
    EXPECT_TRUE(fs::is_empty(dir / "film.png"));
    std::ofstream(dir / "victim") << "keep";
    fs::create_symlink(dir / "victim", dir / "film.mp4");
    o = movie({"-o", (dir / "film.mp4").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("is a symbolic link"), std::string::npos) << o.err;
    EXPECT_EQ(readFile((dir / "victim").string()), "keep");
    EXPECT_FALSE(fs::exists(marker));
}

// The frame list and partial MP4 of earlier versions were opened at fixed
// names beside the film, through whatever link was there; links planted at
// those names now stay as they were, and so do their targets.
TEST_F(MovieOutputs, NoFileIsCreatedThroughALink) {
    fakeFfmpeg("exit 0");
    const fs::path out = dir / "out";
    fs::create_directories(out);
    std::ofstream(dir / "victim") << "keep";
    for (const char* name : {"film.png.frames.txt", "film.png.partial.mp4", ".film.png.partial"})
        fs::create_symlink(dir / "victim", out / name);
    const Outcome o = movie({"-o", (out / "film.png").string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(readFile((dir / "victim").string()), "keep");
    EXPECT_EQ(readFile((out / "film.png").string()).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    expectOnlyFilmsIn(out, {"film.png", "film.png.frames.txt", "film.png.partial.mp4", ".film.png.partial"});
    for (const char* name : {"film.png.frames.txt", "film.png.partial.mp4", ".film.png.partial"})
        EXPECT_TRUE(fs::is_symlink(out / name)) << name;
}

// A read-only run folder: the film goes elsewhere, and nothing in the run
// folder changes, not its lock file, not its listing.
TEST_F(MovieOutputs, AReadOnlyRunFolderIsReadAndLeftAsItWas) {
    if (!unprivilegedCanRun(dir.string()))
        GTEST_SKIP() << "user nobody cannot start " HOPPERLAB_EXE " in " << dir.string()
                     << " (a folder above one of them is closed to other users)";
    fakeFfmpeg("exit 0");
    ASSERT_TRUE(fs::exists(run / ".hopperlab.lock"));
    ASSERT_EQ(std::system(("chmod -R a-w '" + run.string() + "'").c_str()), 0);
    const std::map<std::string, std::string> before = stateOf(run);
    // Elsewhere: a folder the unprivileged user may write into.
    const fs::path open = dir / "open";
    fs::create_directories(open);
    ::chmod(open.c_str(), 0777);
    const Outcome o = movie({"-o", (open / "x.png").string()}, "", true);
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(stateOf(run), before);
    EXPECT_EQ(readFile((open / "x.png").string()).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_FALSE(fs::exists(marker));
}

TEST_F(MovieOutputs, WithoutOutTheRunFolderMustBeWritable) {
    if (!unprivilegedCanRun(dir.string()))
        GTEST_SKIP() << "user nobody cannot start " HOPPERLAB_EXE " in " << dir.string()
                     << " (a folder above one of them is closed to other users)";
    ASSERT_EQ(std::system(("chmod -R a-w '" + run.string() + "'").c_str()), 0);
    const Outcome o = movie({"--format", "apng"}, "", true);
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find(run.string() + ": is not writable; give -o elsewhere"), std::string::npos) << o.err;
}

// A run still writing the folder holds its lock: the movie waits for it.
TEST_F(MovieOutputs, AFolderARunIsWritingIsNotRead) {
    const int fd = ::open((run / ".hopperlab.lock").c_str(), O_RDWR);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    ASSERT_EQ(::ftruncate(fd, 0), 0);
    const std::string holder = "pid 4242\nhost node07\ncommand run\n";
    ASSERT_EQ(::write(fd, holder.data(), holder.size()), ssize_t(holder.size()));
    const Outcome o = movie({"-o", (dir / "x.png").string()});
    ::close(fd);
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("is being written by hopperlab run (pid 4242 on node07"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// A damaged frame is refused in either format, naming it, before ffmpeg
// could take it in.
TEST_F(MovieOutputs, ADamagedFrameMakesNoFilm) {
    fakeFfmpeg("exit 0");
    std::string png = readFile(frames[3].string());
    png[60] = char(png[60] ^ 1);
    std::ofstream(frames[3], std::ios::binary | std::ios::trunc) << png;
    for (const char* film : {"film.mp4", "film.png"}) {
        const Outcome o = movie({"-o", (dir / film).string()});
        EXPECT_EQ(o.exitCode, 2) << film << ": " << o.err;
        EXPECT_NE(o.err.find(frames[3].string() + ": damaged PNG"), std::string::npos) << o.err;
        EXPECT_FALSE(fs::exists(dir / film));
    }
    EXPECT_FALSE(fs::exists(marker));
}

// -o's name says the format unless --format says it; a contradiction or a
// name saying none is refused.
TEST_F(MovieOutputs, TheFormatFollowsTheNameOfTheFilm) {
    fakeFfmpeg("exit 0");
    Outcome o = movie({"-o", (dir / "film.png").string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(readFile((dir / "film.png").string()).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    o = movie({"-o", (dir / "film.APNG").string()});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_FALSE(fs::exists(marker)) << "an animated PNG needs no ffmpeg";
    o = movie({"-o", (dir / "other.png").string(), "--format", "mp4"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("-o names an animated PNG but --format asks for an MP4; name it .mp4"), std::string::npos)
        << o.err;
    o = movie({"-o", (dir / "other.mp4").string(), "--format", "apng"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    o = movie({"-o", (dir / "other").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("-o names no film format"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(marker));
    expectOnlyFilmsIn(dir, {"run", "bin", "film.png", "film.APNG"});
}

// Only a regular executable file is taken for ffmpeg: a folder of that
// name on PATH is passed over.
TEST_F(MovieOutputs, AFolderNamedFfmpegIsNoProgram) {
    fs::create_directories(dir / "decoy" / "ffmpeg");
    Outcome o = movie({"-o", (dir / "film.mp4").string()}, (dir / "decoy").string());
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("an MP4 needs the ffmpeg program on PATH"), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("exit status"), std::string::npos) << o.err;
    fakeFfmpeg("exit 3");
    o = movie({"-o", (dir / "film.mp4").string()}, (dir / "decoy").string() + ":" + bin.string());
    EXPECT_TRUE(fs::exists(marker)) << "the program after the folder is found";
    EXPECT_NE(o.err.find("exit status 3"), std::string::npos) << o.err;
}

TEST_F(MovieOutputs, AnFfmpegThatFailsSaysHow) {
    const std::map<std::string, std::string> cases = {
        {"exit 3", "ffmpeg failed (exit status 3)"},
        {"kill -9 $$", "ffmpeg was killed by signal 9"},
        {"/bin/cat > /dev/null; exit 0", "ffmpeg ended well but wrote no MP4"},
    };
    for (const auto& [then, says] : cases) {
        fakeFfmpeg(then);
        const Outcome o = movie({"-o", (dir / "film.mp4").string()});
        EXPECT_EQ(o.exitCode, 1) << then << ": " << o.err;
        EXPECT_NE(o.err.find(says), std::string::npos) << then << ": " << o.err;
        EXPECT_TRUE(fs::exists(marker)) << then;
        EXPECT_FALSE(fs::exists(dir / "film.mp4")) << then;
        expectOnlyFilmsIn(dir, {"run", "bin", "ffmpeg-was-called"});
        fs::remove(marker);
    }
}

// `png` with a text chunk of `size` bytes after its header: a whole PNG,
// as large as a test needs.
std::string paddedPng(const std::string& png, std::size_t size) {
    const std::string body = "tEXt" + std::string("Comment\0", 8) + std::string(size, 'x');
    std::string chunk;
    auto put = [&](std::uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) chunk += char((v >> shift) & 0xff);
    };
    put(std::uint32_t(body.size() - 4));
    chunk += body;
    put(std::uint32_t(pngCrc(reinterpret_cast<const unsigned char*>(body.data()), body.size())));
    return png.substr(0, 33) + chunk + png.substr(33);  // signature and IHDR: 8 + 25 bytes
}

// An ffmpeg that ends before it has read the frames (more than a pipe
// holds) leaves this command to say so, not to die of SIGPIPE with it.
TEST_F(MovieOutputs, AnFfmpegThatStopsReadingEndsNoMoreThanItself) {
    for (const fs::path& frame : frames) {
        const std::string padded = paddedPng(readFile(frame.string()), 200000);
        std::ofstream(frame, std::ios::binary | std::ios::trunc) << padded;
    }
    fakeFfmpeg("exit 0");
    const Outcome o = movie({"-o", (dir / "film.mp4").string()});
    EXPECT_EQ(o.exitCode, 1) << o.err;
    EXPECT_NE(o.err.find("ffmpeg stopped reading the frames before the last one"), std::string::npos) << o.err;
    EXPECT_TRUE(fs::exists(marker));
    expectOnlyFilmsIn(dir, {"run", "bin", "ffmpeg-was-called"});
    // The same frames make an animated PNG: they are whole PNGs.
    EXPECT_EQ(movie({"-o", (dir / "film.png").string()}).exitCode, 0);
}

// A regular executable file the system cannot start: posix_spawn's own
// error, not an exit status.
TEST_F(MovieOutputs, AnFfmpegThatCannotStartSaysWhy) {
    std::ofstream(bin / "ffmpeg") << "no program at all\n";
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    const Outcome o = movie({"-o", (dir / "film.mp4").string()});
    EXPECT_EQ(o.exitCode, 1) << o.err;
    EXPECT_NE(o.err.find("cannot start ffmpeg (" + (bin / "ffmpeg").string() + "): Exec format error"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(o.err.find("exit status"), std::string::npos) << o.err;
    expectOnlyFilmsIn(dir, {"run", "bin"});
}

}  // namespace
}  // namespace hopperlab::testing
