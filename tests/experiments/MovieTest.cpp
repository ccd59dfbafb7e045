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
// not by the code under test), and its errors.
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

TEST_F(Movie, FramesOfAnotherSizeOrDamagedAreRefused) {
    std::string a = readFile(frames[0].string()), b = readFile(frames[1].string());
    std::string wider = b;
    wider[16 + 3] = char(wider[16 + 3] + 2);  // IHDR width + 2, its CRC made right again
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(wider.data() + 12), 17);
    for (int i = 0; i < 4; ++i) wider[29 + i] = char((crc >> (24 - 8 * i)) & 0xff);
    auto message = [](const std::string& x, const std::string& y) {
        try {
            animatedPng({x, y}, {"a.png", "b.png"}, 25);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(a, wider), "b.png: differs in size or pixel format from a.png");
    std::string damaged = b;
    damaged[40] = char(damaged[40] ^ 1);  // a bit flip inside the image data
    EXPECT_NE(message(a, damaged).find("b.png: damaged PNG"), std::string::npos) << message(a, damaged);
    EXPECT_THROW(animatedPng({a, "not a png"}, {"a.png", "c.png"}, 25), std::runtime_error);
    EXPECT_NO_THROW(animatedPng({a, b}, {"a.png", "b.png"}, 25));
}

TEST_F(Movie, WithoutSnapshotsOrFfmpegItSaysWhatIsMissing) {
    Outcome o = runHopperlab({"movie", (dir / "run").string(), "--point", "3"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("no snapshots of point 3, sample 0"), std::string::npos) << o.err;
    o = runHopperlab({"movie", (dir / "nowhere").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    const bool ffmpeg = std::system("command -v ffmpeg > /dev/null 2>&1") == 0;
    o = runHopperlab({"movie", (dir / "run").string(), "--format", "mp4", "--out", (dir / "film.mp4").string()});
    if (!ffmpeg) {
        EXPECT_EQ(o.exitCode, 2) << o.err;
        EXPECT_NE(o.err.find("needs the ffmpeg program"), std::string::npos) << o.err;
        EXPECT_FALSE(fs::exists(dir / "film.mp4"));
    } else {
        ASSERT_EQ(o.exitCode, 0) << o.err;
        EXPECT_EQ(readFile((dir / "film.mp4").string()).substr(4, 4), "ftyp");  // an ISO media file
    }
}

}  // namespace
}  // namespace hopperlab
