find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)
include(GoogleTest)

if(NOT DEFINED HOPPERLAB_ASSETS_DIR)
  set(HOPPERLAB_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")
endif()

# Scenes and plot data shared by the tests and the benchmark.
add_library(hopperlab_render_testdata STATIC SyntheticHopper.cpp)
target_link_libraries(hopperlab_render_testdata PUBLIC hopperlab_render_loader)
target_include_directories(hopperlab_render_testdata PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(render_tests
  AxisTickTest.cpp
  ErrorBarTest.cpp
  GoldenImage.cpp
  GoldenSensitivityTest.cpp
  ImageCompare.cpp
  GoldenTest.cpp
  InputValidationTest.cpp
  LegendLayoutTest.cpp
  PngTest.cpp
  ReferenceBandTest.cpp
  ReferenceLineTest.cpp
  SnapshotPixelTest.cpp
  SubscriptTest.cpp
  TicksTest.cpp
)
target_link_libraries(render_tests PRIVATE hopperlab_render_testdata hopperlab_render_ticks ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  HOPPERLAB_GOLDEN_DIR="${HOPPERLAB_ASSETS_DIR}/golden"
  HOPPERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS render)

add_executable(render_loader_tests LoaderTest.cpp)
target_link_libraries(render_loader_tests PRIVATE hopperlab_render_loader GTest::gtest_main)
gtest_discover_tests(render_loader_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS render)

# A timing tool, not a test: see render/README.md.
add_executable(render_bench RenderBench.cpp)
target_link_libraries(render_bench PRIVATE hopperlab_render_testdata)
