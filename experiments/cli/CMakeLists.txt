# The hopperlab executable: main and one file per command.
add_executable(hopperlab main.cpp CommandLineChecks.cpp CommandSkeleton.cpp RunCommand.cpp RunOutputs.cpp CheckCommand.cpp BenchCommand.cpp PlotCommand.cpp
  AccuracyCommand.cpp OptimizeCommand.cpp FactorialCommand.cpp AnglesCommand.cpp ExportCommand.cpp MovieCommand.cpp
  ExperimentInput.cpp FigureLines.cpp ManPage.cpp QuietOutput.cpp)
set_target_properties(hopperlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/..)
target_link_libraries(hopperlab PRIVATE hopperlab_studies)
if(TARGET CLI11::CLI11)
  target_link_libraries(hopperlab PRIVATE CLI11::CLI11)
endif()
if(TARGET hopperlab_execution_mpi)
  target_link_libraries(hopperlab PRIVATE hopperlab_execution_mpi)
endif()
