#pragma once
#include "experiment/ExperimentLoader.h"

namespace hopperlab::testing {

// Two points (no obstacle, D = 2 m) of three short samples with 120 discs:
// real runs that finish in about a second.
inline const char* kTinyExperimentYaml = R"(
name: tiny
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 3, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
)";

inline Experiment tinyExperiment() { return parseExperiment(kTinyExperimentYaml, "tiny.yaml"); }

}  // namespace hopperlab::testing
