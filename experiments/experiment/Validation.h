#pragma once
#include <optional>
#include <string>

#include "experiment/Experiment.h"

// The checks that need more than one field: the whole scene at every sweep
// point, and the outputs against the run and the sweep. The loader makes
// them once the file is read, and again after command-line overrides.
namespace hopperlab {

// Why an obstacle does not fit its hopper, as validatePoints finds it at a
// sweep point. `hopperlab optimize` tries obstacle sizes with the same
// checks, so every obstacle it runs is one a sweep would accept. The kind
// says which check failed: validatePoints blames H first for the top and D
// first for a wall, and optimize words the reason in its own messages.
struct ObstacleProblem {
    enum class Kind {
        None,          // it fits, or there is no obstacle
        PastTop,       // its top, H + D/2 above the neck, reaches the box's, box.height / 2 above it
        OverlapsWall,  // no gap (aperture A <= 0) between it and a hopper wall
    };
    Kind kind = Kind::None;
    // The loader's message, "the obstacle (D = 7 m, H = 3 m) overlaps a
    // hopper wall by 1.13397 m"; empty when it fits.
    std::string message;
};
// The first of the checks that fails, in the loader's order (past the top first).
ObstacleProblem obstacleProblem(const SceneDef& scene);

// Checks that need the whole scene at every sweep point: an obstacle that
// overlaps a wall, more particles than can be placed, a disc wider than the
// neck, an explicit dt above the stability limit, an overdamped contact.
void validatePoints(const Experiment& experiment);

// Checks of the outputs against the run and the sweep, which the command
// line may change (--samples, --duration): indices that exist, times
// within the run, sizes the renderer can draw, plots of swept parameters.
void validateOutputs(const Experiment& experiment);

// Command-line overrides, validated like the file's own values.
struct RunOverrides {
    std::optional<int> samples;
    std::optional<double> duration;
};
// Applies them and checks the experiment again where they matter.
void applyOverrides(Experiment& experiment, const RunOverrides& overrides);

}  // namespace hopperlab
