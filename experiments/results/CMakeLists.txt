# What a run measured: statistics, fits, local peaks, steadiness, the
# analysis, the factorial contrasts, the results file and trajectory
# files (the only HDF5 code), and the CSV export.
add_library(hopperlab_results STATIC
  Analysis.cpp
  AnalysisGroup.cpp
  AngleStudy.cpp
  CsvFields.cpp
  Export.cpp
  ExtxyzTrajectory.cpp
  Factorial.cpp
  FactorialRecord.cpp
  Fits.cpp
  H5mdTrajectory.cpp
  LocalPeaks.cpp
  NumberText.cpp
  OptimizeFile.cpp
  OptimizeStudy.cpp
  PointsRecord.cpp
  ResultsFile.cpp
  ResultsReader.cpp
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
