# What a run measured: statistics, fits, local peaks, steadiness, the
# analysis, the factorial contrasts, the results file and trajectory
# files (the only HDF5 code), and the CSV export.
add_library(hopperlab_results STATIC
  Analysis.cpp
  AnalysisGroup.cpp
  AngleStudy.cpp
  BandWindows.cpp
  CsvFields.cpp
  Export.cpp
  ExtxyzTrajectory.cpp
  Factorial.cpp
  FactorialRecord.cpp
  Fits.cpp
  H5mdTrajectory.cpp
  LammpsDumpTrajectory.cpp
  LocalPeaks.cpp
  NumberText.cpp
  OptimizeFile.cpp
  OptimizeStudy.cpp
  PointsRecord.cpp
  ResultsFile.cpp
  ResultsReader.cpp
  RunIdentity.cpp
  Statistics.cpp
  Steadiness.cpp
  StoredResults.cpp
  Trajectory.cpp
  TrajectoryCapture.cpp
  TrajectoryCost.cpp
  VerdictFactorial.cpp)
target_include_directories(hopperlab_results PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(hopperlab_results PUBLIC hopperlab_execution
  PRIVATE ${HDF5_C_HL_LIBRARIES} ${HDF5_C_LIBRARIES} Eigen3::Eigen)

# GCC 12.1 and 12.2 (Debian bookworm's) warn inside their own AVX-512
# intrinsics when Eigen's matrix-vector product in Fits.cpp is inlined with
# -march=native: the self-initialised "undefined" operand (__m256d __Y =
# __Y) of _mm512_extractf64x4_pd reads as "may be used uninitialized". The
# warning is GCC's false positive (GCC bug 105593, fixed in 12.3), not one of
# ours, so it is silenced for that file and those compilers alone.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12.1
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
  set_source_files_properties(Fits.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
