# The DEM engine: no YAML, HDF5 or GL in here.
add_library(hopperlab_sim STATIC
  BinaryCollision.cpp
  Boundary.cpp
  ContactForces.cpp
  GearIntegrator.cpp
  Guards.cpp
  Hopper.cpp
  NeighborList.cpp
  Placement.cpp
  Probes.cpp
  Sample.cpp
  TimeStep.cpp
  World.cpp)
target_include_directories(hopperlab_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
