#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/RenderApi.h"
#include "render/RenderModule.h"

namespace hopperlab::render::testing {

// The real module, through the same loader the program uses.
inline const Api& renderApi() {
    std::string error;
    const Api* api = loadRenderModule(&error);
    if (api == nullptr) {
        // Nothing in these tests can run without it; say why and stop.
        std::fprintf(stderr, "%s\n", error.c_str());
        std::abort();
    }
    return *api;
}

// A plot drawn by the module; a failure fails the test and leaves an empty image.
inline Image drawPlot(const PlotSpec& spec) {
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().plot(spec, &image, &error)) << error;
    return image;
}

// The RGB of pixel (column, row); row 0 is the top.
inline std::array<int, 3> pixelAt(const Image& image, int column, int row) {
    const size_t i = 4 * (static_cast<size_t>(row) * image.width + column);
    return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

}  // namespace hopperlab::render::testing
