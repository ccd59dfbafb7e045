# The loader under libFuzzer (HOPPERLAB_FUZZ=ON, clang). Built from the
# loader's own sources so it needs neither HDF5 nor the renderer.
find_package(yaml-cpp REQUIRED)
set(experiment_dir ${CMAKE_SOURCE_DIR}/experiments/experiment)
add_executable(loader_fuzzer LoaderFuzzer.cpp
  ${experiment_dir}/EnumNames.cpp
  ${experiment_dir}/Experiment.cpp
  ${experiment_dir}/ExperimentLoader.cpp
  ${experiment_dir}/ExperimentReader.cpp
  ${experiment_dir}/FieldReader.cpp
  ${experiment_dir}/FigureSizes.cpp
  ${experiment_dir}/OutputsReader.cpp
  ${experiment_dir}/ResolvedYaml.cpp
  ${experiment_dir}/SceneParameters.cpp
  ${experiment_dir}/TextCheck.cpp
  ${experiment_dir}/Validation.cpp)
target_include_directories(loader_fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/experiments)
target_link_libraries(loader_fuzzer PRIVATE hopperlab_sim yaml-cpp)
target_link_options(loader_fuzzer PRIVATE -fsanitize=fuzzer)
# libFuzzer's convention: the loader caps its validation work lower (see
# kMaxLatticeSitesPerExperiment) so that no single input costs seconds.
target_compile_definitions(loader_fuzzer PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
