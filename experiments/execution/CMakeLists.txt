# Running an experiment's tasks: the runner, the journal, the cost
# estimate and budget, provenance and durable writes; MPI in its own
# library, for the executable only.
add_library(hopperlab_execution STATIC
  CostEstimate.cpp
  DurableFile.cpp
  OutputLock.cpp
  OutputPlan.cpp
  Provenance.cpp
  Runner.cpp
  SampleJournal.cpp
  StagingFolder.cpp
  ThisHost.cpp)
target_link_libraries(hopperlab_execution PUBLIC hopperlab_experiment Threads::Threads)

# `hopperlab --version`: BuildInfo.h is rewritten at every build (the git
# commit and whether the tree is dirty), and only when it changed.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(directory_options COMPILE_OPTIONS)
list(JOIN directory_options " " directory_options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${directory_options}" hopperlab_flags)
set(build_info_header ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.h)
add_custom_target(hopperlab_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${build_info_header}
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${hopperlab_flags}"
          -P ${CMAKE_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info_header}
  COMMENT "" VERBATIM)
# Provenance.cpp, the one reader of BuildInfo.h, stamps every results file.
add_dependencies(hopperlab_execution hopperlab_build_info)
target_include_directories(hopperlab_execution PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# With MPI (OpenMPI from Debian), `mpirun -np K hopperlab run FILE.yaml`
# shares the tasks among ranks (MpiRunner.h); without it, one process.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(hopperlab_execution_mpi STATIC MpiRunner.cpp)
  target_link_libraries(hopperlab_execution_mpi PUBLIC hopperlab_execution MPI::MPI_CXX)
  target_compile_definitions(hopperlab_execution_mpi PUBLIC HOPPERLAB_WITH_MPI)
endif()
