#pragma once
// Golden-image comparison: anti-aliasing differences pass, a lost or moved
// mark fails (the test and its thresholds are in ImageCompare.h).
//
// On failure <name>.actual.png and <name>.diff.png (changed pixels red on a
// faded copy of the golden, regions that fail framed in magenta) are written
// to the test output folder, and the message names both paths and the
// largest changed region (pixel count and bounding box). A missing golden
// fails and writes <name>.actual.png as a candidate. HOPPERLAB_UPDATE_GOLDEN=1
// writes the golden of every image that is missing one or fails to match it,
// and leaves matching goldens untouched:
//     HOPPERLAB_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden

#include <gtest/gtest.h>

#include <string>

#include "ImageCompare.h"
#include "render/RenderApi.h"

namespace hopperlab::render::testing {

::testing::AssertionResult matchesGolden(const Api& api, const std::string& name, const Image& actual);

}  // namespace hopperlab::render::testing
