cmake_minimum_required(VERSION 3.20)
project(hopperlab VERSION 0.16.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The engine is built and run on the same machine (laptop, cluster node, CI),
# so tuning for the host CPU is safe and worth ~20% in the contact loop.
option(HOPPERLAB_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
add_compile_options(-Wall -Wextra)
if(HOPPERLAB_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()

# Hardening builds (.ci/sanitizers, .ci/fuzz). Undefined behaviour is made
# fatal so that a report fails the test that caused it, not just its log.
option(HOPPERLAB_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOPPERLAB_FUZZ "Build the libFuzzer target loader_fuzzer (clang only)" OFF)
set(HOPPERLAB_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
    -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer)
if(HOPPERLAB_SANITIZE)
  add_compile_options(${HOPPERLAB_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(HOPPERLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HOPPERLAB_FUZZ needs clang's libFuzzer: configure with CC=clang CXX=clang++")
  endif()
  # clang, which builds only the fuzzer, warns that it cannot vectorize the
  # engine's "omp simd" loops: the drift's min/max reduction at any
  # optimisation, the half kick too under UndefinedBehaviorSanitizer. GCC,
  # which builds the product, vectorizes both (-fopt-info-vec-optimized on
  # sim/World.cpp); the fuzzer needs the loader, not the loops' speed.
  add_compile_options(-fsanitize=fuzzer-no-link ${HOPPERLAB_SANITIZER_FLAGS} -Wno-pass-failed)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

set(HOPPERLAB_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(experiments)

# `cmake --install build --prefix P`: P/bin/hopperlab, the renderer module
# and its assets (render/CMakeLists.txt), and the man page and bash
# completion, which the installed program prints from its own command
# definitions (so neither can fall behind a flag). The program finds the
# rest relative to itself: P can be anywhere, and the source tree gone.
include(GNUInstallDirs)
install(TARGETS hopperlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(generated IN ITEMS "--man;hopperlab.1" "--bash-completion;hopperlab.bash")
  list(GET generated 0 flag)
  list(GET generated 1 file)
  install(CODE "execute_process(COMMAND \"$<TARGET_FILE:hopperlab>\" ${flag}
                  OUTPUT_FILE \"${CMAKE_CURRENT_BINARY_DIR}/${file}\" COMMAND_ERROR_IS_FATAL ANY)")
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hopperlab.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hopperlab.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME hopperlab)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(HOPPERLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
