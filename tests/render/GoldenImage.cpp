#include "GoldenImage.h"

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

}  // namespace

::testing::AssertionResult matchesGolden(const Api& api, const std::string& name, const Image& actual) {
    const std::string goldenPath = std::string(HOPPERLAB_GOLDEN_DIR) + "/" + name + ".png";
    const std::string actualPath = outputFolder() + "/" + name + ".actual.png";
    const std::string diffPath = outputFolder() + "/" + name + ".diff.png";
    std::string error;
    Image golden;
    const bool haveGolden = api.readPng(goldenPath, &golden, &error);
    const bool sameSize = haveGolden && golden.width == actual.width && golden.height == actual.height;
    // Rewrites only a golden that is missing or no longer matches, so an
    // update run leaves the files of passing images byte for byte alone.
    if (updateRequested() && (!sameSize || !compareImages(golden, actual).matches())) {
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
    if (!sameSize) {
        api.writePng(actualPath, actual, nullptr);
        return ::testing::AssertionFailure() << name << ": image is " << actual.width << "x" << actual.height
                                             << ", golden " << golden.width << "x" << golden.height
                                             << "; actual written to " << actualPath;
    }
    const ImageDifference difference = compareImages(golden, actual);
    if (difference.matches()) return ::testing::AssertionSuccess();
    api.writePng(actualPath, actual, nullptr);
    api.writePng(diffPath, differenceImage(golden, difference), nullptr);
    std::size_t failing = 0;
    for (const ChangedRegion& r : difference.regions) failing += r.pixels > kMaxRegionPixels;
    std::ostringstream message;
    message << name << ": " << failing << " region(s) of more than " << kMaxRegionPixels
            << " connected changed pixels (" << difference.changedPixels << " changed in all, beyond "
            << kChannelTolerance << "/255 of every colour within 1 px)\n  largest: " << difference.describeLargest()
            << "\n  golden: " << goldenPath << "\n  actual: " << actualPath << "\n  diff:   " << diffPath;
    return ::testing::AssertionFailure() << message.str();
}

}  // namespace hopperlab::render::testing
