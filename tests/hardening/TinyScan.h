#pragma once
#include <string>

namespace hopperlab::testing {

// One cell of the verdict factorial in a few seconds of simulation: no
// obstacle, a D scan and an H scan, 2 samples of 2.5 s. `scene` adds to
// the scene's map (e.g. "hopper: {angle: 40}"), `rest` follows the file
// (e.g. "outputs: {results: second.h5}").
inline std::string tinyScanYaml(const std::string& name, const std::string& scene = "",
                                const std::string& rest = "") {
    return "name: " + name + R"(
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
)" + (scene.empty() ? "" : "  " + scene + "\n") +
           R"(run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.5, 2]}
      - {parameter: obstacle.height, values: [2.5, 3]}
)" + rest;
}

}  // namespace hopperlab::testing
