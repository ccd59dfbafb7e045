#include "GoldenImage.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace hopperlab::render::testing {

namespace {

std::string outputFolder() {
    std::filesystem::create_directories(HOPPERLAB_TEST_OUTPUT_DIR);
    return HOPPERLAB_TEST_OUTPUT_DIR;
}

bool updateRequested() {
    const char* value = std::getenv("HOPPERLAB_UPDATE_GOLDEN");
    return value != nullptr && std::string(value) == "1";
}

// Differing pixels in red (brighter = larger difference) over the golden
// faded to a quarter, so one sees where the failure is.
Image diffImage(const Image& golden, const Image& actual) {
    Image diff{golden.width, golden.height, std::vector<std::uint8_t>(golden.rgba.size(), 255)};
    for (size_t i = 0; i < golden.rgba.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(golden.rgba[i + c] - actual.rgba[i + c]));
        if (worst > kChannelTolerance) {
            diff.rgba[i] = static_cast<std::uint8_t>(std::min(255, 128 + worst / 2));
            diff.rgba[i + 1] = diff.rgba[i + 2] = 0;
        } else {
            const int grey = (golden.rgba[i] + golden.rgba[i + 1] + golden.rgba[i + 2]) / 3;
            diff.rgba[i] = diff.rgba[i + 1] = diff.rgba[i + 2] = static_cast<std::uint8_t>(191 + grey / 4);
        }
    }
    return diff;
}

struct Difference {
    size_t differing = 0;  // pixels with a channel off by more than kChannelTolerance
    int worst = 0;         // largest channel difference
    double fraction = 0.0;
};

Difference compare(const Image& golden, const Image& actual) {
    Difference d;
    for (size_t i = 0; i < golden.rgba.size(); i += 4) {
        int pixelWorst = 0;
        for (int c = 0; c < 3; ++c) pixelWorst = std::max(pixelWorst, std::abs(golden.rgba[i + c] - actual.rgba[i + c]));
        d.worst = std::max(d.worst, pixelWorst);
        if (pixelWorst > kChannelTolerance) ++d.differing;
    }
    d.fraction = static_cast<double>(d.differing) / (static_cast<double>(golden.width) * golden.height);
    return d;
}

bool matchesWithinTolerance(const Image& golden, const Image& actual) {
    return compare(golden, actual).fraction <= kMaxDifferingFraction;
}

}  // namespace

::testing::AssertionResult matchesGolden(const Api& api, const std::string& name, const Image& actual) {
    const std::string goldenPath = std::string(HOPPERLAB_GOLDEN_DIR) + "/" + name + ".png";
    const std::string actualPath = outputFolder() + "/" + name + ".actual.png";
    const std::string diffPath = outputFolder() + "/" + name + ".diff.png";
    std::string error;
    Image golden;
    const bool haveGolden = api.readPng(goldenPath, &golden, &error);
    // Rewrites only a golden that is missing or no longer matches, so an
    // update run leaves the files of passing images byte for byte alone.
    if (updateRequested() && (!haveGolden || golden.width != actual.width || golden.height != actual.height ||
                              !matchesWithinTolerance(golden, actual))) {
        if (!api.writePng(goldenPath, actual, &error)) return ::testing::AssertionFailure() << error;
        std::cout << "[golden] rewrote " << goldenPath << "\n";
        return ::testing::AssertionSuccess();
    }
    if (!haveGolden) {
        api.writePng(actualPath, actual, nullptr);
        return ::testing::AssertionFailure() << "no usable golden image (" << error << "); candidate written to "
                                             << actualPath << "; if it looks right, copy it to " << goldenPath
                                             << " or run with HOPPERLAB_UPDATE_GOLDEN=1";
    }
    if (golden.width != actual.width || golden.height != actual.height) {
        api.writePng(actualPath, actual, nullptr);
        return ::testing::AssertionFailure() << name << ": image is " << actual.width << "x" << actual.height
                                             << ", golden " << golden.width << "x" << golden.height
                                             << "; actual written to " << actualPath;
    }
    const auto [differing, worst, fraction] = compare(golden, actual);
    if (fraction <= kMaxDifferingFraction) return ::testing::AssertionSuccess();
    api.writePng(actualPath, actual, nullptr);
    api.writePng(diffPath, diffImage(golden, actual), nullptr);
    std::ostringstream message;
    message << name << ": " << differing << " pixels (" << 100.0 * fraction << "%) differ by more than "
            << kChannelTolerance << "/255 (largest difference " << worst << "), allowed "
            << 100.0 * kMaxDifferingFraction << "%\n  golden: " << goldenPath << "\n  actual: " << actualPath
            << "\n  diff:   " << diffPath;
    return ::testing::AssertionFailure() << message.str();
}

}  // namespace hopperlab::render::testing
