// Its own executable: it must start in a process that has not yet loaded
// the renderer, which the other tests do freely.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "render/RenderModule.h"

namespace hopperlab::render {
namespace {

std::string mappedLibraries() {
    std::ifstream maps("/proc/self/maps");
    std::stringstream text;
    text << maps.rdbuf();
    return text.str();
}

TEST(RenderModuleLoader, NoGLIsMappedUntilAFigureIsAskedFor) {
    ASSERT_EQ(mappedLibraries().find("libOSMesa"), std::string::npos) << "GL mapped before loading";
    ASSERT_EQ(mappedLibraries().find("libhopperlab_render"), std::string::npos);

    std::string error;
    const Api* api = loadRenderModule(&error);
    ASSERT_NE(api, nullptr) << error;
    EXPECT_EQ(api->version, kRenderApiVersion);
    const std::string maps = mappedLibraries();
    EXPECT_NE(maps.find("libhopperlab_render"), std::string::npos);
    EXPECT_NE(maps.find("libOSMesa"), std::string::npos);

    EXPECT_EQ(loadRenderModule(&error), api) << "a second call must return the same table";

    std::string info;
    ASSERT_TRUE(api->rendererInfo(&info, &error)) << error;
    EXPECT_NE(info.find("pipe"), std::string::npos) << info;  // llvmpipe or softpipe
}

}  // namespace
}  // namespace hopperlab::render
