find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)

# The application in layers, one library per folder, each linking only the
# ones below it (experiments/README.md, "Code layout"):
#
#   cli/         main and the commands (the hopperlab executable)
#   studies/     optimize and the accuracy study, built on the layers below
#   figures/     the only user of the render module: plots, snapshots, report.md
#   results/     the only HDF5 code: statistics, fits, analysis, results files
#   execution/   runner, journal, MPI, cost estimate, durable writes
#   experiment/  the experiment model and the only yaml-cpp code
#
# Includes name their layer ("results/ResultsFile.h"); tests/layering checks
# that no file includes a header of a layer above its own.
add_subdirectory(experiment)
add_subdirectory(execution)
add_subdirectory(results)
add_subdirectory(figures)
add_subdirectory(studies)
add_subdirectory(cli)

# Every layer, for the tests and the comparison tools.
add_library(hopperlab_experiments INTERFACE)
target_link_libraries(hopperlab_experiments INTERFACE hopperlab_studies hopperlab_figures hopperlab_results
  hopperlab_execution hopperlab_experiment)
