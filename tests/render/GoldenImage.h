#pragma once
// Golden-image comparison in the manner of VTK's image regression tests.
//
// Tolerance: a pixel differs when any of its R, G, B channels differs from
// the golden by more than kChannelTolerance (16 of 255); an image matches
// when at most kMaxDifferingFraction (0.5%) of its pixels differ. That
// absorbs rasteriser differences between Mesa versions and SIMD widths
// (llvmpipe 128 vs 256 bit, softpipe) at anti-aliased edges, while a moved
// label, a lost tick or a changed colour still fails.
//
// On failure <name>.actual.png and <name>.diff.png (differing pixels red on
// a faded copy of the golden) are written to the test output folder and
// both paths are named in the message. A missing golden fails and writes
// <name>.actual.png as a candidate. HOPPERLAB_UPDATE_GOLDEN=1 writes the
// golden of every image that is missing one or fails to match it, and leaves
// matching goldens untouched:
//     HOPPERLAB_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden

#include <gtest/gtest.h>

#include <string>

#include "RenderApi.h"

namespace hopperlab::render::testing {

inline constexpr int kChannelTolerance = 16;
inline constexpr double kMaxDifferingFraction = 0.005;

::testing::AssertionResult matchesGolden(const Api& api, const std::string& name, const Image& actual);

}  // namespace hopperlab::render::testing
