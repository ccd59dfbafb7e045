# The loader under libFuzzer (HOPPERLAB_FUZZ=ON, clang). Built from the
# loader's own sources so it needs neither HDF5 nor the renderer.
find_package(yaml-cpp REQUIRED)
set(experiments_dir ${CMAKE_SOURCE_DIR}/experiments)
add_executable(loader_fuzzer LoaderFuzzer.cpp
  ${experiments_dir}/Experiment.cpp
  ${experiments_dir}/ExperimentLoader.cpp
  ${experiments_dir}/FigureSizes.cpp
  ${experiments_dir}/SceneParameters.cpp)
target_include_directories(loader_fuzzer PRIVATE ${experiments_dir})
target_link_libraries(loader_fuzzer PRIVATE hopperlab_sim yaml-cpp)
target_link_options(loader_fuzzer PRIVATE -fsanitize=fuzzer)
# libFuzzer's convention: the loader caps its validation work lower (see
# kMaxLatticeSitesPerExperiment) so that no single input costs seconds.
target_compile_definitions(loader_fuzzer PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
