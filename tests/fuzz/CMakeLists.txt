# The loader under libFuzzer (HOPPERLAB_FUZZ=ON, clang). Built from the
# loader's own sources so it needs neither HDF5 nor the renderer.
find_package(yaml-cpp REQUIRED)
# The experiment layer's sources (experiments/experiment/, the model and the
# loader: nothing above it), compiled here with the fuzzing define below.
file(GLOB experiment_layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/experiments/experiment/*.cpp)
add_executable(loader_fuzzer LoaderFuzzer.cpp ${experiment_layer_sources})
target_include_directories(loader_fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/experiments)
target_link_libraries(loader_fuzzer PRIVATE hopperlab_sim yaml-cpp)
target_link_options(loader_fuzzer PRIVATE -fsanitize=fuzzer)
# libFuzzer's convention: the loader caps its validation work lower (see
# kMaxLatticeSitesPerExperiment) so that no single input costs seconds.
target_compile_definitions(loader_fuzzer PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
