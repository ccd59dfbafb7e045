# The hopperlab-vs-LAMMPS benchmark's helpers (see README.md here):
#   lammps_scene   writes LAMMPS variables and hopperlab's initial positions
#   stages_bench   Google Benchmark of the stages of one step
#   scaling_probe  steady-flow cost per particle-step with the contact census
#
# Two ways in:
#  - as part of the main build: add `add_subdirectory(compare)` to
#    experiments/CMakeLists.txt;
#  - standalone (what run.sh does, so it works before that line exists):
#    cmake -S experiments/compare -B build/compare -DCMAKE_BUILD_TYPE=Release
#    which pulls in the repository root for hopperlab_sim/hopperlab_experiments.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(hopperlab_compare LANGUAGES C CXX)
  set(BUILD_TESTING OFF)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. hopperlab)
  if(TARGET lammps_scene)  # the main build already includes this folder
    return()
  endif()
endif()

add_executable(lammps_scene lammps_scene.cpp)
target_link_libraries(lammps_scene PRIVATE hopperlab_experiments)

add_executable(scaling_probe scaling_probe.cpp)
target_link_libraries(scaling_probe PRIVATE hopperlab_experiments)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(stages_bench stages_bench.cpp)
  target_link_libraries(stages_bench PRIVATE hopperlab_experiments benchmark::benchmark)
endif()
