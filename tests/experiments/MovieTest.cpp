#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "figures/AnimatedPng.h"
#include "Launch.h"
#include "ScratchFolder.h"

// `hopperlab movie`: a real snapshot series as an animated PNG, checked
// chunk by chunk against the PNG and APNG specifications (CRCs by zlib,
// not by the code under test), and as an MP4 checked by ffprobe (frame
// count, metadata) and box by box; and its errors. The refusals and
// ffmpeg's failures are tested without ffmpeg in tests/hardening/MovieOutputsTest.cpp.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;
using namespace testing;

std::uint32_t be32(const std::string& s, std::size_t at) {
    const auto* b = reinterpret_cast<const unsigned char*>(s.data() + at);
    return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3];
}

struct Chunk {
    std::string type, data;
};

// The chunks of a PNG, each CRC checked with zlib.
std::vector<Chunk> chunks(const std::string& png) {
    std::vector<Chunk> out;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::uint32_t n = be32(png, at);
        const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(png.data() + at + 4), n + 4);
        EXPECT_EQ(crc, be32(png, at + 8 + n)) << png.substr(at + 4, 4) << " at " << at;
        out.push_back({png.substr(at + 4, 4), png.substr(at + 8, n)});
        at += 12 + n;
    }
    return out;
}

class Movie : public ::testing::Test {
protected:
    void SetUp() override {
        std::ofstream(dir / "film.yaml") << R"(
name: film
scene:
  particles: {count: 120}
run: {duration: 1.2, warmup: 1, samples: 1, seed: 5, band: {snapshots: 4}}
outputs:
  snapshots: {every: 0.3, size: [128, 200]}
)";
        const Outcome run = runHopperlab({"run", (dir / "film.yaml").string(), "--out", (dir / "run").string(), "--quiet", "--jobs", "1"});
        ASSERT_EQ(run.exitCode, 0) << run.err;
        for (const auto& e : fs::directory_iterator(dir / "run" / "snapshots")) frames.push_back(e.path());
        std::sort(frames.begin(), frames.end());
    }
    testing::ScratchFolder dir{"movie"};
    std::vector<fs::path> frames;
};

TEST_F(Movie, TheSnapshotSeriesBecomesAnAnimatedPngFrameByFrame) {
    ASSERT_EQ(frames.size(), 5u);  // t = 0, 0.3, 0.6, 0.9, 1.2
    const fs::path film = dir / "film.png";
    const Outcome o = runHopperlab({"movie", (dir / "run").string(), "--format", "apng", "--fps", "10", "--out", film.string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_NE(o.out.find("5 frames at 10 per second"), std::string::npos) << o.out;
    const std::vector<Chunk> c = chunks(readFile(film.string()));
    ASSERT_GE(c.size(), 4u);
    const std::vector<Chunk> first = chunks(readFile(frames[0].string()));
    EXPECT_EQ(c[0].type, "IHDR");
    EXPECT_EQ(c[0].data, first[0].data);
    ASSERT_EQ(c[1].type, "acTL");
    EXPECT_EQ(be32(c[1].data, 0), 5u);  // frames
    EXPECT_EQ(be32(c[1].data, 4), 0u);  // loop for ever
    EXPECT_EQ(c.back().type, "IEND");
    // Frame k: an fcTL, then frame k's own compressed image data (IDAT for
    // the first, fdAT after), with one sequence number running over both.
    std::uint32_t sequence = 0;
    int frame = -1;
    std::vector<std::string> data(5);
    for (const Chunk& k : c) {
        if (k.type == "fcTL") {
            ++frame;
            EXPECT_EQ(be32(k.data, 0), sequence++);
            EXPECT_EQ(k.data.substr(4, 8), first[0].data.substr(0, 8));  // whole image
            EXPECT_EQ(k.data[20] * 256 + k.data[21], 1);                  // delay 1 / 10 s
            EXPECT_EQ(k.data[22] * 256 + (unsigned char)k.data[23], 10);
        } else if (k.type == "IDAT") {
            EXPECT_EQ(frame, 0);
            data[0] += k.data;
        } else if (k.type == "fdAT") {
            EXPECT_EQ(be32(k.data, 0), sequence++);
            ASSERT_GE(frame, 1);
            data[std::size_t(frame)] += k.data.substr(4);
        }
    }
    EXPECT_EQ(frame, 4);
    for (std::size_t f = 0; f < frames.size(); ++f) {
        std::string idat;
        for (const Chunk& k : chunks(readFile(frames[f].string())))
            if (k.type == "IDAT") idat += k.data;
        EXPECT_EQ(data[f], idat) << frames[f];
    }
}

// What animatedPng refuses, checkPngFrames refuses too, naming the frame:
// the MP4 branch checks its frames with it before ffmpeg sees them.
TEST_F(Movie, FramesOfAnotherSizeOrDamagedAreRefused) {
    std::string a = readFile(frames[0].string()), b = readFile(frames[1].string());
    std::string wider = b;
    wider[16 + 3] = char(wider[16 + 3] + 2);  // IHDR width + 2, its CRC made right again
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(wider.data() + 12), 17);
    for (int i = 0; i < 4; ++i) wider[29 + i] = char((crc >> (24 - 8 * i)) & 0xff);
    auto messages = [](const std::string& x, const std::string& y) {
        std::string animated = "no error", checked = "no error";
        try {
            animatedPng({x, y}, {"a.png", "b.png"}, 25);
        } catch (const std::runtime_error& e) {
            animated = e.what();
        }
        try {
            checkPngFrames({x, y}, {"a.png", "b.png"});
        } catch (const std::runtime_error& e) {
            checked = e.what();
        }
        EXPECT_EQ(animated, checked);
        return checked;
    };
    EXPECT_EQ(messages(a, wider), "b.png: differs in size or pixel format from a.png");
    std::string damaged = b;
    damaged[40] = char(damaged[40] ^ 1);  // a bit flip inside the image data
    EXPECT_NE(messages(a, damaged).find("b.png: damaged PNG"), std::string::npos) << messages(a, damaged);
    EXPECT_EQ(messages(a, "not a png"), "b.png: not a PNG file");
    EXPECT_EQ(messages(a, b.substr(0, b.size() - 12)), "b.png: truncated PNG (no IEND)");
    EXPECT_EQ(messages(a, ""), "b.png: not a PNG file");
    EXPECT_EQ(messages(a, b), "no error");
}

// Snapshot names sort in time order only up to t = 9999.999 s (the tag is
// zero-padded to that width): t10000 sorts before t9999 by name, but a
// film shows them in time order.
TEST_F(Movie, FramesFollowTheSnapshotTimesNotTheirNames) {
    const fs::path series = dir / "long" / "snapshots";
    fs::create_directories(series);
    fs::copy_file(frames[0], series / "point000_sample000_t9999.000.png");
    fs::copy_file(frames[4], series / "point000_sample000_t10000.000.png");
    const fs::path film = dir / "long.png";
    const Outcome o = runHopperlab({"movie", (dir / "long").string(), "-o", film.string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    std::string first, own;
    for (const Chunk& k : chunks(readFile(film.string())))
        if (k.type == "IDAT") first += k.data;
    for (const Chunk& k : chunks(readFile(frames[0].string())))
        if (k.type == "IDAT") own += k.data;
    EXPECT_EQ(first, own) << "the film begins with t = 10000 s";
}

// Without --format, -o's name says what the film is; a name that says
// another format than --format, or none, is refused (tested without ffmpeg
// in tests/hardening/MovieOutputsTest.cpp as well).
TEST_F(Movie, TheFilmIsWhatItsNameSays) {
    const fs::path film = dir / "film.png";
    Outcome o = runHopperlab({"movie", (dir / "run").string(), "-o", film.string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(readFile(film.string()).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(chunks(readFile(film.string()))[1].type, "acTL");
    o = runHopperlab({"movie", (dir / "run").string(), "-o", (dir / "film.mp4").string(), "--format", "apng"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("-o names an MP4 but --format asks for an animated PNG"), std::string::npos) << o.err;
    o = runHopperlab({"movie", (dir / "run").string(), "-o", (dir / "film.gif").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("film.gif: -o names no film format"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "film.mp4"));
    EXPECT_FALSE(fs::exists(dir / "film.gif"));
}

TEST_F(Movie, TheFrameRateIsOneToAThousand) {
    for (const char* fps : {"0", "1001", "2.5"}) {
        const Outcome o = runHopperlab({"movie", (dir / "run").string(), "-o", (dir / "f.png").string(), "--fps", fps});
        EXPECT_EQ(o.exitCode, 2) << fps << ": " << o.err;
        EXPECT_NE(o.err.find("a whole number of frames per second in [1, 1000]"), std::string::npos) << o.err;
    }
    EXPECT_FALSE(fs::exists(dir / "f.png"));
}

TEST_F(Movie, WithoutSnapshotsOrFfmpegItSaysWhatIsMissing) {
    Outcome o = runHopperlab({"movie", (dir / "run").string(), "--point", "3"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("no snapshots of point 3, sample 0"), std::string::npos) << o.err;
    o = runHopperlab({"movie", (dir / "nowhere").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    // No ffmpeg on an empty PATH.
    fs::create_directories(dir / "empty");
    const Launch noFfmpeg{"", {{"PATH", (dir / "empty").string()}}};
    o = runHopperlab({"movie", (dir / "run").string(), "--out", (dir / "film.mp4").string()}, noFfmpeg);
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("an MP4 needs the ffmpeg program"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "film.mp4"));
    // By default, then, an animated PNG in the run folder.
    o = runHopperlab({"movie", (dir / "run").string()}, noFfmpeg);
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_NE(o.err.find("ffmpeg is not on PATH: writing an animated PNG"), std::string::npos) << o.err;
    EXPECT_EQ(chunks(readFile((dir / "run" / "movie_point000_sample000.png").string()))[1].type, "acTL");
}

bool onPath(const char* program) {
    return std::system(("command -v " + std::string(program) + " > /dev/null 2>&1").c_str()) == 0;
}

// What a command prints on its standard output ("" when it cannot run).
std::string outputOf(const std::string& command) {
    std::string out;
    if (FILE* p = popen(command.c_str(), "r")) {
        char buf[4096];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
        pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

// The types of an MP4's top-level boxes, in file order.
std::vector<std::string> topLevelBoxes(const std::string& mp4) {
    std::vector<std::string> types;
    for (std::size_t at = 0; at + 8 <= mp4.size();) {
        std::uint64_t size = be32(mp4, at);
        if (size == 1 && at + 16 <= mp4.size()) size = std::uint64_t(be32(mp4, at + 8)) << 32 | be32(mp4, at + 12);
        if (size == 0) size = mp4.size() - at;  // to the end
        types.push_back(mp4.substr(at + 4, 4));
        if (size < 8) break;
        at += size;
    }
    return types;
}

// Each snapshot is exactly one video frame at any rate the command takes,
// the index comes before the data (+faststart) and the metadata says what
// the film holds.
TEST_F(Movie, AnMp4HoldsEachSnapshotAsOneFrameAndSaysWhatItHolds) {
    if (!onPath("ffmpeg") || !onPath("ffprobe")) GTEST_SKIP() << "ffmpeg and ffprobe are not on PATH";
    for (const char* fps : {"1", "25", "1000"}) {
        const fs::path film = dir / (std::string("film") + fps + ".mp4");
        const Outcome o = runHopperlab({"movie", (dir / "run").string(), "--fps", fps, "-o", film.string()});
        ASSERT_EQ(o.exitCode, 0) << fps << ": " << o.err;
        const std::string probe = "ffprobe -v error -select_streams v:0 -of default=nw=1:nk=1 ";
        EXPECT_EQ(outputOf(probe + "-count_frames -show_entries stream=nb_read_frames " + film.string()), "5") << fps;
        EXPECT_EQ(outputOf(probe + "-show_entries stream=r_frame_rate " + film.string()), std::string(fps) + "/1");
        const std::string comment = outputOf(probe + "-show_entries format_tags=comment " + film.string());
        EXPECT_EQ(comment, "hopperlab movie of " + (dir / "run").string() +
                               ": point 0, sample 0, 5 snapshots from t = 0 s to t = 1.2 s");
        const std::vector<std::string> boxes = topLevelBoxes(readFile(film.string()));
        const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
        const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
        ASSERT_FALSE(boxes.empty());
        EXPECT_EQ(boxes[0], "ftyp");
        ASSERT_NE(moov, boxes.end());
        ASSERT_NE(mdat, boxes.end());
        EXPECT_LT(moov, mdat) << "the index (moov) comes first";
    }
    // No partial file is left beside the films.
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace hopperlab
