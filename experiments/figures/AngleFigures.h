#pragma once
#include <string>
#include <vector>

#include "experiment/ExperimentLoader.h"
#include "figures/PlotWriter.h"
#include "results/AngleStudy.h"

namespace hopperlab {

// The figures of `hopperlab angles` (AngleReport.h lists them), each drawn
// by `plots` into its folder under `name`; each throws std::runtime_error
// when the figure cannot be drawn or written.

// The parts of one reading of the scene (sorted by reading, then angle),
// named by the details in which the reading differs from the others
// ("μ = 0.3"); one reading alone is named by none.
struct AngleReading {
    std::string slug, name;
    std::vector<const AnglePart*> parts;
};
std::vector<AngleReading> angleReadings(const std::vector<AnglePart>& parts);

// The open hopper's flowrate and the best obstacle's over D and over H
// against the angle (fresh seeds), with the reference set's `optimum` values.
void drawOptimumVsAngle(PlotWriter& plots, const std::vector<AngleReading>& readings, const ReferenceSet& refs,
                        const std::string& name);
// G_D and G_H against the angle, with `gain`.
void drawGainVsAngle(PlotWriter& plots, const std::vector<AngleReading>& readings, const ReferenceSet& refs,
                     const std::string& name);
// One reading's scans against A/d, a colour per angle (filled markers: the
// D scan; open: the H scan), with `aperture`.
void drawFlowrateVsAperture(PlotWriter& plots, const AngleReading& r, const ReferenceSet& refs, const std::string& name);
// One scan of every reading at one angle: Q against D (overDiameter) or
// against H, a colour per reading, its open hopper dashed in that colour,
// the `optimum` values whose x is the angle as black lines. Without a
// reading at the angle nothing is drawn; returns whether it was.
bool drawScansAtAngle(PlotWriter& plots, const std::vector<AngleReading>& readings, double angle, bool overDiameter,
                      const ReferenceSet& refs, const std::string& name);

}  // namespace hopperlab
