# The experiment model: scenes, sweeps, outputs and their names, and the
# YAML loader (the only yaml-cpp code).
add_library(hopperlab_experiment STATIC
  Experiment.cpp
  ExperimentLoader.cpp
  FigureSizes.cpp
  OutputNames.cpp
  SceneParameters.cpp)
target_include_directories(hopperlab_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hopperlab_experiment PUBLIC hopperlab_sim PRIVATE yaml-cpp)
