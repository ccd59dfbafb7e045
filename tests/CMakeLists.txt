find_package(GTest REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(ZLIB REQUIRED)
include(GoogleTest)

# Physics and engine tests: analytic cases, geometry, neighbour search.
add_executable(sim_tests
  physics/BinaryCollisionTest.cpp
  physics/CornerBounceTest.cpp
  physics/FreeFallTest.cpp
  physics/InclineTest.cpp
  physics/RefillTest.cpp
  physics/NeighborListTest.cpp
  physics/ForceSymmetryTest.cpp
  physics/HopperGeometryTest.cpp
  physics/PlacementTest.cpp
  physics/DefaultSampleTest.cpp
  physics/ExtremeScenesTest.cpp
  physics/SpatialOrderTest.cpp
  physics/ContactCensusTest.cpp
  physics/ThickWallTest.cpp
  physics/ContactOptionsTest.cpp
  physics/TangentialLawTest.cpp
  physics/IntegratorOrderTest.cpp
  physics/BandProbeTest.cpp
  physics/PolydispersityTest.cpp
  physics/PairDampingMassTest.cpp
  physics/NeighborCompletenessTest.cpp)
target_link_libraries(sim_tests PRIVATE hopperlab_sim GTest::gtest_main)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Experiment files, the runner, the results file and the command line.
add_executable(experiment_tests
  experiments/LoaderTest.cpp
  experiments/SweepTest.cpp
  experiments/RunnerTest.cpp
  experiments/ResultsFileTest.cpp
  experiments/CommandLineTest.cpp
  experiments/AngleStudyTest.cpp
  experiments/FigureTest.cpp
  experiments/FitsTest.cpp
  experiments/JournalTest.cpp
  experiments/ResumeTest.cpp
  experiments/MpiTest.cpp
  experiments/OptimizeTest.cpp
  experiments/OptimizeResumeTest.cpp
  experiments/CostProbeTest.cpp
  experiments/SceneOptionsTest.cpp
  experiments/LocalPeaksTest.cpp
  experiments/FactorialTest.cpp
  experiments/VerdictFactorialTest.cpp
  experiments/ResultsRoundTripTest.cpp
  experiments/JournalOracleTest.cpp
  experiments/ProvenanceTest.cpp
  experiments/ExportTest.cpp
  experiments/SteadinessTest.cpp
  experiments/BandWindowsTest.cpp
  experiments/ResultsLayoutTest.cpp
  experiments/MovieTest.cpp
  experiments/TrajectoryTest.cpp
  experiments/NumberTextTest.cpp
  experiments/ObstacleFitTest.cpp
  experiments/VerdictArithmeticTest.cpp
  experiments/OptimumArithmeticTest.cpp
  experiments/KnownContrastsTest.cpp
  render/GoldenImage.cpp
  render/ImageCompare.cpp
  hardening/Launch.cpp)
target_link_libraries(experiment_tests PRIVATE hopperlab_experiments GTest::gtest_main)
target_include_directories(experiment_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(experiment_tests PRIVATE ${HDF5_C_HL_LIBRARIES} ${HDF5_C_LIBRARIES} ZLIB::ZLIB)
target_compile_definitions(experiment_tests PRIVATE
  HOPPERLAB_EXE="$<TARGET_FILE:hopperlab>"
  HOPPERLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HOPPERLAB_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/assets/golden"
  HOPPERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/experiments/output")
target_include_directories(experiment_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render ${CMAKE_CURRENT_SOURCE_DIR}/hardening)
add_dependencies(experiment_tests hopperlab)
# MpiTest.cpp runs `mpirun -np 2 hopperlab run` when hopperlab has MPI (the
# same find_package as experiments/CMakeLists.txt); it skips otherwise.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_compile_definitions(experiment_tests PRIVATE HOPPERLAB_WITH_MPI_BUILD
    HOPPERLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
gtest_discover_tests(experiment_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_subdirectory(render)

# Hostile input (bad_inputs/ through the real binary), crash-safe files,
# the budget and the loader's limits.
add_executable(hardening_tests
  hardening/AnglesCommandTest.cpp
  hardening/BadInputTest.cpp
  hardening/BudgetTest.cpp
  hardening/CommandLineInstallTest.cpp
  hardening/CrashSafeTest.cpp
  hardening/FailedSamplesTest.cpp
  hardening/FinishedWorkTest.cpp
  hardening/FigureSizesTest.cpp
  hardening/FlagsTest.cpp
  hardening/Launch.cpp
  hardening/LoaderLimitsTest.cpp
  hardening/NoLinkFollowedTest.cpp
  hardening/MovieOutputsTest.cpp
  hardening/OutputLockTest.cpp
  hardening/OutputNamesTest.cpp
  hardening/OutputsOverRecordsTest.cpp
  hardening/ReadersWriteNothingTest.cpp
  hardening/RecordedTableTest.cpp
  hardening/ResultsIntegrityTest.cpp
  hardening/RoundTripTest.cpp
  hardening/SweepPointErrorsTest.cpp
  hardening/TrueMessagesTest.cpp)
target_link_libraries(hardening_tests PRIVATE hopperlab_experiments GTest::gtest_main ${HDF5_C_LIBRARIES})
target_include_directories(hardening_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(hardening_tests PRIVATE
  HOPPERLAB_EXE="$<TARGET_FILE:hopperlab>"
  HOPPERLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HOPPERLAB_BUILD_DIR="${CMAKE_BINARY_DIR}"
  HOPPERLAB_CMAKE="${CMAKE_COMMAND}")
add_dependencies(hardening_tests hopperlab)
gtest_discover_tests(hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The tables README.md and experiments/study/README.md quote from the study
# records are those experiments/readme/refresh.sh writes from them.
add_test(NAME Docs.QuotedTablesMatchTheRecords
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/QuotedTables.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:hopperlab>)

# Every mutant of tests/mutants/ still applies to the tree (run.sh --check:
# its files exist and each anchor occurs exactly once; nothing is built), so
# the mutation check cannot go stale unseen between its full runs; and the
# check reports a mutant whose anchor the code does not hold.
add_test(NAME Mutants.EveryMutantApplies COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run.sh --check)
add_test(NAME Mutants.ACheckOfAStaleMutantFails
  COMMAND bash -c "out=$(bash \"$0\" --check \"$1\"); rc=$?; echo \"$out\"; ((rc == 1)) && [[ $out == *'anchor_moved_away: does not apply'* ]]"
          ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run.sh ${CMAKE_CURRENT_SOURCE_DIR}/mutants/stale/anchor_moved_away.mutant)

# The layers of experiments/ link only downward (tests/layering/CheckLayers.cmake),
# and the check refuses a tree whose runner includes a figure header, a bare
# name and HDF5, and whose command includes a results header that carries HDF5.
add_test(NAME Layering.EveryIncludeGoesDown
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/CheckLayers.cmake)
add_test(NAME Layering.ACheckOfAClimbingTreeFails
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/climbing
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/CheckLayers.cmake)
set_tests_properties(Layering.ACheckOfAClimbingTreeFails PROPERTIES
  PASS_REGULAR_EXPRESSION "Runner.cpp:2: includes figures/Plot.h, a header of figures/, which is above execution/.*Runner.cpp:3: includes \"Bare.h\" without its layer.*Runner.cpp:4: includes hdf5.h, but only experiments/results/ uses hdf5.*cli/Command.cpp:2: includes results/Hdf5Helpers.h, but only experiments/results/ uses hdf5")
