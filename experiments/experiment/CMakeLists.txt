# The experiment model: scenes, sweeps, outputs and their names, and the
# YAML loader (the only yaml-cpp code): the raw-text check, the readers,
# the checks across fields and the resolved-YAML writer.
add_library(hopperlab_experiment STATIC
  EnumNames.cpp
  Experiment.cpp
  ExperimentLoader.cpp
  ExperimentReader.cpp
  FieldReader.cpp
  FigureSizes.cpp
  ObstacleFit.cpp
  OutputNames.cpp
  OutputsReader.cpp
  ResolvedYaml.cpp
  SceneParameters.cpp
  TextCheck.cpp
  Validation.cpp)
target_include_directories(hopperlab_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hopperlab_experiment PUBLIC hopperlab_sim PRIVATE yaml-cpp)
