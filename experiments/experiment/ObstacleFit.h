#pragma once
#include <optional>
#include <string>
#include <utility>

#include "experiment/Experiment.h"
#include "experiment/SceneParameters.h"

// Which obstacle sizes fit a hopper, by the loader's own geometric checks
// (obstacleProblem, Validation.h), so that every obstacle `hopperlab
// optimize` runs is one a sweep of the same file would accept.
namespace hopperlab {

// Does the obstacle of `scene`, with `parameter` (obstacle.diameter or
// obstacle.height) set to v, fit: no overlap with a hopper wall, not past
// the top of the box? When it does not and `why` is given: "must be
// positive", "reaches past the top of the box" or "overlaps a hopper wall".
bool obstacleFits(SceneDef scene, const SceneParameter& parameter, double v, std::string* why = nullptr);

// [lo, hi] narrowed to the obstacles that fit: the longest run of fitting
// values on a scan of 400 steps, its ends found by bisection and then moved
// inward to a whole millimetre that fits. An end that fits stays as given.
// Empty when no value fits.
std::optional<std::pair<double, double>> fittingRange(const SceneDef& scene, const SceneParameter& parameter,
                                                      double lo, double hi);

}  // namespace hopperlab
