# Studies built from runs: the obstacle search behind `optimize` and the
# time-step accuracy study.
add_library(hopperlab_studies STATIC
  Accuracy.cpp
  Optimize.cpp
  OptimizeRounds.cpp)
target_link_libraries(hopperlab_studies PUBLIC hopperlab_figures)
