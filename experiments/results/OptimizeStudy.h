#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "execution/Provenance.h"
#include "experiment/Experiment.h"
#include "experiment/SceneParameters.h"
#include "results/OptimizeResult.h"
#include "sim/Sample.h"

namespace hopperlab {

// What `hopperlab optimize` knows beyond the search result: the scene, what
// is searched, every sample the search ran (keyed by seed index and
// sample), the cost. optimize.h5, optimize.md, the plot and the printed
// summary are written from it and an OptimizeResult.
struct OptimizeStudy {
    Experiment experiment;      // the base scene, no sweep
    const SceneParameter* parameter = nullptr;
    std::string over;           // "diameter" or "height"
    OptimizeSettings settings;
    std::string commandLine;    // the search as a command, for optimize.md and optimize.h5
    Provenance provenance;      // the build and the command line that ran it
    std::map<std::pair<int, int>, SampleResult> samples;  // (seed index, sample)
    double wallSeconds = 0.0;
    int jobs = 1;

    // The base scene with the searched parameter at v (nullopt: no obstacle).
    SceneDef sceneAt(const SweepValue& v) const;
    // Smallest obstacle-wall gap A over the disc diameter d at v.
    double apertureOverD(const SweepValue& v) const;
    std::string symbol() const { return parameter->symbol; }
    // The other obstacle dimension, fixed: "H = 3 m".
    std::string fixedCaption() const;
};

// "the best obstacle (D = 2.14 +- 0.08 m) beats no obstacle by ...": the
// verdict as optimize.h5, optimize.md and the summary say it.
std::string verdictLine(const OptimizeStudy& study, const OptimizeResult& result);

// The evaluated points sorted by value, the reference first: the rows of
// every table and the line of the plot.
std::vector<int> tableOrder(const OptimizeResult& result);

}  // namespace hopperlab
