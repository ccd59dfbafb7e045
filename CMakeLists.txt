cmake_minimum_required(VERSION 3.20)
project(hopperlab LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The engine is built and run on the same machine (laptop, cluster node, CI),
# so tuning for the host CPU is safe and worth ~20% in the contact loop.
option(HOPPERLAB_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
add_compile_options(-Wall -Wextra)
if(HOPPERLAB_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()

set(HOPPERLAB_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(experiments)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
