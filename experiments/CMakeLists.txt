find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)

# Experiment files in, results out: the YAML loader, the runner and the HDF5
# writer, as a library the tests link too.
add_library(hopperlab_experiments STATIC
  Accuracy.cpp
  Analysis.cpp
  AnimatedPng.cpp
  CostEstimate.cpp
  DrawCost.cpp
  Experiment.cpp
  Export.cpp
  ExperimentLoader.cpp
  Fits.cpp
  LocalPeaks.cpp
  Factorial.cpp
  FigureSizes.cpp
  VerdictFactorial.cpp
  FrameCapture.cpp
  Optimize.cpp
  OutputFiles.cpp
  OutputLock.cpp
  Provenance.cpp
  PlotFigures.cpp
  SnapshotFigures.cpp
  Report.cpp
  ResultsFile.cpp
  RunReport.cpp
  SampleJournal.cpp
  Runner.cpp
  SceneParameters.cpp
  Statistics.cpp
  StoredResults.cpp
  Steadiness.cpp
  Trajectory.cpp
  TrajectoryCost.cpp
  TrajectoryCapture.cpp
  ExtxyzTrajectory.cpp
  H5mdTrajectory.cpp)
target_include_directories(hopperlab_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hopperlab_experiments PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(hopperlab_experiments PUBLIC hopperlab_sim hopperlab_render_loader Threads::Threads
  PRIVATE yaml-cpp ${HDF5_C_HL_LIBRARIES} ${HDF5_C_LIBRARIES} Eigen3::Eigen)

add_executable(hopperlab main.cpp RunCommand.cpp CheckCommand.cpp BenchCommand.cpp PlotCommand.cpp AccuracyCommand.cpp
  OptimizeCommand.cpp FactorialCommand.cpp ExportCommand.cpp MovieCommand.cpp)
target_link_libraries(hopperlab PRIVATE hopperlab_experiments)

# `hopperlab --version`: BuildInfo.h is rewritten at every build (the git
# commit and whether the tree is dirty), and only when it changed.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(directory_options COMPILE_OPTIONS)
list(JOIN directory_options " " directory_options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${directory_options}" hopperlab_flags)
set(build_info_header ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.h)
add_custom_target(hopperlab_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${build_info_header}
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${hopperlab_flags}"
          -P ${CMAKE_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info_header}
  COMMENT "" VERBATIM)
# Provenance.cpp, the one reader of BuildInfo.h, stamps every results file too.
add_dependencies(hopperlab_experiments hopperlab_build_info)
target_include_directories(hopperlab_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# optimize.h5 (OptimizeCommand.cpp) has its own layout.
target_include_directories(hopperlab PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(hopperlab PRIVATE ${HDF5_C_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
if(TARGET CLI11::CLI11)
  target_link_libraries(hopperlab PRIVATE CLI11::CLI11)
endif()

# With MPI (OpenMPI from Debian), `mpirun -np K hopperlab run FILE.yaml`
# shares the tasks among ranks (MpiRunner.h); without it, one process.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_sources(hopperlab PRIVATE MpiRunner.cpp)
  target_link_libraries(hopperlab PRIVATE MPI::MPI_CXX)
  target_compile_definitions(hopperlab PRIVATE HOPPERLAB_WITH_MPI)
endif()
