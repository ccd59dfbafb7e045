#include <gtest/gtest.h>

#include <filesystem>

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

TEST(Png, RoundTripKeepsEveryPixel) {
    const fs::path path = freshFolder("png_round_trip") / "board.png";
    const Image written = checkerboard();
    std::string error;
    ASSERT_TRUE(renderApi().writePng(path.string(), written, &error)) << error;
    Image read;
    ASSERT_TRUE(renderApi().readPng(path.string(), &read, &error)) << error;
    EXPECT_EQ(read.width, written.width);
    EXPECT_EQ(read.height, written.height);
    EXPECT_EQ(read.rgba, written.rgba);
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
