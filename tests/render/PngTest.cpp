#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "RenderTestApi.h"

namespace hopperlab::render::testing {
namespace {

namespace fs = std::filesystem;

Image checkerboard() {
    Image image{7, 5, {}};
    for (int row = 0; row < image.height; ++row) {
        for (int column = 0; column < image.width; ++column) {
            const std::uint8_t v = (row + column) % 2 ? 255 : static_cast<std::uint8_t>(10 * column);
            image.rgba.insert(image.rgba.end(), {v, static_cast<std::uint8_t>(20 * row), 77, 255});
        }
    }
    return image;
}

fs::path freshFolder(const std::string& name) {
    const fs::path folder = fs::path(HOPPERLAB_TEST_OUTPUT_DIR) / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

// Written, read back: the same size and every pixel the same.
void expectRoundTrip(const Image& written, const fs::path& path) {
    std::string error;
    ASSERT_TRUE(renderApi().writePng(path.string(), written, &error)) << error;
    Image read;
    ASSERT_TRUE(renderApi().readPng(path.string(), &read, &error)) << error;
    EXPECT_EQ(read.width, written.width);
    EXPECT_EQ(read.height, written.height);
    EXPECT_TRUE(read.rgba == written.rgba) << path;
}

TEST(Png, RoundTripKeepsEveryPixel) {
    expectRoundTrip(checkerboard(), freshFolder("png_round_trip") / "board.png");
}

// A drawing-like image: flat background, flat-coloured discs with soft
// edges, a band of noise (no copy to find) and, if `translucent`, varied alpha.
Image madeUp(int width, int height, bool translucent, unsigned seed) {
    std::mt19937 random(seed);
    Image image{width, height, {}};
    image.rgba.reserve(4 * static_cast<size_t>(width) * height);
    for (int row = 0; row < height; ++row) {
        for (int column = 0; column < width; ++column) {
            std::uint8_t c[4] = {255, 255, 255, 255};
            const int dx = column % 23 - 11, dy = row % 19 - 9;
            if (dx * dx + dy * dy < 49) c[0] = 68, c[1] = std::uint8_t(1 + column / 23 % 200), c[2] = 84;
            if (dx * dx + dy * dy == 49) c[0] = c[1] = c[2] = std::uint8_t(random());
            if (row % 50 == 7)
                for (int k = 0; k < 3; ++k) c[k] = std::uint8_t(random());
            if (translucent) c[3] = std::uint8_t(row * 7 + column);
            image.rgba.insert(image.rgba.end(), c, c + 4);
        }
    }
    return image;
}

// The writer's own compression (render/ScanlineDeflate.h): copies from the
// left and from above, blocks of several scanlines, stored blocks for noise,
// and scanlines too long (over 32 KiB) for a copy from above.
TEST(Png, RoundTripKeepsEveryPixelOfDrawingsNoiseAndWideImages) {
    const fs::path folder = freshFolder("png_round_trip_sizes");
    expectRoundTrip(madeUp(700, 1400, false, 1), folder / "film_frame.png");
    expectRoundTrip(madeUp(301, 977, true, 2), folder / "translucent.png");
    expectRoundTrip(madeUp(11000, 3, false, 3), folder / "wide.png");
    expectRoundTrip(madeUp(1, 1, false, 4), folder / "one_pixel.png");
    Image noise = madeUp(640, 480, false, 5);
    std::mt19937 random(6);
    for (size_t i = 0; i < noise.rgba.size(); ++i)
        if (i % 4 != 3) noise.rgba[i] = static_cast<std::uint8_t>(random());
    expectRoundTrip(noise, folder / "noise.png");
    // Noise is stored, not inflated: the file is the raw scanlines and a little more.
    EXPECT_LT(fs::file_size(folder / "noise.png"), 480u * (1 + 3 * 640) * 1.01);
}

// Every chunk's CRC, read apart from libpng (which does not check them all),
// as the animated-PNG writer checks them.
TEST(Png, EveryChunkCarriesItsCrcAndTheImageDataIsOneZlibStream) {
    const fs::path path = freshFolder("png_chunks") / "frame.png";
    std::string error;
    ASSERT_TRUE(renderApi().writePng(path.string(), madeUp(700, 1400, false, 7), &error)) << error;
    std::ifstream in(path, std::ios::binary);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_EQ(file.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
    const auto bigEndian = [&](size_t at) {
        const auto* b = reinterpret_cast<const unsigned char*>(file.data() + at);
        return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3];
    };
    std::vector<std::string> types;
    std::string imageData;
    for (size_t at = 8; at + 12 <= file.size();) {
        const std::uint32_t length = bigEndian(at);
        ASSERT_LE(at + 12 + length, file.size());
        const auto* typeAndData = reinterpret_cast<const Bytef*>(file.data() + at + 4);
        EXPECT_EQ(crc32(0, typeAndData, 4 + length), bigEndian(at + 8 + length)) << file.substr(at + 4, 4);
        types.push_back(file.substr(at + 4, 4));
        if (types.back() == "IDAT") imageData += file.substr(at + 8, length);
        at += 12 + length;
    }
    ASSERT_GE(types.size(), 3u);
    EXPECT_EQ(types.front(), "IHDR");
    EXPECT_EQ(types.back(), "IEND");
    std::vector<Bytef> scanlines(1400 * (1 + 3 * 700) + 1);
    uLongf size = scanlines.size();
    ASSERT_EQ(uncompress(scanlines.data(), &size, reinterpret_cast<const Bytef*>(imageData.data()), imageData.size()),
              Z_OK);
    EXPECT_EQ(size, 1400u * (1 + 3 * 700));  // RGB: the image is opaque
}

TEST(Png, WriteLeavesOnlyTheFinishedFile) {
    const fs::path folder = freshFolder("png_atomic");
    std::string error;
    ASSERT_TRUE(renderApi().writePng((folder / "a.png").string(), checkerboard(), &error)) << error;
    ASSERT_TRUE(renderApi().writePng((folder / "a.png").string(), checkerboard(), &error)) << error;  // replace
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"a.png"});
}

TEST(Png, WriteIntoMissingFolderFailsWithTheReason) {
    const fs::path path = freshFolder("png_missing") / "no" / "such" / "folder.png";
    std::string error;
    EXPECT_FALSE(renderApi().writePng(path.string(), checkerboard(), &error));
    EXPECT_NE(error.find(path.string()), std::string::npos) << error;
    EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
}

TEST(Png, WriteRejectsAnImageWhoseBufferDoesNotMatchItsSize) {
    Image broken = checkerboard();
    broken.rgba.pop_back();
    const fs::path folder = freshFolder("png_broken");
    std::string error;
    EXPECT_FALSE(renderApi().writePng((folder / "b.png").string(), broken, &error));
    EXPECT_FALSE(fs::exists(folder / "b.png"));
    EXPECT_NE(error.find("7x5"), std::string::npos) << error;
}

TEST(Png, ReadOfAMissingFileNamesIt) {
    Image image;
    std::string error;
    EXPECT_FALSE(renderApi().readPng("/nonexistent/figure.png", &image, &error));
    EXPECT_NE(error.find("/nonexistent/figure.png"), std::string::npos) << error;
}

}  // namespace
}  // namespace hopperlab::render::testing
