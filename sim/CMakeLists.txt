# The DEM engine: no YAML, HDF5 or GL in here.
add_library(hopperlab_sim STATIC
  BinaryCollision.cpp
  Boundary.cpp
  CellBins.cpp
  ContactForces.cpp
  GearIntegrator.cpp
  Guards.cpp
  Hopper.cpp
  NeighborList.cpp
  Placement.cpp
  Probes.cpp
  Sample.cpp
  SpatialOrder.cpp
  TimeStep.cpp
  World.cpp)
# "sim/World.h" from outside the engine, bare names inside it.
target_include_directories(hopperlab_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
# `#pragma omp simd` on the integration loops (their max/min reductions do
# not vectorize otherwise); no OpenMP runtime, no threads.
target_compile_options(hopperlab_sim PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fopenmp-simd>)
